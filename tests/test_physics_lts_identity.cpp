// Local time stepping that has nothing to do is uniform stepping, bit for bit (docs/design.md,
// "The step as data": with one level the schedule is the uniform loop and every local step dt_g
// times 2^0). Two cases: a single-resolution run with LTS on (one subdomain, always level 0), and
// the uniform flow through a refined box with every subdomain held at level 0 (maxlevel 0). After
// 60 global steps the positions, velocities, densities, ids and roles of every subdomain, the time
// and the local step counts are those of the same run with LTS off.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "SimHarness.h"

using namespace vrsph;

namespace {

struct State {
  double time = 0;
  std::vector<std::int64_t> localSteps;
  std::vector<SnapshotData> sds;
};

State run(const char* xml, bool lts, int maxLevel) {
  test::Sim s = test::makeSim(xml, [&](CaseDef& c) {
    c.lts.active = lts;
    c.lts.maxLevel = maxLevel;
  });
  for (int k = 0; k < 60; ++k) s.solver.driver->advance();
  State st{s.time(), s.solver.driver->state().localSteps, {}};
  for (const auto& sd : s.solver.subdomains) st.sds.push_back(sd->snapshot(s.time(), 0));
  return st;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectIdentical(const State& a, const State& b) {
  EXPECT_EQ(std::memcmp(&a.time, &b.time, sizeof a.time), 0) << a.time << " vs " << b.time;
  EXPECT_EQ(a.localSteps, b.localSteps);
  ASSERT_EQ(a.sds.size(), b.sds.size());
  for (std::size_t k = 0; k < a.sds.size(); ++k) {
    const SnapshotData &x = a.sds[k], &y = b.sds[k];
    EXPECT_TRUE(sameBits(x.pos, y.pos)) << "subdomain " << k << " positions";
    EXPECT_TRUE(sameBits(x.vel, y.vel)) << "subdomain " << k << " velocities";
    EXPECT_TRUE(sameBits(x.rho, y.rho)) << "subdomain " << k << " densities";
    EXPECT_TRUE(sameBits(x.id, y.id)) << "subdomain " << k << " ids";
    EXPECT_TRUE(sameBits(x.type, y.type)) << "subdomain " << k << " roles";
  }
}

}  // namespace

TEST(LtsIdentity, OneSubdomainIsTheUniformRun) {
  const State off = run("examples/taylorgreen2d/taylorgreen2d.xml", false, 8);
  const State on = run("examples/taylorgreen2d/taylorgreen2d.xml", true, 8);
  ASSERT_EQ(on.sds.size(), 1u);
  expectIdentical(off, on);
}

TEST(LtsIdentity, EverySubdomainAtLevelZeroIsTheUniformRun) {
  const State off = run("examples/vres2d/vres_periodic2d.xml", false, 8);
  const State on = run("examples/vres2d/vres_periodic2d.xml", true, 0);
  ASSERT_EQ(on.sds.size(), 2u);
  expectIdentical(off, on);
  // And with the levels free the same run is not the uniform one (the test can tell them apart).
  const State free = run("examples/vres2d/vres_periodic2d.xml", true, 8);
  EXPECT_NE(free.localSteps, off.localSteps);
}
