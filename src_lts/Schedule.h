// Local time stepping as data: levels in, the ordered list of phase events of one global step
// out (docs/design.md). A pure function, tested on its own.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "case/LtsDef.h"
#include "core/Phase.h"

namespace vrsph {

struct Event {
  Phase phase;
  int subdomain;      // -1 for VR
  std::int64_t tick;  // time reached by this phase, in ticks (half the finest local step) from the step start
  int level;          // level of the subdomain (VR: 0)
};

/// k_i = floor (or round) of log2(dt_i / dt_min), capped at maxLevel; 0 for all when lts is off.
std::vector<int> assignLevels(const std::vector<double>& dt, bool lts, LevelRule rule, int maxLevel);

/// Lowers the coarser of every coupled pair (subdomain indices) until the two differ by at most
/// maxDiff levels; a subdomain lowered this way may lower its other partners in turn.
void limitLevelDifference(std::vector<int>& levels, const std::vector<std::pair<int, int>>& coupled,
                          int maxDiff);

/// The global step dt_g = min_i dt_i 2^(K - k_i): every level's local step dt_g / 2^(K - k_i) is at
/// most its stable step dt_i, whichever rule chose the levels. With one level, min_i dt_i.
double globalStepLength(const std::vector<double>& dt, const std::vector<int>& levels);

/// Events of one global step of dt_min * 2^K, K = max level. stages: 2 symplectic, 1 Verlet.
/// With one level this is exactly the uniform loop: IP, PRE, IC, COR (and VR when coupled);
/// Verlet has IP, PRE (the update) and COR (the step end: exclusion, periodic wrap). midStep (when
/// coupled, symplectic): a VR after each level-0 predictor as well, before its IC, so that every
/// level meets a VR at each of its half steps (VResMidStepRefill).
std::vector<Event> buildSchedule(const std::vector<int>& levels, int stages, bool coupled,
                                 bool midStep = false);

/// Ticks in one global step: 2^(K+1).
std::int64_t ticksPerGlobalStep(const std::vector<int>& levels);

}  // namespace vrsph
