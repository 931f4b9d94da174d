// A particle's identity over the whole run: unique across subdomains and restarts, and 64 bits
// wide, so that long 3D runs that create particles at every interface step never wrap.
#pragma once
#include <cstdint>

namespace vrsph {

using ParticleId = std::uint64_t;

}  // namespace vrsph
