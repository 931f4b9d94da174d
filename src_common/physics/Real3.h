// Three-component vector used by the physics on both backends.
#pragma once
#include <cmath>

#include "physics/HostDevice.h"

namespace vrsph {

#ifdef VRSPH_SINGLE_PRECISION
using real = float;
#else
using real = double;
#endif

struct Real3 {
  real x = 0, y = 0, z = 0;
};

VRSPH_HD Real3 make3(real x, real y, real z) {
  return Real3{x, y, z};
}
VRSPH_HD Real3 operator+(Real3 a, Real3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
VRSPH_HD Real3 operator-(Real3 a, Real3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
VRSPH_HD Real3 operator-(Real3 a) {
  return {-a.x, -a.y, -a.z};
}
VRSPH_HD Real3 operator*(real s, Real3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
VRSPH_HD Real3 operator*(Real3 a, real s) {
  return {s * a.x, s * a.y, s * a.z};
}
VRSPH_HD Real3& operator+=(Real3& a, Real3 b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
VRSPH_HD Real3& operator-=(Real3& a, Real3 b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
VRSPH_HD real dot(Real3 a, Real3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
VRSPH_HD real norm2(Real3 a) {
  return dot(a, a);
}
VRSPH_HD real norm(Real3 a) {
  return std::sqrt(dot(a, a));
}
VRSPH_HD real component(Real3 a, int axis) {
  return axis == 0 ? a.x : (axis == 1 ? a.y : a.z);
}
VRSPH_HD void setComponent(Real3& a, int axis, real v) {
  if (axis == 0)
    a.x = v;
  else if (axis == 1)
    a.y = v;
  else
    a.z = v;
}

}  // namespace vrsph
