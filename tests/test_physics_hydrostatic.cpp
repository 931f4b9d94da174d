// Hydrostatic tank (examples/hydrostatic2d): after the acoustic transient the pressure of the
// fluid is rho0 g (H - z) and the fluid is at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SimHarness.h"

using namespace vrsph;

TEST(Hydrostatic, BottomPressureAndRest) {
  test::Sim s = test::makeSim("examples/hydrostatic2d/hydrostatic2d.xml", [](CaseDef& c) { c.dp = 0.01; });
  const double g = 9.81, rho0 = s.g.root().params.rho0;
  const double dp = s.c.dp;
  s.runTo(1.0);
  const SnapshotData p = s.snap();
  double ztop = -1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == 1) ztop = std::max(ztop, double(p.pos[i].z));
  const double H = ztop + 0.5 * dp;  // free surface half a spacing above the top particles
  // Bottom layer of fluid, away from the side walls (the middle half of the tank).
  double sumP = 0, sumRef = 0, vmax = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != 1) continue;
    vmax = std::max(vmax, double(norm(p.vel[i])));
    if (p.pos[i].z < 1.5 * dp && p.pos[i].x > 0.1 && p.pos[i].x < 0.3) {
      sumP += p.press[i];
      sumRef += rho0 * g * (H - p.pos[i].z);
      ++n;
    }
  }
  ASSERT_GT(n, 5);
  const double err = std::fabs(sumP - sumRef) / sumRef;
  std::printf(
      "hydrostatic: H = %.4f, bottom-layer pressure %.1f Pa vs rho0 g (H - z) %.1f Pa: error %.2f%%, "
      "max |v| %.4f m/s (sqrt(gH) = %.3f)\n",
      H, sumP / n, sumRef / n, 100 * err, vmax, std::sqrt(g * H));
  EXPECT_LT(err, 0.03);                      // the tolerance: 3% of rho0 g H
  EXPECT_LT(vmax, 0.02 * std::sqrt(g * H));  // at rest: below 2% of the gravity wave speed
  EXPECT_EQ(s.sd().fluidCount(), s.g.root().particles.nFluid());  // nothing leaked or was excluded
}
