// Everything a subdomain needs to continue bit for bit after a restart.
#pragma once
#include <cstdint>
#include <vector>

#include "core/SnapshotData.h"
#include "physics/TimeStep.h"

namespace vrsph {

struct SubdomainState {
  SnapshotData particles;    // boundary particles first, then fluid, in the solver's order
  std::vector<Real3> velM1;  // Verlet: fluid velocity at t^{n-1}
  std::vector<real> rhoM1;   // Verlet: density at t^{n-1} (boundary then fluid)
  std::int64_t stepCount = 0;
  StabilityCriteria criteria;
  std::uint64_t excludedCount = 0;
};

}  // namespace vrsph
