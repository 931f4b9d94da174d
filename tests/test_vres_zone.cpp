// Variable-resolution interfaces: classification of points (fluid, buffer, fixed, out) for a
// child's box and a hole in 2D and 3D, the interface normal, tangential shifting, the mass-flux
// sign and creation rule, and the interface points on the buffer's far edge.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "physics/VresZone.h"
#include "src_mr/InterfacePoints.h"

namespace vrsph {
namespace {

// Dyadic sizes, so that the band edges below are exact in binary.
VresBox box(Real3 lo, Real3 hi, int inside, real width = 0.25, real margin = 0.5) {
  VresBox b;
  b.lo = lo;
  b.hi = hi;
  b.inside = inside;
  b.width = width;
  b.margin = margin;
  b.partner = 1;
  return b;
}

int kindAt(const VresBox& b, Real3 x, int dim) {
  return vresClassify(&b, 1, x, dim).kind;
}

void expectVec(Real3 a, Real3 b, real tol = 0) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// ---- classification --------------------------------------------------------------------------

TEST(VresClassify, ChildBox2dIgnoresFlatY) {
  const VresBox b = box(make3(0, 0, 0), make3(1, 0, 1), +1);
  for (real y : {real(0), real(-7), real(100)}) {  // y is flat: any value classifies the same
    SCOPED_TRACE(y);
    EXPECT_EQ(kindAt(b, make3(0.5, y, 0.5), 2), kVresFluid);
    EXPECT_EQ(kindAt(b, make3(1, y, 0.5), 2), kVresFluid);  // on the interface: beyond = 0
    EXPECT_EQ(kindAt(b, make3(1.125, y, 0.5), 2), kVresBuffer);
    EXPECT_EQ(kindAt(b, make3(1.25, y, 0.5), 2), kVresBuffer);  // beyond == width: still buffer
    EXPECT_EQ(kindAt(b, make3(1.5, y, 0.5), 2), kVresFixed);
    EXPECT_EQ(kindAt(b, make3(1.75, y, 0.5), 2), kVresFixed);  // beyond == width + margin
    EXPECT_EQ(kindAt(b, make3(1.875, y, 0.5), 2), kVresOut);
    EXPECT_EQ(kindAt(b, make3(0.5, y, -0.125), 2), kVresBuffer);
    // Corners: L-infinity, so the shell has square corners.
    EXPECT_EQ(kindAt(b, make3(1.25, y, 1.25), 2), kVresBuffer);
    EXPECT_EQ(kindAt(b, make3(1.125, y, 1.5), 2), kVresFixed);
    EXPECT_EQ(kindAt(b, make3(-1, y, -1), 2), kVresOut);
  }
  EXPECT_DOUBLE_EQ(vresBeyond(b, make3(0.5, 0, 0.5), 2), -0.5);
  EXPECT_DOUBLE_EQ(vresBeyond(b, make3(0.25, 0, 0.5), 2), -0.25);
  EXPECT_DOUBLE_EQ(vresBeyond(b, make3(1.5, 0, 1.25), 2), 0.5);
}

TEST(VresClassify, Hole2d) {
  const VresBox b = box(make3(0, 0, 0), make3(4, 0, 4), -1);
  for (real y : {real(0), real(50)}) {
    SCOPED_TRACE(y);
    EXPECT_EQ(kindAt(b, make3(-1, y, 2), 2), kVresFluid);
    EXPECT_EQ(kindAt(b, make3(0, y, 2), 2), kVresFluid);
    EXPECT_EQ(kindAt(b, make3(0.125, y, 2), 2), kVresBuffer);
    EXPECT_EQ(kindAt(b, make3(0.25, y, 2), 2), kVresBuffer);
    EXPECT_EQ(kindAt(b, make3(3.5, y, 2), 2), kVresFixed);
    EXPECT_EQ(kindAt(b, make3(2, y, 3.25), 2), kVresFixed);
    EXPECT_EQ(kindAt(b, make3(2, y, 2), 2), kVresOut);           // the hole's centre belongs to the child
    EXPECT_EQ(kindAt(b, make3(0.125, y, 3.5), 2), kVresBuffer);  // the nearest face decides
  }
  EXPECT_DOUBLE_EQ(vresBeyond(b, make3(0.5, 0, 3.75), 2), 0.25);
  EXPECT_DOUBLE_EQ(vresBeyond(b, make3(-1, 0, 2), 2), -1);
}

TEST(VresClassify, ChildBoxAndHole3d) {
  const VresBox c = box(make3(0, 0, 0), make3(1, 1, 1), +1);
  EXPECT_EQ(kindAt(c, make3(0.5, 0.5, 0.5), 3), kVresFluid);
  EXPECT_EQ(kindAt(c, make3(0.5, 1.125, 0.5), 3), kVresBuffer);  // y counts in 3D
  EXPECT_EQ(kindAt(c, make3(0.5, 1.5, 0.5), 3), kVresFixed);
  EXPECT_EQ(kindAt(c, make3(0.5, 2, 0.5), 3), kVresOut);
  EXPECT_EQ(kindAt(c, make3(0.5, 1.125, 0.5), 2), kVresFluid);     // ... and not in 2D
  EXPECT_EQ(kindAt(c, make3(1.25, -0.25, 1.25), 3), kVresBuffer);  // the corner of the shell
  EXPECT_EQ(kindAt(c, make3(1.25, -0.375, 1.25), 3), kVresFixed);
  const VresBox h = box(make3(0, 0, 0), make3(4, 4, 4), -1);
  EXPECT_EQ(kindAt(h, make3(2, -0.5, 2), 3), kVresFluid);
  EXPECT_EQ(kindAt(h, make3(2, 0.125, 2), 3), kVresBuffer);
  EXPECT_EQ(kindAt(h, make3(2, 3.5, 2), 3), kVresFixed);
  EXPECT_EQ(kindAt(h, make3(2, 2, 2), 3), kVresOut);
  EXPECT_EQ(kindAt(h, make3(0.5, 0.5, 0.5), 3), kVresFixed);  // 0.5 from three faces at once
}

TEST(VresClassify, SeveralInterfacesLargestBeyondDecides) {
  // A child's own box [0, 8]^2 with the hole [2, 4]^2 of its own child.
  const VresBox b[2] = {box(make3(0, 0, 0), make3(8, 0, 8), +1), box(make3(2, 0, 2), make3(4, 0, 4), -1)};
  VresPlace s = vresClassify(b, 2, make3(6, 0, 6), 2);
  EXPECT_EQ(s.kind, kVresFluid);
  EXPECT_EQ(s.iface, -1);
  EXPECT_LE(s.beyond, 0);
  s = vresClassify(b, 2, make3(2.125, 0, 3), 2);
  EXPECT_EQ(s.kind, kVresBuffer);
  EXPECT_EQ(s.iface, 1);
  EXPECT_DOUBLE_EQ(s.beyond, 0.125);
  s = vresClassify(b, 2, make3(3, 0, 3), 2);
  EXPECT_EQ(s.kind, kVresOut);
  EXPECT_EQ(s.iface, 1);
  s = vresClassify(b, 2, make3(8.5, 0, 3), 2);
  EXPECT_EQ(s.kind, kVresFixed);
  EXPECT_EQ(s.iface, 0);
  // Equal beyond: the lowest index.
  const VresBox twin[2] = {b[1], b[1]};
  EXPECT_EQ(vresClassify(twin, 2, make3(2.125, 0, 3), 2).iface, 0);
  // No interfaces: everything is fluid.
  s = vresClassify(b, 0, make3(100, 0, 100), 2);
  EXPECT_EQ(s.kind, kVresFluid);
  EXPECT_EQ(s.iface, -1);
}

// ---- normals and shifting --------------------------------------------------------------------

TEST(VresNormal, PointsFromTheBufferTowardTheFluid) {
  const VresBox c = box(make3(0, 0, 0), make3(1, 1, 1), +1);
  expectVec(vresNormal(c, make3(1.1, 0.5, 0.5), 3), make3(-1, 0, 0));
  expectVec(vresNormal(c, make3(-0.1, 0.5, 0.5), 3), make3(1, 0, 0));
  expectVec(vresNormal(c, make3(0.5, 1.1, 0.5), 3), make3(0, -1, 0));
  expectVec(vresNormal(c, make3(0.5, 0.5, -0.2), 3), make3(0, 0, 1));
  expectVec(vresNormal(c, make3(1.1, 0.5, 1.15), 3), make3(0, 0, -1));       // the largest component
  expectVec(vresNormal(c, make3(1.125, 1.125, 1.125), 3), make3(-1, 0, 0));  // corner: lowest axis
  expectVec(vresNormal(c, make3(0.5, 1.1, 1.05), 2), make3(0, 0, -1));       // 2D: y ignored
  expectVec(vresNormal(c, make3(1.125, 0, 1.125), 2), make3(-1, 0, 0));
  const VresBox h = box(make3(0, 0, 0), make3(2, 2, 2), -1);
  expectVec(vresNormal(h, make3(0.1, 1, 1), 3), make3(-1, 0, 0));
  expectVec(vresNormal(h, make3(1.9, 1, 1), 3), make3(1, 0, 0));
  expectVec(vresNormal(h, make3(1, 1.95, 1), 3), make3(0, 1, 0));
  expectVec(vresNormal(h, make3(1, 0.05, 1.9), 3), make3(0, -1, 0));
  expectVec(vresNormal(h, make3(0.25, 1, 0.25), 3), make3(-1, 0, 0));  // tie: lowest axis
  expectVec(vresNormal(h, make3(1, 0.01, 1.9), 2), make3(0, 0, 1));    // 2D: y ignored
}

// In the buffer, a small step along the normal always lowers beyond (moves toward the fluid).
TEST(VresNormal, StepAlongTheNormalLowersBeyond) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<real> u(-1, 3);
  for (int dim : {2, 3}) {
    for (int inside : {+1, -1}) {
      const VresBox b = box(make3(0, 0, 0), make3(2, 2, 2), inside);
      int tested = 0;
      for (int k = 0; k < 20000; ++k) {
        const Real3 x = make3(u(rng), dim == 2 ? 0 : u(rng), u(rng));
        const real d = vresBeyond(b, x, dim);
        if (!(d > 0 && d <= b.width)) continue;
        const Real3 n = vresNormal(b, x, dim);
        EXPECT_DOUBLE_EQ(norm(n), 1);
        EXPECT_LT(vresBeyond(b, x + real(1e-3) * n, dim), d) << dim << " " << inside;
        ++tested;
      }
      EXPECT_GT(tested, 100);
    }
  }
}

TEST(VresTangential, RemovesTheNormalComponent) {
  expectVec(vresTangential(make3(1, 2, 3), make3(0, 0, 1)), make3(1, 2, 0));
  expectVec(vresTangential(make3(1, 2, 3), make3(-1, 0, 0)), make3(0, 2, 3));
  const Real3 n = make3(0.6, 0, 0.8);
  const Real3 t = vresTangential(make3(0.3, -0.2, 0.5), n);
  EXPECT_NEAR(dot(t, n), 0, 1e-15);
  expectVec(t + dot(make3(0.3, -0.2, 0.5), n) * n, make3(0.3, -0.2, 0.5), 1e-15);
}

// ---- mass flux and creation ------------------------------------------------------------------

TEST(InterfaceMassFlux, PositiveForInflowRelativeToThePoint) {
  const Real3 n = make3(0, 0, 1);  // into the buffer
  EXPECT_DOUBLE_EQ(interfaceMassFlux(1000, make3(0, 0, 2), Real3{}, n, 0.01, 1e-3), 1000 * 2 * 0.01 * 1e-3);
  EXPECT_DOUBLE_EQ(interfaceMassFlux(1000, make3(0, 0, -2), Real3{}, n, 0.01, 1e-3), -0.02);
  EXPECT_DOUBLE_EQ(interfaceMassFlux(1000, make3(5, 3, 0), Real3{}, n, 0.01, 1e-3), 0);  // tangential
  // Relative to a moving point: a point moving with the fluid sees none.
  EXPECT_DOUBLE_EQ(interfaceMassFlux(1000, make3(0, 0, 2), make3(1, 0, 2), n, 0.01, 1e-3), 0);
  EXPECT_DOUBLE_EQ(interfaceMassFlux(1000, make3(0, 0, 0), make3(0, 0, -1), n, 0.01, 1e-3), 0.01);
}

TEST(InterfaceSpawn, OneParticlePerCallAndBoundedDebt) {
  real m = 0.5;
  EXPECT_EQ(interfaceSpawn(m, 1), 0);
  EXPECT_EQ(m, 0.5);
  m = 1;
  EXPECT_EQ(interfaceSpawn(m, 1), 1);
  EXPECT_EQ(m, 0);
  m = 2.5;
  EXPECT_EQ(interfaceSpawn(m, 1), 1);
  EXPECT_EQ(m, 1.5);
  EXPECT_EQ(interfaceSpawn(m, 1), 1);
  EXPECT_EQ(m, 0.5);
  EXPECT_EQ(interfaceSpawn(m, 1), 0);
  m = -0.75;
  EXPECT_EQ(interfaceSpawn(m, 1), 0);
  EXPECT_EQ(m, -0.75);
  m = -30;
  EXPECT_EQ(interfaceSpawn(m, 1), 0);
  EXPECT_EQ(m, -1);
}

TEST(InterfaceSpawn, SteadyInflowConservesMassAndReversalIsBounded) {
  const real pm = 0.008;  // 1000 * 0.02^2 * 0.02: a 3D particle of dp = 0.02 at rho0 = 1000
  const Real3 n = make3(1, 0, 0);
  const real dt = 1e-4, area = 0.02 * 0.02;
  const real flux = interfaceMassFlux(1000, make3(0.5, 0, 0), Real3{}, n, area, dt);
  real m = 0;
  int spawned = 0;
  const int steps = 20100;  // 50.25 particles: no spawn sits on a rounding edge
  for (int k = 0; k < steps; ++k) {
    m += flux;
    spawned += interfaceSpawn(m, pm);
  }
  // The particles and the remainder hold all the mass that flowed in.
  EXPECT_NEAR(spawned * pm + m, steps * flux, 1e-12);
  EXPECT_LT(m, pm);
  EXPECT_EQ(spawned, static_cast<int>(std::floor(steps * flux / pm + 1e-9)));
  // Long outflow, then inflow: creation resumes after at most one particle's mass of debt.
  for (int k = 0; k < steps; ++k) {
    m -= flux;
    spawned += interfaceSpawn(m, pm);
  }
  EXPECT_DOUBLE_EQ(m, -pm);
  int resumed = 0;
  while (interfaceSpawn(m += flux, pm) == 0) ++resumed;
  EXPECT_LE((resumed + 1) * flux, 2 * pm + flux);
  EXPECT_GE((resumed + 1) * flux, 2 * pm - flux);
}

TEST(InterfaceSpawn, PositionIsHalfADpIntoTheBuffer) {
  const VresBox b = box(make3(0, 0, 0), make3(1, 1, 1), +1);
  const real dp = 0.0625;
  const Real3 x = make3(1.25, 0.5, 0.5);  // on the far edge
  const Real3 n = vresNormal(b, x, 3);
  const Real3 s = interfaceSpawnPosition(x, n, dp);
  EXPECT_DOUBLE_EQ(vresBeyond(b, s, 3), b.width - dp / 2);
  EXPECT_EQ(kindAt(b, s, 3), kVresBuffer);
}

// ---- interface points ------------------------------------------------------------------------

const Real3 kFarMin = make3(-100, -100, -100), kFarMax = make3(100, 100, 100);

struct PointChecks {
  real area = 0;
  int n = 0;
};

/// Checks every point lies on the far edge with the normal of vresNormal and no point repeats.
PointChecks checkPoints(const std::vector<InterfacePoint>& pts, const VresBox& b, int dim, int iface) {
  PointChecks c;
  std::set<std::tuple<long, long, long>> seen;
  for (const InterfacePoint& q : pts) {
    EXPECT_NEAR(vresBeyond(b, q.pos, dim), b.width, 1e-12);
    expectVec(q.normal, vresNormal(b, q.pos, dim));
    EXPECT_EQ(q.iface, iface);
    const auto key =
        std::make_tuple(std::lround(q.pos.x * 1e9), std::lround(q.pos.y * 1e9), std::lround(q.pos.z * 1e9));
    EXPECT_TRUE(seen.insert(key).second) << "duplicate point " << q.pos.x << " " << q.pos.y << " " << q.pos.z;
    c.area += q.area;
    ++c.n;
  }
  return c;
}

TEST(InterfacePoints, ChildBox2dPerimeterOverDp) {
  const VresBox b = box(make3(0, 0.5, 0), make3(1, 0.5, 0.5), +1);  // far edge [-0.25, 1.25] x [-0.25, 0.75]
  const real dp = 0.05;
  const auto pts = interfacePoints(b, 3, dp, 2, kFarMin, kFarMax);
  const real perimeter = 2 * (1.5 + 1.0);
  EXPECT_EQ(pts.size(), static_cast<std::size_t>(std::lround(perimeter / dp)));  // 100
  const PointChecks c = checkPoints(pts, b, 2, 3);
  EXPECT_NEAR(c.area, perimeter, 1e-12);
  for (const auto& q : pts) {
    EXPECT_NEAR(q.area, dp, 1e-12);
    EXPECT_EQ(q.pos.y, 0.5);  // the box's plane
  }
  // Order: the x lo face first, lowest z first.
  expectVec(pts.front().pos, make3(-0.25, 0.5, -0.225), 1e-12);
  expectVec(pts.front().normal, make3(1, 0, 0));
  // Deterministic.
  const auto again = interfacePoints(b, 3, dp, 2, kFarMin, kFarMax);
  ASSERT_EQ(again.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) expectVec(again[i].pos, pts[i].pos);
}

TEST(InterfacePoints, ChildBox3dSurfaceOverDpSquared) {
  const VresBox b = box(make3(0, 0, 0), make3(1, 0.75, 0.5), +1);  // far edge 1.5 x 1.25 x 1.0
  const real dp = 0.05;
  const auto pts = interfacePoints(b, 0, dp, 3, kFarMin, kFarMax);
  const real surface = 2 * (1.5 * 1.25 + 1.5 * 1.0 + 1.25 * 1.0);
  EXPECT_EQ(pts.size(), static_cast<std::size_t>(std::lround(surface / (dp * dp))));  // 3700
  const PointChecks c = checkPoints(pts, b, 3, 0);
  EXPECT_NEAR(c.area, surface, 1e-10);
  for (const auto& q : pts) EXPECT_NEAR(q.area, dp * dp, 1e-14);
}

TEST(InterfacePoints, HoleIsShrunkByTheWidthWithOutwardNormals) {
  const real dp = 0.05;
  const VresBox h2 = box(make3(0, 0, 0), make3(2, 0, 1), -1);  // far edge [0.25, 1.75] x [0.25, 0.75]
  const auto p2 = interfacePoints(h2, 1, dp, 2, kFarMin, kFarMax);
  EXPECT_EQ(p2.size(), static_cast<std::size_t>(std::lround(2 * (1.5 + 0.5) / dp)));
  EXPECT_NEAR(checkPoints(p2, h2, 2, 1).area, 4.0, 1e-12);
  expectVec(p2.front().normal, make3(-1, 0, 0));                 // the x lo face of a hole: out of it
  const VresBox h3 = box(make3(0, 0, 0), make3(2, 1.5, 1), -1);  // far edge 1.5 x 1.0 x 0.5
  const auto p3 = interfacePoints(h3, 1, dp, 3, kFarMin, kFarMax);
  const real surface = 2 * (1.5 * 1.0 + 1.5 * 0.5 + 1.0 * 0.5);
  EXPECT_EQ(p3.size(), static_cast<std::size_t>(std::lround(surface / (dp * dp))));
  EXPECT_NEAR(checkPoints(p3, h3, 3, 1).area, surface, 1e-10);
  // A hole no wider than its two buffers has no far edge.
  EXPECT_TRUE(interfacePoints(box(make3(0, 0, 0), make3(0.5, 2, 2), -1), 0, dp, 3, kFarMin, kFarMax).empty());
}

TEST(InterfacePoints, ExtentNotAMultipleOfDpKeepsTheArea) {
  const VresBox b = box(make3(0, 0, 0), make3(1, 0, 0.5), +1);        // far edge 1.5 x 1.0
  const auto pts = interfacePoints(b, 0, 0.07, 2, kFarMin, kFarMax);  // 21.4 and 14.3 cells
  EXPECT_EQ(pts.size(), 2u * (21 + 14));
  EXPECT_NEAR(checkPoints(pts, b, 2, 0).area, 5.0, 1e-12);
}

TEST(InterfacePoints, ClippedAtTheDomainEdge) {
  const real dp = 0.05;
  // The box touches the domain's x minimum: no inflow through x lo, and the z faces lose the
  // cells of the strip beyond the domain edge.
  const VresBox b = box(make3(0, 0, 0), make3(1, 0, 0.5), +1);  // far edge [-0.25, 1.25] x [-0.25, 0.75]
  const auto pts = interfacePoints(b, 0, dp, 2, make3(0, 0, -1), make3(3, 0, 3));
  EXPECT_EQ(pts.size(), 100u - 20u - 2u * 5u);
  for (const auto& q : pts) {
    EXPECT_GT(q.pos.x, 0);
    EXPECT_NE(q.normal.x, 1);  // the x lo face is gone
  }
  const PointChecks c = checkPoints(pts, b, 2, 0);
  EXPECT_NEAR(c.area, 2 * 1.25 + 1.0, 1e-12);
  // In 3D, a box in a domain corner: three far faces go.
  const VresBox b3 = box(make3(0, 0, 0), make3(1, 1, 1), +1);
  const auto p3 = interfacePoints(b3, 0, dp, 3, make3(0, 0, 0), make3(5, 5, 5));
  EXPECT_EQ(p3.size(), 3u * 25u * 25u);  // the three upper faces, each 1.25 x 1.25 inside
  // Entirely outside the domain: nothing.
  EXPECT_TRUE(interfacePoints(b3, 0, dp, 3, make3(10, 10, 10), make3(20, 20, 20)).empty());
}

}  // namespace
}  // namespace vrsph
