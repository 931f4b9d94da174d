// Taylor-Green vortex (examples/taylorgreen2d, Re = 100) with a refined central box, dpratio 2:
// inside the box the velocity error against the analytic decaying field must be that of the
// uniform fine run (within 1.5x) and below the uniform coarse run's (docs/results/vres.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SimHarness.h"

using namespace vrsph;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLo = 0.3, kHi = 0.7;  // the box, as given (it snaps to 0.29 .. 0.71)

void resolution(CaseDef& c, int nx) {
  c.dp = 1.0 / nx;
  for (GeoCommand& g : c.commands)
    if (g.kind == GeoCommandKind::DrawBox) g.size = make3(1 - c.dp, 0, 1 - c.dp);
}

/// L1 of |u - u_exact| over the mean |u_exact| of the fluid particles inside the box, at the end.
double boxL1Error(int nx, bool refined, double tEnd) {
  test::Sim s = test::makeSim("examples/taylorgreen2d/taylorgreen2d.xml", [&](CaseDef& c) {
    resolution(c, nx);
    if (!refined) return;
    VresBoxDef b;
    b.dpRatio = 2;
    b.point = make3(kLo, 0, kLo);
    b.size = make3(kHi - kLo, 0, kHi - kLo);
    c.vres.present = true;
    c.vres.boxes.push_back(b);
  });
  s.runTo(tEnd);
  const double amp = std::exp(-8 * kPi * kPi / 100 * s.time());
  double err = 0, ref = 0;
  std::size_t n = 0;
  for (const auto& sd : s.solver.subdomains) {
    const SnapshotData p = sd->snapshot(s.time(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = p.pos[i].x, z = p.pos[i].z;
      if (p.type[i] != 1 || x < kLo || x > kHi || z < kLo || z > kHi) continue;
      const double ue = -amp * std::cos(2 * kPi * x) * std::sin(2 * kPi * z);
      const double we = amp * std::sin(2 * kPi * x) * std::cos(2 * kPi * z);
      err += std::hypot(p.vel[i].x - ue, p.vel[i].z - we);
      ref += std::hypot(ue, we);
      ++n;
    }
  }
  std::printf("Taylor-Green nx %d%s at t=%.3f: %zu particles in the box, L1 error %.4g\n", nx,
              refined ? " with the refined box" : "", s.time(), n, err / ref);
  return err / ref;
}

}  // namespace

TEST(VresTaylorGreen, RefinedBoxErrorIsTheFineRunsError) {
  if (test::testOnGpu()) GTEST_SKIP() << "variable resolution is not on the GPU backend yet";
  const double tEnd = 0.5;
  const double coarse = boxL1Error(50, false, tEnd);
  const double fine = boxL1Error(100, false, tEnd);
  const double vres = boxL1Error(50, true, tEnd);
  EXPECT_LT(vres, coarse);
  EXPECT_LE(vres, 1.5 * fine);
}
