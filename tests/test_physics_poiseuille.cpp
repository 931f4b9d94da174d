// Poiseuille start-up (examples/poiseuille2d) against the series solution of Morris et al. 1997.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "PoiseuilleSeries.h"
#include "SimHarness.h"

using namespace vrsph;

namespace {

/// L2 error of u_x over the fluid, relative to the L2 norm of the exact profile.
double l2Error(const SnapshotData& p, double t, double F, double nu, double L) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != 1) continue;
    const double ue = test::poiseuilleSeries(p.pos[i].z, t, F, nu, L);
    num += (p.vel[i].x - ue) * (p.vel[i].x - ue);
    den += ue * ue;
  }
  return std::sqrt(num / den);
}

/// The largest L2 error over the start-up at t = 0.1, 0.25 and 0.5 s (F = 1e-4, nu = 1e-6, L = 1 mm).
double worstStartUpError(test::Sim& s, const char* label) {
  const double F = 1e-4, nu = 1e-6, L = 1e-3;
  double worst = 0;
  for (double t : {0.1, 0.25, 0.5}) {
    s.runTo(t);
    const double e = l2Error(s.snap(), s.time(), F, nu, L);
    worst = std::max(worst, e);
    std::printf("%s: t = %.3f s  L2 velocity error %.2f%%\n", label, s.time(), 100 * e);
  }
  return worst;
}

}  // namespace

TEST(Poiseuille, StartUpMatchesSeries) {
  test::Sim s = test::makeSim("examples/poiseuille2d/poiseuille2d.xml");
  EXPECT_LT(worstStartUpError(s, "poiseuille"),
            0.03);  // the tolerance: 3% L2 against the series solution
  EXPECT_EQ(s.sd().fluidCount(), s.g.root().particles.nFluid());
}

// The same start-up with mDBC no-slip walls (SlipMode 2: v_b = 2 v_wall - v_ghost) instead of DBC
// with WallNoSlip. The walls are solid boxes on a lattice half a spacing inside their drawn faces,
// so this also checks that their surface (and the ghosts) sit at z = 0 and z = L. One wall layer
// more than the example's three, so that the wall covers the kernel support (3.4 dp).
TEST(Poiseuille, MdbcNoSlipWallsMatchSeries) {
  test::Sim s = test::makeSim("examples/poiseuille2d/poiseuille2d.xml", [](CaseDef& c) {
    c.params.boundary = BoundaryMethod::MDBC;
    c.params.slipMode = 2;
    c.params.wallNoSlip = false;
    const real dp = c.dp;
    for (GeoCommand& g : c.commands) {
      if (g.kind != GeoCommandKind::DrawBox || !(g.faces & kFaceSolid)) continue;
      if (g.point.z < 0) g.point.z -= dp, g.size.z += dp;    // bottom wall: one layer deeper
      if (g.point.z >= real(1e-3) - dp / 4) g.size.z += dp;  // top wall
    }
    c.pointMin.z -= dp;
    c.pointMax.z += dp;
  });
  EXPECT_TRUE(s.g.warnings.empty()) << s.g.warnings.front();
  EXPECT_LT(worstStartUpError(s, "poiseuille, mDBC no-slip"), 0.03);
  EXPECT_EQ(s.sd().fluidCount(), s.g.root().particles.nFluid());
}
