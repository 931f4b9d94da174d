// A case turned into particles plus the constants the solver needs.
#pragma once
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/ParticleSet.h"
#include "core/BoundarySetup.h"
#include "physics/SimParams.h"

namespace vrsph {

struct GeneratedCase {
  ParticleSet particles;
  SimParams params;  // derived constants of the (single) subdomain
  real hswl = 0;     // as used for speedsystem (auto or given)
  real speedSystem = 0;
  std::vector<BodySpec> bodies;     // one per <forces><body>, in case order
  std::vector<OpenZoneSpec> zones;  // one per <inout> zone, in case order
  std::vector<std::string> warnings;
};

}  // namespace vrsph
