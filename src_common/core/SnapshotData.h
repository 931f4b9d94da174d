// One subdomain's particles at one output time, on the host: what every writer takes.
#pragma once
#include <cstdint>
#include <vector>

#include "physics/ParticleId.h"
#include "physics/Real3.h"

namespace vrsph {

struct SnapshotData {
  int subdomain = 0;
  double time = 0;
  std::int64_t step = 0;
  std::vector<Real3> pos, vel;
  std::vector<real> rho, press;
  std::vector<std::int32_t> mk;
  std::vector<ParticleId> id;
  std::vector<std::uint8_t> type;  // ParticleType: 0 bound, 1 fluid, 2 open-boundary buffer

  std::size_t size() const { return pos.size(); }
};

}  // namespace vrsph
