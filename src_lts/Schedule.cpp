#include "src_lts/Schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vrsph {

std::vector<int> assignLevels(const std::vector<double>& dt, bool lts, LevelRule rule, int maxLevel) {
  std::vector<int> levels(dt.size(), 0);
  if (!lts || dt.empty()) return levels;
  const double dtMin = *std::min_element(dt.begin(), dt.end());
  for (std::size_t i = 0; i < dt.size(); ++i) {
    const double x = std::log2(dt[i] / dtMin);
    const int k =
        rule == LevelRule::Floor ? static_cast<int>(std::floor(x + 1e-12)) : static_cast<int>(std::lround(x));
    levels[i] = std::clamp(k, 0, maxLevel);
  }
  return levels;
}

void limitLevelDifference(std::vector<int>& levels, const std::vector<std::pair<int, int>>& coupled,
                          int maxDiff) {
  if (maxDiff < 0) throw std::invalid_argument("limitLevelDifference: maxDiff must be >= 0");
  // Each pass only lowers levels, and no level goes below its finest partner's + maxDiff >= 0, so
  // this ends after at most (number of subdomains) passes.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [a, b] : coupled) {
      int& ka = levels.at(static_cast<std::size_t>(a));
      int& kb = levels.at(static_cast<std::size_t>(b));
      if (ka > kb + maxDiff) ka = kb + maxDiff, changed = true;
      if (kb > ka + maxDiff) kb = ka + maxDiff, changed = true;
    }
  }
}

double globalStepLength(const std::vector<double>& dt, const std::vector<int>& levels) {
  if (dt.empty() || dt.size() != levels.size())
    throw std::invalid_argument("globalStepLength: one level per stable step");
  const int K = *std::max_element(levels.begin(), levels.end());
  double g = dt.front() * std::ldexp(1.0, K - levels.front());
  for (std::size_t i = 1; i < dt.size(); ++i) g = std::min(g, dt[i] * std::ldexp(1.0, K - levels[i]));
  return g;
}

std::int64_t ticksPerGlobalStep(const std::vector<int>& levels) {
  const int K = levels.empty() ? 0 : *std::max_element(levels.begin(), levels.end());
  return std::int64_t(2) << K;
}

namespace {

struct Builder {
  const std::vector<int>& levels;
  int stages;
  bool coupled, midStep;
  std::vector<Event> events;

  void phaseAt(int level, Phase ph, std::int64_t tick) {
    for (std::size_t i = 0; i < levels.size(); ++i)
      if (levels[i] == level) events.push_back(Event{ph, static_cast<int>(i), tick, level});
  }
  // Advances every subdomain of level <= k by one step of level k, starting at tick t0.
  void step(int k, std::int64_t t0) {
    const std::int64_t half = std::int64_t(1) << k;  // half a step of level k, in ticks
    if (k == 0) {
      phaseAt(0, Phase::IP, t0);
      if (stages == 1) {  // Verlet: the whole update in PRE, step-end bookkeeping in COR
        phaseAt(0, Phase::PRE, t0 + 2);
        phaseAt(0, Phase::COR, t0 + 2);
      } else {
        phaseAt(0, Phase::PRE, t0 + 1);
        if (coupled && midStep) events.push_back(Event{Phase::VR, -1, t0 + 1, 0});
        phaseAt(0, Phase::IC, t0 + 1);
        phaseAt(0, Phase::COR, t0 + 2);
      }
      if (coupled) events.push_back(Event{Phase::VR, -1, t0 + 2, 0});
      return;
    }
    // Coarse predictor lands at the middle, where the finer levels' first step ends.
    phaseAt(k, Phase::IP, t0);
    phaseAt(k, Phase::PRE, t0 + half);
    step(k - 1, t0);
    phaseAt(k, Phase::IC, t0 + half);
    phaseAt(k, Phase::COR, t0 + 2 * half);
    step(k - 1, t0 + half);
  }
};

}  // namespace

std::vector<Event> buildSchedule(const std::vector<int>& levels, int stages, bool coupled, bool midStep) {
  if (stages != 1 && stages != 2) throw std::invalid_argument("buildSchedule: stages must be 1 or 2");
  const int K = levels.empty() ? 0 : *std::max_element(levels.begin(), levels.end());
  if (stages == 1 && K > 0)
    throw std::invalid_argument("local time stepping needs the symplectic integrator");
  Builder b{levels, stages, coupled, midStep, {}};
  b.step(K, 0);
  return b.events;
}

}  // namespace vrsph
