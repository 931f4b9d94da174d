#include "case/LatticeJitter.h"

#include <random>

namespace vrsph {

void jitterFluid(GeneratedCase& g, double fraction, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (SubdomainDef& sd : g.subdomains)
    for (std::size_t i = sd.particles.nBound; i < sd.particles.size(); ++i) {
      Real3& x = sd.particles.pos[i];
      x.x += real(fraction * sd.params.dp * u(rng));
      if (sd.params.dim == 3) x.y += real(fraction * sd.params.dp * u(rng));
      x.z += real(fraction * sd.params.dp * u(rng));
    }
}

}  // namespace vrsph
