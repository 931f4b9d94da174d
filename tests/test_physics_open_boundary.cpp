// Open boundaries (tests/cases/channel2d.xml): a periodic 2D channel fed by an inlet buffer with
// imposed velocity and drained by an outlet buffer with imposed pressure. Buffer particles that
// cross into the fluid become fluid and leave new buffer particles behind; outlet particles past
// the outer edge are removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SimHarness.h"

using namespace vrsph;

namespace {
/// Mean x-velocity and extreme densities of the fluid away from the buffers, -0.5 < x < 2.5 (the
/// buffer particles themselves are typed 2 in the snapshot).
struct Bulk {
  double u = 0, uMin = 1e9, uMax = -1e9, rhoMin = 1e9, rhoMax = -1e9;
  int n = 0;
};
Bulk bulk(const SnapshotData& s) {
  Bulk b;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != 1 || s.pos[i].x < -0.5 || s.pos[i].x > 2.5) continue;
    b.u += s.vel[i].x, ++b.n;
    b.uMin = std::min(b.uMin, double(s.vel[i].x)), b.uMax = std::max(b.uMax, double(s.vel[i].x));
    b.rhoMin = std::min(b.rhoMin, double(s.rho[i])), b.rhoMax = std::max(b.rhoMax, double(s.rho[i]));
  }
  b.u /= b.n;
  return b;
}
}  // namespace

// Uniform flow entering at U through the inlet and leaving through the outlet stays uniform:
// the buffers neither push nor pull, and they create as many particles as they remove.
TEST(OpenBoundary, UniformFlowStaysUniform) {
  test::Sim s = test::makeSim("tests/cases/channel2d.xml", [](CaseDef& c) {
    c.inout[0].velocityMode = 0;
    c.inout[0].velTimes = {0};
    c.inout[0].velValues = {1};
    for (int mk = 0; mk < 3; ++mk)
      c.initials.velocities.push_back(VelocityInit{mk, Real3{1, 0, 0}, false, {}, {}, {}});
  });
  const std::size_t n0 = s.sd().fluidCount();
  s.runTo(1.0);
  const Bulk b = bulk(s.snap());
  std::printf("uniform channel at t=1: u in [%.6f, %.6f], rho in [%.6f, %.6f], created %llu removed %llu\n",
              b.uMin, b.uMax, b.rhoMin, b.rhoMax, static_cast<unsigned long long>(s.sd().openCreated()),
              static_cast<unsigned long long>(s.sd().openRemoved()));
  EXPECT_NEAR(b.uMin, 1.0, 1e-3);
  EXPECT_NEAR(b.uMax, 1.0, 1e-3);
  EXPECT_NEAR(b.rhoMin, 1.0, 1e-3);
  EXPECT_NEAR(b.rhoMax, 1.0, 1e-3);
  // One time unit moves the flow 20 dp: 20 columns of 20 particles in and out.
  EXPECT_NEAR(double(s.sd().openCreated()), 400.0, 20.0);
  EXPECT_NEAR(double(s.sd().openRemoved()), 400.0, 20.0);
  EXPECT_LE(std::abs(double(s.sd().fluidCount()) - double(n0)), 20.0);  // within one column
  EXPECT_TRUE(s.sd().takeExcluded().empty());
  // The snapshot (and so the VTK "Type") marks exactly the particles inside the zones, x < -1 and
  // x > 3, as buffer: 4 layers of 20 at each end.
  const SnapshotData snap = s.snap();
  int buffer = 0, misplaced = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const bool inZone = snap.pos[i].x < -1 || snap.pos[i].x > 3;
    buffer += snap.type[i] == 2;
    misplaced += (snap.type[i] == 2) != inZone;
  }
  EXPECT_EQ(misplaced, 0);
  EXPECT_NEAR(double(buffer), 160.0, 20.0);
}

// From rest, the inlet ramps U up over 1 s: after the acoustic transient the channel carries U
// everywhere, at the density the outlet imposes, with the particle count back to its start.
TEST(OpenBoundary, RampedInflowReachesInletVelocity) {
  test::Sim s = test::makeSim("tests/cases/channel2d.xml");
  const std::size_t n0 = s.sd().fluidCount();
  s.runTo(4.0);
  const Bulk b = bulk(s.snap());
  std::printf(
      "ramped channel at t=4: mean u %.4f (u in [%.4f, %.4f]), rho in [%.4f, %.4f], fluid %zu of %zu\n", b.u,
      b.uMin, b.uMax, b.rhoMin, b.rhoMax, s.sd().fluidCount(), n0);
  EXPECT_NEAR(b.u, 1.0, 0.03);  // 3%: what is left of the acoustic transient at c0 = 15 U
  EXPECT_GT(b.uMin, 0.9);
  EXPECT_LT(b.uMax, 1.1);
  EXPECT_NEAR(b.rhoMin, 1.0, 0.02);
  EXPECT_NEAR(b.rhoMax, 1.0, 0.02);
  EXPECT_NEAR(double(s.sd().fluidCount()), double(n0), 0.03 * double(n0));
  EXPECT_GT(s.sd().openCreated(), 1000u);
  EXPECT_TRUE(s.sd().takeExcluded().empty());
}

// The same in 3D (tests/cases/channel3d.xml, periodic in y and z): zone3d buffers keep a uniform
// stream uniform and replace, column for column, what leaves.
TEST(OpenBoundary, UniformFlowStaysUniformIn3D) {
  test::Sim s = test::makeSim("tests/cases/channel3d.xml", [](CaseDef& c) {
    c.inout[0].velocityMode = 0;
    c.inout[0].velTimes = {0};
    c.inout[0].velValues = {1};
    for (int mk = 0; mk < 3; ++mk)
      c.initials.velocities.push_back(VelocityInit{mk, Real3{1, 0, 0}, false, {}, {}, {}});
  });
  const std::size_t n0 = s.sd().fluidCount();
  s.runTo(0.5);
  double uMin = 1e9, uMax = -1e9, vMax = 0, rhoErr = 0;
  const SnapshotData p = s.snap();
  for (std::size_t i = 0; i < p.size(); ++i) {
    uMin = std::min(uMin, double(p.vel[i].x)), uMax = std::max(uMax, double(p.vel[i].x));
    vMax = std::max(vMax, std::hypot(double(p.vel[i].y), double(p.vel[i].z)));
    rhoErr = std::max(rhoErr, std::abs(double(p.rho[i]) - 1));
  }
  std::printf(
      "uniform 3D channel at t=0.5: u in [%.6f, %.6f], |v_yz| <= %.1e, |rho - 1| <= %.1e, created %llu "
      "removed %llu\n",
      uMin, uMax, vMax, rhoErr, static_cast<unsigned long long>(s.sd().openCreated()),
      static_cast<unsigned long long>(s.sd().openRemoved()));
  EXPECT_NEAR(uMin, 1.0, 1e-3);
  EXPECT_NEAR(uMax, 1.0, 1e-3);
  EXPECT_LT(vMax, 1e-3);
  EXPECT_LT(rhoErr, 1e-3);
  // Half a time unit moves the flow 10 dp: 10 layers of 12 x 12 particles in and out.
  EXPECT_NEAR(double(s.sd().openCreated()), 1440.0, 144.0);
  EXPECT_NEAR(double(s.sd().openRemoved()), 1440.0, 144.0);
  EXPECT_LE(std::abs(double(s.sd().fluidCount()) - double(n0)), 144.0);  // within one layer
}

// With the outlet only, the channel drains: the particle count falls as particles leave, and the
// driver's particle-steps (run.json's throughput) count each step at the particles it advanced.
TEST(OpenBoundary, DrainingChannelCountsParticleStepsAsTheyHappen) {
  test::Sim s = test::makeSim("tests/cases/channel2d.xml", [](CaseDef& c) {
    c.inout.erase(c.inout.begin());  // mk 1, the inlet buffer, becomes plain fluid
    for (int mk = 0; mk < 3; ++mk)
      c.initials.velocities.push_back(VelocityInit{mk, Real3{1, 0, 0}, false, {}, {}, {}});
  });
  const std::size_t n0 = s.sd().particleCount();
  double expected = 0;
  std::size_t before = n0;
  std::int64_t steps = 0;
  s.runTo(0.5, [&](test::Sim& sim) {
    expected += static_cast<double>(before);  // one subdomain, no LTS: one local step per global step
    before = sim.sd().particleCount();
    ++steps;
  });
  const std::size_t n1 = s.sd().particleCount();
  std::printf("draining channel to t=0.5: %zu -> %zu particles over %lld steps, %llu removed\n", n0, n1,
              static_cast<long long>(steps), static_cast<unsigned long long>(s.sd().openRemoved()));
  // Half a time unit carries 10 columns of 20 particles out, and none come in.
  EXPECT_NEAR(double(n0 - n1), 200.0, 20.0);
  EXPECT_EQ(s.sd().openCreated(), 0u);
  EXPECT_EQ(s.solver.driver->particleSteps(), expected);
  EXPECT_GT(s.solver.driver->particleSteps(), double(n1) * double(steps) + 50.0 * double(steps));
}
