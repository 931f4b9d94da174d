// What a subdomain needs to know of its bodies and open boundaries, derived from the case and its
// particles (case/BoundaryGeometry.h).
#pragma once
#include <vector>

#include "physics/OpenBoundary.h"

namespace vrsph {

/// A body whose fluid force and moment (about center) the subdomain sums each step.
struct BodySpec {
  int mk = 0;
  Real3 center;
};

/// An open-boundary zone: its geometry and modes, the fluid mk of its particles, and the imposed
/// normal velocity as a piecewise linear function of time (constant outside the table).
struct OpenZoneSpec {
  OpenZone zone;
  int mk = 0;
  std::vector<double> times, speeds;

  real velocityAt(double t) const {
    if (speeds.empty()) return 0;
    if (t <= times.front()) return static_cast<real>(speeds.front());
    for (std::size_t k = 1; k < times.size(); ++k)
      if (t < times[k])
        return static_cast<real>(speeds[k - 1] +
                                 (speeds[k] - speeds[k - 1]) * (t - times[k - 1]) / (times[k] - times[k - 1]));
    return static_cast<real>(speeds.back());
  }
};

}  // namespace vrsph
