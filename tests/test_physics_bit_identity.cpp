// Single-resolution runs stay bit for bit what they were before the case model became a list of
// subdomains (docs/design.md, variable resolution): a hash of the particle state after a fixed
// number of global steps, on the CPU backend, against the value recorded at commit a221fd2 (the
// last single-resolution-only version). The cases cover DBC, mDBC, open boundaries, periodic
// axes with laminar viscosity, and shifting. A change of compiler or of its flags (FMA
// contraction) may change the last bits legitimately: then re-record the values from a build of
// a221fd2 with the same compiler, never from the code under test. The values are the double
// build's: the mixed build (docs/design.md, "Precision") has no earlier version to equal, and skips.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "SimHarness.h"

using namespace vrsph;

namespace {

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t bytes) {
  const auto* c = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= c[i];
    h *= 1099511628211ull;
  }
  return h;
}

/// Hash of positions, velocities, densities and ids (in the snapshot's order) and of the time.
std::uint64_t stateHash(test::Sim& s) {
  const SnapshotData d = s.snap();
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < d.size(); ++i) {
    h = fnv(h, &d.pos[i], sizeof(Real3));
    h = fnv(h, &d.vel[i], sizeof(Real3));
    h = fnv(h, &d.rho[i], sizeof(real));
    const std::uint64_t id = d.id[i];
    h = fnv(h, &id, sizeof id);
  }
  const double t = s.time();
  return fnv(h, &t, sizeof t);
}

std::uint64_t runSteps(const char* xml, int steps, const std::function<void(CaseDef&)>& adjust = {}) {
  test::Sim s = test::makeSim(xml, adjust);
  for (int k = 0; k < steps; ++k) s.solver.driver->advance();
  const std::uint64_t h = stateHash(s);
  std::printf("%s after %d steps: t = %.17g, %zu particles, hash 0x%016llx\n", xml, steps, s.time(),
              s.sd().particleCount(), static_cast<unsigned long long>(h));
  return h;
}

void coarse(CaseDef& c, real dp) {
  c.dp = dp;
}

}  // namespace

TEST(BitIdentity, DamBreakDbc) {
  if (sizeof(freal) != sizeof(double)) GTEST_SKIP() << "the recorded states are the double build\'s";
  const std::uint64_t h =
      runSteps("examples/dambreak2d/dambreak2d.xml", 40, [](CaseDef& c) { coarse(c, 0.02); });
  EXPECT_EQ(h, 0xcc02d383f253b8d7ull);
}

TEST(BitIdentity, HydrostaticMdbc) {
  if (sizeof(freal) != sizeof(double)) GTEST_SKIP() << "the recorded states are the double build\'s";
  const std::uint64_t h =
      runSteps("examples/hydrostatic2d/hydrostatic2d_mdbc.xml", 40, [](CaseDef& c) { coarse(c, 0.02); });
  EXPECT_EQ(h, 0x98a24801ba281ecfull);
}

TEST(BitIdentity, OpenBoundaryChannel) {
  if (sizeof(freal) != sizeof(double)) GTEST_SKIP() << "the recorded states are the double build\'s";
  const std::uint64_t h = runSteps("tests/cases/channel2d.xml", 300);
  EXPECT_EQ(h, 0x3c51bad4c8cb1f7cull);
}

TEST(BitIdentity, PoiseuillePeriodic) {
  if (sizeof(freal) != sizeof(double)) GTEST_SKIP() << "the recorded states are the double build\'s";
  const std::uint64_t h = runSteps("examples/poiseuille2d/poiseuille2d.xml", 40);
  EXPECT_EQ(h, 0xfba26483bcc08aafull);
}

TEST(BitIdentity, TaylorGreenShifting) {
  if (sizeof(freal) != sizeof(double)) GTEST_SKIP() << "the recorded states are the double build\'s";
  const std::uint64_t h = runSteps("examples/taylorgreen2d/taylorgreen2d.xml", 30);
  EXPECT_EQ(h, 0xbf87cc80732a4099ull);
}
