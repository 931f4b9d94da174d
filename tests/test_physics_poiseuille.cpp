// Poiseuille start-up (examples/poiseuille2d) against the series solution of Morris et al. 1997.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SimHarness.h"

using namespace vrsph;

namespace {

double seriesVelocity(double z, double t, double F, double nu, double L) {
  const double pi = 3.14159265358979323846;
  double u = F / (2 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(k * pi * z / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

/// L2 error of u_x over the fluid, relative to the L2 norm of the exact profile.
double l2Error(const SnapshotData& p, double t, double F, double nu, double L) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != 1) continue;
    const double ue = seriesVelocity(p.pos[i].z, t, F, nu, L);
    num += (p.vel[i].x - ue) * (p.vel[i].x - ue);
    den += ue * ue;
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST(Poiseuille, StartUpMatchesSeries) {
  test::Sim s = test::makeSim("examples/poiseuille2d/poiseuille2d.xml");
  const double F = 1e-4, nu = 1e-6, L = 1e-3;
  double worst = 0;
  for (double t : {0.1, 0.25, 0.5}) {
    s.runTo(t);
    const double e = l2Error(s.snap(), s.time(), F, nu, L);
    worst = std::max(worst, e);
    std::printf("poiseuille: t = %.3f s  L2 velocity error %.2f%%\n", s.time(), 100 * e);
  }
  EXPECT_LT(worst, 0.03);  // the tolerance: 3% L2 against the series solution
  EXPECT_EQ(s.sd().fluidCount(), s.g.particles.nFluid());
}
