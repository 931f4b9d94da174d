// Conversions between the field precision (freal) and real, for the host-side copies of the
// particle fields: snapshots and checkpoints hold real (a freal widens exactly and narrows back to
// itself, so a checkpoint restarts bit for bit), the solvers' arrays freal (physics/Real3.h). In the
// double build both are one type and a conversion is a copy.
#pragma once
#include <cstddef>
#include <type_traits>
#include <vector>

#include "physics/Real3.h"

namespace vrsph {

template <class To, class From>
struct Convert {
  static To of(From v) { return static_cast<To>(v); }
};
template <class T, class F>
struct Convert<Vec3<T>, Vec3<F>> {
  static Vec3<T> of(Vec3<F> v) { return vec3Cast<T>(v); }
};

template <class To, class From>
std::vector<To> convertVector(const std::vector<From>& v) {
  if constexpr (std::is_same_v<To, From>) {
    return v;
  } else {
    std::vector<To> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = Convert<To, From>::of(v[i]);
    return out;
  }
}

/// The elements [from, to) of v, converted.
template <class To, class From>
std::vector<To> convertRange(const std::vector<From>& v, std::size_t from, std::size_t to) {
  std::vector<To> out(to - from);
  for (std::size_t i = from; i < to; ++i) out[i - from] = Convert<To, From>::of(v[i]);
  return out;
}

}  // namespace vrsph
