// What happens to a fluid particle at the end of a step, written once for both backends: it
// wraps into the periodic box, or it is excluded for leaving the case domain or for a density
// outside [RhopOutMin, RhopOutMax]. Leaving a subdomain's own region inside the domain is not an
// exclusion: the variable-resolution coupling transfers it (docs/design.md, variable resolution).
#pragma once
#include <cmath>

#include "physics/SimParams.h"

namespace vrsph {

/// Why a particle leaves the run: 0 it stays.
enum ExclusionReason : int { kKept = 0, kOutOfDomain = 1, kRhoBelowMin = 2, kRhoAboveMax = 3 };

/// Wraps x into the periodic axes of the case domain (p.domainMin/Max) and returns the reason it
/// is excluded; *moved tells whether x was wrapped.
VRSPH_HD int particleFate(const SimParams& p, Real3& x, real rho, bool* moved) {
  int why = kKept;
  *moved = false;
  for (int d = 0; d < 3; ++d) {
    const real lo = component(p.domainMin, d), hi = component(p.domainMax, d);
    const real c = component(x, d);
    if (p.periodic[d]) {
      const real len = hi - lo;
      if (c < lo || c >= hi) {
        setComponent(x, d, c - len * floor((c - lo) / len));
        *moved = true;
      }
    } else if (c < lo || c > hi) {
      why = kOutOfDomain;
    }
  }
  if (why == kKept && rho < p.rhopOutMin) why = kRhoBelowMin;
  if (why == kKept && rho > p.rhopOutMax) why = kRhoAboveMax;
  return why;
}

}  // namespace vrsph
