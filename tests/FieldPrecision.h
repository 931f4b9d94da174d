// Tolerances of the physics-function tests in the field precision (physics/Real3.h). A bound
// that a test states as rounding of double arithmetic (a few hundred ulps at most: 1e-14
// relative, say) is the same number of ulps of freal in the mixed build: kUlpScale is 1 in the
// double build and 2^29 in the mixed one.
#pragma once
#include <limits>

#include "physics/Real3.h"

namespace vrsph::test {

inline constexpr double kUlpScale =
    double(std::numeric_limits<freal>::epsilon()) / std::numeric_limits<double>::epsilon();

/// A rounding tolerance written for double, in ulps of freal.
constexpr double roundTol(double doubleTol) {
  return doubleTol * kUlpScale;
}

/// One ulp of freal relative (the rounding of a real value stored as freal).
inline constexpr double kFieldEps = std::numeric_limits<freal>::epsilon();

}  // namespace vrsph::test
