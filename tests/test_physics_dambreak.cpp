// 2D dam break (examples/dambreak2d): surge front against Martin & Moyce (1952), column width
// a = 0.2 m, height 2a. Z = x_front / a with x measured from the wall face (half a spacing in
// front of the wall particles, so Z = 1 at t = 0), T = t sqrt(2 g / a).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "SimHarness.h"

using namespace vrsph;

namespace {

/// Leading edge: the largest x of the fluid particles, plus half a spacing (the particle's extent),
/// minus the wall face's offset of half a spacing: the two cancel.
double frontPosition(const SnapshotData& p) {
  double x = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == 1) x = std::max(x, double(p.pos[i].x));
  return x;
}

}  // namespace

TEST(DamBreak, SurgeFrontMatchesMartinMoyce) {
  test::Sim s = test::makeSim("examples/dambreak2d/dambreak2d.xml");
  const double a = 0.2, g = 9.81;
  const double tScale = std::sqrt(2 * g / a);
  // Martin & Moyce, n^2 = 2 (REFERENCE.md), the points up to T = 3.
  const std::vector<std::pair<double, double>> mm{{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}};
  std::vector<double> ts, zs;
  ts.push_back(0);
  zs.push_back(frontPosition(s.snap()) / a);
  s.runTo(3.05 / tScale, [&](test::Sim& sim) {
    ts.push_back(sim.time() * tScale);
    zs.push_back(frontPosition(sim.snap()) / a);
  });
  EXPECT_NEAR(zs.front(), 1.0, 0.01);
  double worst = 0;
  for (auto [T, Zref] : mm) {
    const auto it = std::lower_bound(ts.begin(), ts.end(), T);
    ASSERT_NE(it, ts.end());
    const std::size_t k = it - ts.begin();
    const double w = (T - ts[k - 1]) / (ts[k] - ts[k - 1]);
    const double Z = (1 - w) * zs[k - 1] + w * zs[k];
    const double err = (Z - Zref) / Zref;
    worst = std::max(worst, std::fabs(err));
    std::printf("dam break: T = %.3f  Z = %.3f  Martin & Moyce %.3f  (%+.1f%%)\n", T, Z, Zref, 100 * err);
  }
  EXPECT_LT(worst, 0.10);  // the tolerance: within 10% of Martin & Moyce up to T = 3
  // No leak through the DBC walls: every fluid particle stays inside the tank.
  const SnapshotData p = s.snap();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == 1) {
      EXPECT_GT(p.pos[i].x, 0.0);
      EXPECT_GT(p.pos[i].z, 0.0);
    }
  EXPECT_EQ(s.sd().fluidCount(), s.g.root().particles.nFluid());
}
