// Long runs, not part of the CI suite (label "long": ctest -L long, or the program itself; about
// a minute each on one core): how far particles of a still tank creep over 1e5 time steps, in the
// precision of the build (docs/results/precision.md has both). The tank is
// examples/hydrostatic2d (dynamic boundary particles, dp 0.01 m, 1200 fluid particles, c0 = 20
// sqrt(g H)); the acoustic transient of the start is over by step 1e4 (t of about 1 s), which is
// where the displacements are measured from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "SimHarness.h"

using namespace vrsph;

namespace {

struct Drift {
  double mean = 0, max = 0;  // |x(t) - x(t_ref)| over the fluid, in dp
  double zMean = 0;          // mean vertical displacement, in dp
  double vMax = 0, vMean = 0;
};

Drift driftSince(const std::unordered_map<ParticleId, Real3>& ref, const SnapshotData& s, double dp) {
  Drift d;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != static_cast<std::uint8_t>(ParticleType::Fluid)) continue;
    const auto it = ref.find(s.id[i]);
    if (it == ref.end()) continue;
    const double r = double(norm(s.pos[i] - it->second)) / dp;
    d.mean += r, d.max = std::max(d.max, r), d.zMean += double(s.pos[i].z - it->second.z) / dp;
    const double v = double(norm(s.vel[i]));
    d.vMax = std::max(d.vMax, v), d.vMean += v;
    ++n;
  }
  if (n > 0) d.mean /= double(n), d.zMean /= double(n), d.vMean /= double(n);
  return d;
}

}  // namespace

TEST(LongDrift, StillTankOver1e5Steps) {
  test::Sim s = test::makeSim("examples/hydrostatic2d/hydrostatic2d.xml", [](CaseDef& c) {
    c.dp = 0.01;
    c.params.timeMax = 1e9;  // the steps below end the run
  });
  const double dp = s.c.dp, g = 9.81;
  const std::size_t nFluid = s.sd().fluidCount();
  constexpr long kRef = 10000, kEnd = 100000;
  std::unordered_map<ParticleId, Real3> ref;
  Drift d;
  std::printf("precision %s, %zu fluid particles\n", kPrecisionName, nFluid);
  for (long k = 1; k <= kEnd; ++k) {
    s.solver.driver->advance();
    if (k == kRef) {
      const SnapshotData r = s.snap();
      for (std::size_t i = 0; i < r.size(); ++i)
        if (r.type[i] == static_cast<std::uint8_t>(ParticleType::Fluid)) ref[r.id[i]] = r.pos[i];
    }
    if (k >= kRef && k % 10000 == 0) {
      d = driftSince(ref, s.snap(), dp);
      std::printf(
          "step %6ld t = %7.4f s: since step %ld mean |dx| %.4f dp, max %.4f dp, mean dz %+.4f dp; "
          "|v| mean %.2e max %.2e m/s\n",
          k, s.time(), kRef, d.mean, d.max, d.zMean, d.vMean, d.vMax);
      std::fflush(stdout);  // progress of a long run, also when it is cut short
    }
  }
  const double H = 0.3;
  EXPECT_EQ(s.sd().fluidCount(), nFluid);  // nothing leaked or was excluded
  // What the tank does after the transient is the slow circulation dynamic boundaries leave (mean
  // |v| about 5e-4 m/s): over 9e4 steps the particles creep by 0.41 (double) and 0.46 (mixed) dp
  // on average, 1.7 and 1.5 dp at most (2026-12-21), and the bounds are about 1.7x that. The level
  // does not settle: a biased rounding of the integration would move the mean height, measured
  // +0.0004 and -0.0042 dp, bounded at 0.02 dp.
  EXPECT_LT(d.mean, 0.75);
  EXPECT_LT(d.max, 3.0);
  EXPECT_LT(std::fabs(d.zMean), 0.02);
  EXPECT_LT(d.vMax, 0.02 * std::sqrt(g * H));
}
