// Stable time step from the criteria gathered during an interaction (docs/design.md).
#pragma once
#include <cmath>

#include "physics/SimParams.h"

namespace vrsph {

/// Per-interaction stability data: reduced with max over particles (exact, order independent).
struct StabilityCriteria {
  real aceMax = 0;     // max |a|
  real viscDtMax = 0;  // max h |v_ab . r_ab| / (r^2 + eta^2)
  real velMax = 0;     // max |v| of the fluid (scale of the particle shifting technique)
};

VRSPH_HD real stableTimeStep(const SimParams& p, const StabilityCriteria& c) {
  real dt = p.h / (p.c0 + c.viscDtMax);
  if (c.aceMax > 0) dt = fmin(dt, std::sqrt(p.h / c.aceMax));
  if (p.nu > 0) dt = fmin(dt, real(0.125) * p.h * p.h / p.nu);
  return p.cfl * dt;
}

}  // namespace vrsph
