// Scalars and three-component vectors used by the physics on both backends, and the precision of
// each (docs/design.md, "Precision"). The build chooses it (CMake VRSPH_PRECISION):
//   freal, Freal3  the particle fields (velocity, density, pressure, rates), the pair terms and
//                  their sums, and the constants the pair terms read (SimParams): double, or
//                  float in the mixed build;
//   real, Real3    everything else, double in both: positions and every coordinate (domain,
//                  grid, interfaces), so that a particle far from the origin still moves by a
//                  float-sized step exactly (a pair's offset is taken in double, then rounded to
//                  freal); time, step lengths, the stability criteria, body-load totals, the case
//                  and its generation, snapshots and checkpoints (fields widened exactly).
// Vec3<float> and Vec3<double> do not mix: where a field meets a position the conversion is
// written (toFreal3, toReal3), so the mixed build rejects an accidental one. In the double build
// the two are one type and every conversion is free.
#pragma once
#include <cmath>

#include "physics/HostDevice.h"

namespace vrsph {

using real = double;
#ifdef VRSPH_MIXED_PRECISION
using freal = float;
inline constexpr const char* kPrecisionName = "mixed";
#else
using freal = double;
inline constexpr const char* kPrecisionName = "double";
#endif

template <class T>
struct Vec3 {
  T x = 0, y = 0, z = 0;
};

using Real3 = Vec3<real>;
using Freal3 = Vec3<freal>;

/// The scalar of a vector product: taken from the vector alone, so that 2 * v and dt * v compile.
template <class T>
struct Scalar {
  using type = T;
};
template <class T>
using ScalarOf = typename Scalar<T>::type;

VRSPH_HD Real3 make3(real x, real y, real z) {
  return Real3{x, y, z};
}
VRSPH_HD Freal3 makeF3(freal x, freal y, freal z) {
  return Freal3{x, y, z};
}
template <class To, class From>
VRSPH_HD Vec3<To> vec3Cast(Vec3<From> a) {
  return {static_cast<To>(a.x), static_cast<To>(a.y), static_cast<To>(a.z)};
}
template <class From>
VRSPH_HD Real3 toReal3(Vec3<From> a) {
  return vec3Cast<real>(a);
}
template <class From>
VRSPH_HD Freal3 toFreal3(Vec3<From> a) {
  return vec3Cast<freal>(a);
}

template <class T>
VRSPH_HD Vec3<T> operator+(Vec3<T> a, Vec3<T> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
VRSPH_HD Vec3<T> operator-(Vec3<T> a, Vec3<T> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
VRSPH_HD Vec3<T> operator-(Vec3<T> a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
VRSPH_HD Vec3<T> operator*(ScalarOf<T> s, Vec3<T> a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
VRSPH_HD Vec3<T> operator*(Vec3<T> a, ScalarOf<T> s) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
VRSPH_HD Vec3<T>& operator+=(Vec3<T>& a, Vec3<T> b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
template <class T>
VRSPH_HD Vec3<T>& operator-=(Vec3<T>& a, Vec3<T> b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
template <class T>
VRSPH_HD T dot(Vec3<T> a, Vec3<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
VRSPH_HD T norm2(Vec3<T> a) {
  return dot(a, a);
}
template <class T>
VRSPH_HD T norm(Vec3<T> a) {
  return std::sqrt(dot(a, a));
}
template <class T>
VRSPH_HD T component(Vec3<T> a, int axis) {
  return axis == 0 ? a.x : (axis == 1 ? a.y : a.z);
}
template <class T>
VRSPH_HD void setComponent(Vec3<T>& a, int axis, ScalarOf<T> v) {
  if (axis == 0)
    a.x = v;
  else if (axis == 1)
    a.y = v;
  else
    a.z = v;
}

}  // namespace vrsph
