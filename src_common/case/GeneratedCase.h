// A case turned into particles plus the constants the solver needs.
#pragma once
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/ParticleSet.h"
#include "physics/SimParams.h"

namespace vrsph {

struct GeneratedCase {
  ParticleSet particles;
  SimParams params;  // derived constants of the (single) subdomain
  real hswl = 0;     // as used for speedsystem (auto or given)
  real speedSystem = 0;
  std::vector<std::string> warnings;
};

}  // namespace vrsph
