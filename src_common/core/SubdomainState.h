// Everything a subdomain needs to continue bit for bit after a restart.
#pragma once
#include <cstdint>
#include <vector>

#include "core/SnapshotData.h"
#include "physics/ParticleId.h"
#include "physics/TimeStep.h"

namespace vrsph {

struct SubdomainState {
  SnapshotData particles;    // boundary particles first, then fluid, in the solver's order
  std::vector<Real3> velM1;  // Verlet: fluid velocity at t^{n-1}
  std::vector<real> rhoM1;   // Verlet: density at t^{n-1} (boundary then fluid)
  std::int64_t stepCount = 0;
  StabilityCriteria criteria;
  std::uint64_t excludedCount = 0;
  // Open boundaries: zone of each fluid-array particle (empty without zones), the next new id,
  // the time of the last step and the particles created and removed by the zones so far.
  // nextId: the run's id allocator when the state was saved (the same for every subdomain).
  std::vector<std::uint8_t> zone;
  ParticleId nextId = 0;
  double time = 0;
  std::uint64_t created = 0, removed = 0;
};

}  // namespace vrsph
