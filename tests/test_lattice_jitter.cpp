// The disordered start (case/LatticeJitter.h, `vrsph run --jitter`): every fluid particle moves by
// at most the fraction of its own subdomain's dp along each axis of the plane, walls stay, and a
// seed gives the same start every time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "SimHarness.h"
#include "case/LatticeJitter.h"

using namespace vrsph;

TEST(LatticeJitter, MovesFluidWithinTheFractionOfItsDpAndRepeatsPerSeed) {
  const CaseDef c = readCaseXml(test::sourcePath("examples/vres2d/vres_tank2d.xml"));
  const GeneratedCase g0 = generateCase(c);
  ASSERT_EQ(g0.subdomains.size(), 2u);  // the root at dp 0.02 and the box at 0.01
  GeneratedCase g = g0, same = g0, other = g0;
  constexpr double kF = 0.2;
  jitterFluid(g, kF, 7);
  jitterFluid(same, kF, 7);
  jitterFluid(other, kF, 8);
  for (std::size_t k = 0; k < g.subdomains.size(); ++k) {
    const ParticleSet& a = g0.subdomains[k].particles;
    const ParticleSet& b = g.subdomains[k].particles;
    const double dp = g.subdomains[k].params.dp;
    ASSERT_EQ(a.size(), b.size());
    double largest = 0, meanAbs = 0;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double dx = b.pos[i].x - a.pos[i].x, dy = b.pos[i].y - a.pos[i].y, dz = b.pos[i].z - a.pos[i].z;
      if (i < a.nBound) {
        EXPECT_EQ(dx, 0) << "wall particle " << i << " moved";
        EXPECT_EQ(dz, 0) << "wall particle " << i << " moved";
        continue;
      }
      EXPECT_EQ(dy, 0) << "a 2D case keeps y";
      EXPECT_LE(std::max(std::abs(dx), std::abs(dz)), kF * dp * (1 + 1e-9));
      largest = std::max({largest, std::abs(dx), std::abs(dz)});
      meanAbs += std::abs(dx) + std::abs(dz);
      differing += other.subdomains[k].particles.pos[i].x != b.pos[i].x;
      EXPECT_EQ(same.subdomains[k].particles.pos[i].x, b.pos[i].x);
      EXPECT_EQ(same.subdomains[k].particles.pos[i].z, b.pos[i].z);
    }
    const std::size_t nFluid = a.size() - a.nBound;
    ASSERT_GT(nFluid, 500u);
    meanAbs /= 2.0 * double(nFluid);
    // Uniform on [-F dp, F dp]: the mean |offset| is F dp / 2, the largest of thousands close to F dp.
    EXPECT_NEAR(meanAbs, 0.5 * kF * dp, 0.05 * kF * dp) << "subdomain " << k;
    EXPECT_GT(largest, 0.98 * kF * dp) << "subdomain " << k;
    EXPECT_EQ(differing, nFluid) << "another seed gives another start";
  }
}
