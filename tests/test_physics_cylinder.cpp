// The reduced cylinder at Re = 100 (examples/cylinder2d/cylinder2d_ci.xml, D/dx = 10): it must
// shed vortices at a Strouhal number within 15% of 0.165 at this resolution (the PSD of Cl over
// t in [12, 24], as vrsph-post computes it: the whole window, Hann, zero-padded), keep a drag
// coefficient of the right size, and let no fluid particle through the cylinder wall. The test
// stops at t = 24, not at the example's 60, since CI's time goes mostly to this test: the wake
// sheds from t = 10 at a Strouhal number that still rises (the padded periodogram of the
// example's forces.csv: St 0.167 over [12, 24], 0.183 over [15, 30]; 0.187 over [30, 60], what
// the README's example reports).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ForceSeries.h"
#include "SimHarness.h"

using namespace vrsph;

TEST(Cylinder, ReducedCaseShedsAndDoesNotLeak) {
  test::Sim s = test::makeSim("examples/cylinder2d/cylinder2d_ci.xml");
  const double R = 0.5, dp = s.c.dp;
  const Real3 centre{0, 0, 0.03};
  post::ForceSeries series;
  std::size_t leaked = 0;
  double nextCheck = 1;
  const double from = 12, to = 24;
  ASSERT_GE(s.c.params.timeMax, to);
  s.runTo(to, [&](test::Sim& sim) {
    const BodyLoad l = sim.sd().bodyLoads().at(0);
    if (l.time >= from) {
      series.time.push_back(l.time);
      series.fx.push_back(l.force.x), series.fy.push_back(l.force.y), series.fz.push_back(l.force.z);
      series.cd.push_back(2 * l.force.x), series.cl.push_back(2 * l.force.z);  // rho U^2 A / 2 = 1/2
    }
    if (sim.time() < nextCheck) return;
    nextCheck += 1;
    const SnapshotData p = sim.snap();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Real3 d = p.pos[i] - centre;
      leaked += p.type[i] == 1 && std::hypot(d.x, d.z) < R - 0.5 * dp;
    }
  });
  const post::ForceStats st = post::computeStats(series, 1.0, 1.0);
  std::printf(
      "reduced cylinder (D/dx = 10, lateral period 8 D): Cd %.3f, Cl rms %.3f, St %.4f (%+.1f%% of 0.165), "
      "fluid inside the wall: %zu\n",
      st.cdMean, st.clRms, *st.st, 100 * (*st.st - 0.165) / 0.165, leaked);
  EXPECT_NEAR(*st.st, 0.165, 0.15 * 0.165);
  EXPECT_GT(st.clRms, 0.1);   // it sheds: Cl swings by a tenth and more
  EXPECT_GT(st.cdMean, 1.2);  // 1.33-1.37 at fine resolution; coarse and blocked: higher
  EXPECT_LT(st.cdMean, 1.8);
  EXPECT_EQ(leaked, 0u);
  EXPECT_TRUE(s.sd().takeExcluded().empty());
}
