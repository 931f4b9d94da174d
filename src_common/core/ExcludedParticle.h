// A particle removed from the run, kept for the report.
#pragma once
#include <cstdint>
#include <string>

#include "physics/ParticleId.h"
#include "physics/Real3.h"

namespace vrsph {

struct ExcludedParticle {
  ParticleId id = 0;
  std::int32_t mk = 0;
  int subdomain = 0;
  double time = 0;
  std::string reason;  // "position" (left the domain), "rhopmin", "rhopmax"
  Real3 pos, vel;
  real rho = 0;
};

}  // namespace vrsph
