// The local-time-stepping schedule as data (docs/design.md): event order and ticks, level
// assignment. Ticks are integers, so every comparison here is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "src_lts/Schedule.h"

namespace vrsph {
namespace {

struct Expected {
  Phase phase;
  int subdomain;
  std::int64_t tick;
};

std::string describe(const std::vector<Event>& ev) {
  std::ostringstream o;
  for (const auto& e : ev) o << phaseName(e.phase) << "(" << e.subdomain << "@" << e.tick << ") ";
  return o.str();
}

void expectEvents(const std::vector<Event>& got, const std::vector<Expected>& want) {
  ASSERT_EQ(got.size(), want.size()) << describe(got);
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].phase, want[i].phase) << "event " << i << ": " << describe(got);
    EXPECT_EQ(got[i].subdomain, want[i].subdomain) << "event " << i << ": " << describe(got);
    EXPECT_EQ(got[i].tick, want[i].tick) << "event " << i << ": " << describe(got);
  }
}

TEST(Schedule, OneLevelIsTheUniformLoop) {
  expectEvents(buildSchedule({0}, 2, false),
               {{Phase::IP, 0, 0}, {Phase::PRE, 0, 1}, {Phase::IC, 0, 1}, {Phase::COR, 0, 2}});
  expectEvents(
      buildSchedule({0}, 2, true),
      {{Phase::IP, 0, 0}, {Phase::PRE, 0, 1}, {Phase::IC, 0, 1}, {Phase::COR, 0, 2}, {Phase::VR, -1, 2}});
  // Verlet: IP, then the whole update in PRE, step-end bookkeeping in COR.
  const auto verlet = buildSchedule({0}, 1, false);
  ASSERT_EQ(verlet.size(), 3u) << describe(verlet);
  EXPECT_EQ(verlet[0].phase, Phase::IP);
  EXPECT_EQ(verlet[1].phase, Phase::PRE);
  EXPECT_EQ(verlet[2].phase, Phase::COR);
  EXPECT_EQ(verlet[2].tick, 2);
  EXPECT_EQ(ticksPerGlobalStep({0}), 2);
}

TEST(Schedule, OneLevelSeveralSubdomains) {
  // Two subdomains on the same level step together, phase by phase.
  expectEvents(buildSchedule({0, 0}, 2, true), {{Phase::IP, 0, 0},
                                                {Phase::IP, 1, 0},
                                                {Phase::PRE, 0, 1},
                                                {Phase::PRE, 1, 1},
                                                {Phase::IC, 0, 1},
                                                {Phase::IC, 1, 1},
                                                {Phase::COR, 0, 2},
                                                {Phase::COR, 1, 2},
                                                {Phase::VR, -1, 2}});
}

TEST(Schedule, TwoLevelsAsInDesign) {
  // Subdomain 0 coarse (level 1), subdomain 1 fine (level 0); docs/design.md.
  const auto ev = buildSchedule({1, 0}, 2, true);
  expectEvents(ev, {{Phase::IP, 0, 0},
                    {Phase::PRE, 0, 2},
                    {Phase::IP, 1, 0},
                    {Phase::PRE, 1, 1},
                    {Phase::IC, 1, 1},
                    {Phase::COR, 1, 2},
                    {Phase::VR, -1, 2},
                    {Phase::IC, 0, 2},
                    {Phase::COR, 0, 4},
                    {Phase::IP, 1, 2},
                    {Phase::PRE, 1, 3},
                    {Phase::IC, 1, 3},
                    {Phase::COR, 1, 4},
                    {Phase::VR, -1, 4}});
  for (const auto& e : ev)
    if (e.subdomain >= 0) {
      EXPECT_EQ(e.level, e.subdomain == 0 ? 1 : 0);
    }
  EXPECT_EQ(ticksPerGlobalStep({1, 0}), 4);
  // Uncoupled: the same without the VR events.
  const auto un = buildSchedule({1, 0}, 2, false);
  EXPECT_EQ(un.size(), ev.size() - 2) << describe(un);
  for (const auto& e : un) EXPECT_NE(e.phase, Phase::VR);
}

TEST(Schedule, MidStepCouplingAddsAVrAfterEachFinestPredictor) {
  // VResMidStepRefill: a VR between level 0's PRE and IC as well, so that its IC sees buffers of
  // its mid-step time; uniform stepping gets it at every step, and under LTS every level meets a
  // VR at each of its half steps (ticks 1, 2, 3, 4 here).
  expectEvents(buildSchedule({0, 0}, 2, true, true), {{Phase::IP, 0, 0},
                                                      {Phase::IP, 1, 0},
                                                      {Phase::PRE, 0, 1},
                                                      {Phase::PRE, 1, 1},
                                                      {Phase::VR, -1, 1},
                                                      {Phase::IC, 0, 1},
                                                      {Phase::IC, 1, 1},
                                                      {Phase::COR, 0, 2},
                                                      {Phase::COR, 1, 2},
                                                      {Phase::VR, -1, 2}});
  expectEvents(buildSchedule({1, 0}, 2, true, true), {{Phase::IP, 0, 0},
                                                      {Phase::PRE, 0, 2},
                                                      {Phase::IP, 1, 0},
                                                      {Phase::PRE, 1, 1},
                                                      {Phase::VR, -1, 1},
                                                      {Phase::IC, 1, 1},
                                                      {Phase::COR, 1, 2},
                                                      {Phase::VR, -1, 2},
                                                      {Phase::IC, 0, 2},
                                                      {Phase::COR, 0, 4},
                                                      {Phase::IP, 1, 2},
                                                      {Phase::PRE, 1, 3},
                                                      {Phase::VR, -1, 3},
                                                      {Phase::IC, 1, 3},
                                                      {Phase::COR, 1, 4},
                                                      {Phase::VR, -1, 4}});
  // Nothing to couple, or the Verlet step (no mid-step): no extra event.
  EXPECT_EQ(buildSchedule({1, 0}, 2, false, true).size(), buildSchedule({1, 0}, 2, false).size());
  EXPECT_EQ(buildSchedule({0, 0}, 1, true, true).size(), buildSchedule({0, 0}, 1, true).size());
}

/// Per subdomain, the tick of the latest PRE or COR before each event, and the one before that.
struct StateTicks {
  std::int64_t latest = 0, previous = 0;
};

TEST(Schedule, ThreeLevels) {
  const std::vector<int> levels = {2, 1, 0};
  const auto ev = buildSchedule(levels, 2, true);
  EXPECT_EQ(ticksPerGlobalStep(levels), 8);

  std::map<int, int> cor, ip, pre, ic;
  for (const auto& e : ev) {
    if (e.phase == Phase::COR) ++cor[e.subdomain];
    if (e.phase == Phase::IP) ++ip[e.subdomain];
    if (e.phase == Phase::PRE) ++pre[e.subdomain];
    if (e.phase == Phase::IC) ++ic[e.subdomain];
  }
  // Subdomain i takes 2^(K - k_i) steps: levels {2, 1, 0} -> 1, 2, 4, each a full IP PRE IC COR.
  const int steps[3] = {1, 2, 4};
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(cor[s], steps[s]) << "subdomain " << s << ": " << describe(ev);
    EXPECT_EQ(ip[s], steps[s]);
    EXPECT_EQ(pre[s], steps[s]);
    EXPECT_EQ(ic[s], steps[s]);
  }

  // Per subdomain the phases cycle IP PRE IC COR with ticks t0, t0 + half, t0 + half, t0 + 2 half,
  // half = 2^level, and consecutive steps are contiguous in time, ending at the global step's end.
  for (int s = 0; s < 3; ++s) {
    const std::int64_t half = std::int64_t(1) << levels[s];
    std::int64_t t0 = 0;
    int k = 0;
    const Phase cycle[4] = {Phase::IP, Phase::PRE, Phase::IC, Phase::COR};
    const std::int64_t off[4] = {0, half, half, 2 * half};
    for (const auto& e : ev) {
      if (e.subdomain != s) continue;
      EXPECT_EQ(e.level, levels[s]);
      EXPECT_EQ(e.phase, cycle[k % 4]) << "subdomain " << s << " event " << k << ": " << describe(ev);
      EXPECT_EQ(e.tick, t0 + off[k % 4]) << "subdomain " << s << " event " << k << ": " << describe(ev);
      if (k % 4 == 3) t0 += 2 * half;
      ++k;
    }
    EXPECT_EQ(t0, 8) << "subdomain " << s;
  }

  // VR events: after every finest step (ticks 2, 4, 6, 8), all even.
  std::vector<std::int64_t> vrTicks;
  std::map<int, StateTicks> state;
  for (const auto& e : ev) {
    if (e.phase == Phase::PRE || e.phase == Phase::COR) {
      state[e.subdomain].previous = state[e.subdomain].latest;
      state[e.subdomain].latest = e.tick;
    }
    if (e.phase != Phase::VR) continue;
    vrTicks.push_back(e.tick);
    EXPECT_EQ(e.tick % 2, 0) << "VR at odd tick " << e.tick;
    for (int s = 0; s < 3; ++s) {
      const StateTicks st = state[s];
      // A subdomain of level k holds a state exactly at the VR time whenever the VR tick is a
      // multiple of its half step 2^k (its predicted or corrected state); in between (only the
      // coarsest level here, at ticks 2 and 6) the VR time lies between its last two states, where
      // the coupler interpolates in time (docs/design.md).
      const std::int64_t half = std::int64_t(1) << levels[s];
      if (e.tick % half == 0) {
        EXPECT_EQ(st.latest, e.tick) << "subdomain " << s << " at VR " << e.tick << ": " << describe(ev);
      } else {
        EXPECT_GE(st.latest, e.tick) << "subdomain " << s << " at VR " << e.tick;
        EXPECT_LE(st.previous, e.tick) << "subdomain " << s << " at VR " << e.tick;
        EXPECT_EQ(st.latest - st.previous, half) << "subdomain " << s << " at VR " << e.tick;
      }
      // Adjacent levels (the coupled pairs, level difference 1): whenever the coarser of the
      // pair is at the VR time, so is the finer.
      if (s > 0 && state[s - 1].latest == e.tick) {
        EXPECT_EQ(st.latest, e.tick) << "pair " << s - 1 << "-" << s;
      }
    }
  }
  EXPECT_EQ(vrTicks, (std::vector<std::int64_t>{2, 4, 6, 8}));
}

TEST(Schedule, TwoLevelsEveryExchangeSynchronised) {
  // With two levels every coupled subdomain's latest PRE/COR equals the VR tick at every VR.
  for (const auto& levels : {std::vector<int>{1, 0}, std::vector<int>{0, 1}, std::vector<int>{1, 0, 1}}) {
    const auto ev = buildSchedule(levels, 2, true);
    std::map<int, std::int64_t> latest;
    int nvr = 0;
    for (const auto& e : ev) {
      if (e.phase == Phase::PRE || e.phase == Phase::COR) latest[e.subdomain] = e.tick;
      if (e.phase != Phase::VR) continue;
      ++nvr;
      for (std::size_t s = 0; s < levels.size(); ++s)
        EXPECT_EQ(latest[static_cast<int>(s)], e.tick) << "subdomain " << s << ": " << describe(ev);
    }
    EXPECT_EQ(nvr, 2);
  }
}

TEST(Schedule, VerletWithLocalStepsThrows) {
  EXPECT_THROW(buildSchedule({1, 0}, 1, true), std::invalid_argument);
  EXPECT_THROW(buildSchedule({0}, 3, false), std::invalid_argument);
  EXPECT_NO_THROW(buildSchedule({0, 0}, 1, true));
}

TEST(AssignLevels, FloorAndRound) {
  const std::vector<double> dt = {1, 2.1, 4.5, 3.9};  // log2: 0, 1.07, 2.17, 1.96
  EXPECT_EQ(assignLevels(dt, true, LevelRule::Floor, 10), (std::vector<int>{0, 1, 2, 1}));
  EXPECT_EQ(assignLevels(dt, true, LevelRule::Round, 10), (std::vector<int>{0, 1, 2, 2}));
  EXPECT_EQ(assignLevels(dt, false, LevelRule::Floor, 10), (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(assignLevels(dt, false, LevelRule::Round, 10), (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(assignLevels(dt, true, LevelRule::Floor, 1), (std::vector<int>{0, 1, 1, 1}));
  EXPECT_EQ(assignLevels(dt, true, LevelRule::Round, 0), (std::vector<int>{0, 0, 0, 0}));
  // Scale invariant: only ratios to the minimum matter; exact powers of two land on their level
  // (floor must not drop 2^k to k - 1 through rounding of log2).
  EXPECT_EQ(assignLevels({3e-5, 6e-5, 1.2e-4, 2.4e-4}, true, LevelRule::Floor, 10),
            (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(assignLevels({8, 2, 4}, true, LevelRule::Floor, 10), (std::vector<int>{2, 0, 1}));
  // A ratio that is 2 up to one ulp (0.6 / (0.1 + 0.2) = 2 - 2e-16): floor keeps level 1.
  EXPECT_EQ(assignLevels({0.1 + 0.2, 0.6}, true, LevelRule::Floor, 10), (std::vector<int>{0, 1}));
  EXPECT_TRUE(assignLevels({}, true, LevelRule::Floor, 3).empty());
}

TEST(LimitLevelDifference, LowersTheCoarserOfEachCoupledPair) {
  // A chain 0 - 1 - 2 and an uncoupled subdomain 3.
  const std::vector<std::pair<int, int>> chain{{0, 1}, {1, 2}};
  std::vector<int> k{0, 3, 5, 4};
  limitLevelDifference(k, chain, 1);
  EXPECT_EQ(k, (std::vector<int>{0, 1, 2, 4}));
  k = {0, 3, 5, 4};
  limitLevelDifference(k, chain, 2);
  EXPECT_EQ(k, (std::vector<int>{0, 2, 4, 4}));
  // Lowering one side can lower its other partner: 2 is lowered through 1's new level.
  k = {2, 0, 3, 0};
  limitLevelDifference(k, chain, 1);
  EXPECT_EQ(k, (std::vector<int>{1, 0, 1, 0}));
  k = {1, 1, 1, 1};
  limitLevelDifference(k, chain, 0);
  EXPECT_EQ(k, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_THROW(limitLevelDifference(k, chain, -1), std::invalid_argument);
}

TEST(GlobalStepLength, NoLevelExceedsItsStableStepUnderEitherRule) {
  // Ratios near 2^(n + 1/2) are where round would take a level's step past its stable one if the
  // local step were dt_min 2^k (up to sqrt 2 too long); dt_g = min_i dt_i 2^(K - k_i) never does.
  const std::vector<std::vector<double>> cases{
      {1, 1.45, 2.9, 5.7}, {1, 1.999, 4.01}, {1, 2.001, 3.999}, {2.5, 1}, {1, 1, 1}, {1, 7.9, 1.3}};
  for (const auto& dt : cases)
    for (LevelRule rule : {LevelRule::Floor, LevelRule::Round}) {
      std::vector<int> k = assignLevels(dt, true, rule, 10);
      const int K = *std::max_element(k.begin(), k.end());
      const double g = globalStepLength(dt, k);
      const double dtMin = *std::min_element(dt.begin(), dt.end());
      bool naiveExceeds = false;
      for (std::size_t i = 0; i < dt.size(); ++i) {
        const double local = std::ldexp(g, k[i] - K);
        EXPECT_LE(local, dt[i] * (1 + 1e-15)) << "subdomain " << i;
        naiveExceeds = naiveExceeds || dtMin * std::ldexp(1.0, k[i]) > dt[i] * (1 + 1e-12);
      }
      // The finest level's local step shrinks by at most sqrt 2 against dt_min.
      EXPECT_GE(std::ldexp(g, -K), dtMin / std::sqrt(2.0) * (1 - 1e-12));
      if (rule == LevelRule::Floor) {
        EXPECT_FALSE(naiveExceeds);  // floor never needed the min
      } else if (dt == cases[0]) {
        EXPECT_TRUE(naiveExceeds);  // round did: 1.45 -> level 1 would step 2 > 1.45
      }
    }
  // A coarse side at 1.999 dt_min: floor leaves it at level 0 (no gain), round takes level 1 and
  // the fine level steps 0.9995 dt_min.
  EXPECT_EQ(assignLevels({1, 1.999}, true, LevelRule::Floor, 10), (std::vector<int>{0, 0}));
  EXPECT_EQ(assignLevels({1, 1.999}, true, LevelRule::Round, 10), (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(globalStepLength({1, 1.999}, {0, 1}), 1.999);
  EXPECT_DOUBLE_EQ(globalStepLength({3, 2, 5}, {0, 0, 0}), 2);  // one level: the minimum
  EXPECT_THROW(globalStepLength({1, 2}, {0}), std::invalid_argument);
}

}  // namespace
}  // namespace vrsph
