// mDBC (Boundary=2): the still tank of examples/hydrostatic2d without the gap of DBC, the wall
// pressure continuing the fluid's, and the buoyancy of a submerged cylinder from the body forces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SimHarness.h"

using namespace vrsph;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

void useMdbc(CaseDef& c) {
  c.params.boundary = BoundaryMethod::MDBC;
  c.params.slipMode = 1;
}

/// Two more wall layers under and beside the example's two, so that the wall covers the kernel
/// support (2h = 3.4 dp): mDBC needs that, as in DualSPHysics (with two layers the fluid's
/// truncated support holds it about 1 dp above the wall).
void fourLayerWalls(CaseDef& c) {
  const real dp = c.dp;
  c.pointMin = c.pointMin - Real3{2 * dp, 0, 2 * dp};
  c.pointMax = c.pointMax + Real3{2 * dp, 0, 0};
  for (int k = 2; k <= 3; ++k) {
    GeoCommand box;
    box.kind = GeoCommandKind::DrawBox;
    box.faces = kFaceBottom | kFaceLeft | kFaceRight;
    box.point = Real3{-k * dp, 0, -k * dp};
    box.size = Real3{real(0.4) + 2 * k * dp, 0, real(0.4) + k * dp};
    c.commands.push_back(box);
  }
}

/// Distance of the lowest fluid layer (mean z of the particles below 1.5 dp, middle of the tank)
/// above the bottom wall's surface z = dp / 2, after t = 1 s.
double bottomGap(bool mdbc, double& wallPressureError, double& fluidPressureError) {
  test::Sim s = test::makeSim("examples/hydrostatic2d/hydrostatic2d.xml", [&](CaseDef& c) {
    fourLayerWalls(c);
    if (mdbc) useMdbc(c);
  });
  const double dp = s.c.dp, rho0 = s.g.root().params.rho0;
  s.runTo(1.0);
  const SnapshotData p = s.snap();
  double ztop = -1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == 1) ztop = std::max(ztop, double(p.pos[i].z));
  const double H = ztop + 0.5 * dp;
  double zSum = 0, pF = 0, refF = 0, pW = 0, refW = 0;
  int nF = 0, nW = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.pos[i].x < 0.1 || p.pos[i].x > 0.3) continue;
    const double ref = rho0 * kG * (H - p.pos[i].z);
    if (p.type[i] == 1 && p.pos[i].z < 1.5 * dp + 0.005) {
      zSum += p.pos[i].z, pF += p.press[i], refF += ref, ++nF;
    } else if (p.type[i] == 0 && std::abs(p.pos[i].z) < 1e-9) {  // the wall layer next to the fluid
      pW += p.press[i], refW += ref, ++nW;
    }
  }
  wallPressureError = (pW - refW) / refW;
  fluidPressureError = (pF - refF) / refF;
  const double gap = zSum / nF - 0.5 * dp;
  std::printf(
      "%s still tank: bottom fluid layer %.3f dp above the wall surface; fluid pressure %+.2f%%, "
      "wall-layer pressure %+.2f%% of rho0 g (H - z)\n",
      mdbc ? "mDBC" : "DBC ", gap / dp, 100 * fluidPressureError, 100 * wallPressureError);
  return gap / dp;
}
}  // namespace

TEST(Mdbc, StillTankHasNoGapAndWallPressureContinuesTheFluid) {
  double wallErrDbc = 0, fluidErrDbc = 0, wallErr = 0, fluidErr = 0;  // relative to rho0 g (H - z)
  const double gapDbc = bottomGap(false, wallErrDbc, fluidErrDbc);
  const double gap = bottomGap(true, wallErr, fluidErr);
  // The lattice puts the first fluid layer dp/2 above the surface; mDBC keeps it within a
  // quarter dp of that (no gap opens, none closes).
  EXPECT_GT(gap, 0.25);
  EXPECT_LT(gap, 0.75);
  EXPECT_GT(gapDbc, 0);
  EXPECT_LT(std::abs(fluidErr), 0.03);  // the hydrostatic test's tolerance
  EXPECT_LT(std::abs(wallErr), 0.03);   // the wall extrapolates the fluid's hydrostatic pressure
  EXPECT_LT(std::abs(wallErr), std::abs(wallErrDbc));  // closer than DBC's integrated wall density
}

// Archimedes: a cylinder of radius R held in still water feels rho0 g pi R^2 upwards (per unit depth).
TEST(Mdbc, SubmergedCylinderBuoyancy) {
  const double R = 0.05;
  test::Sim s = test::makeSim("examples/hydrostatic2d/hydrostatic2d.xml", [&](CaseDef& c) {
    fourLayerWalls(c);
    useMdbc(c);
    GeoCommand mk;
    mk.kind = GeoCommandKind::SetMkBound;
    mk.mk = 10;
    GeoCommand cyl;
    cyl.kind = GeoCommandKind::DrawCylinder;
    cyl.point = Real3{0.2, -1, 0.15};
    cyl.point2 = Real3{0.2, 1, 0.15};
    cyl.radius = R;
    c.commands.push_back(mk);
    c.commands.push_back(cyl);
    BodyDef b;
    b.mkBound = 10;
    c.bodies.push_back(b);
  });
  double fx = 0, fz = 0;
  int n = 0;
  s.runTo(1.0, [&](test::Sim& sim) {
    if (sim.time() < 0.5) return;
    const BodyLoad l = sim.sd().bodyLoads().at(0);
    fx += l.force.x, fz += l.force.z, ++n;
  });
  fx /= n, fz /= n;
  const double ref = s.g.root().params.rho0 * kG * kPi * R * R;
  std::printf(
      "buoyancy of a cylinder R = %.2f (D/dp = %.0f): Fz %.3f N/m against rho0 g pi R^2 = %.3f (%+.2f%%), "
      "Fx %.2e\n",
      R, 2 * R / s.c.dp, fz, ref, 100 * (fz - ref) / ref, fx);
  EXPECT_NEAR(fz, ref, 0.05 * ref);  // 5%: the SPH surface of a 10-dp disc lies within dp/10 of R
  EXPECT_LT(std::abs(fx), 0.01 * ref);
}
