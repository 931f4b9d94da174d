// <execution><lts>: local time stepping (docs/design.md, "Local time stepping"). Each subdomain
// advances with its own step dt_g / 2^(K - k); `vrsph run --lts on|off` overrides `active`.
#pragma once
#include "case/SourceLoc.h"

namespace vrsph {

/// How a subdomain's level comes from its stable step: k = floor or round of log2(dt_i / dt_min).
enum class LevelRule { Floor, Round };

struct LtsDef {
  bool active = false;
  LevelRule rule = LevelRule::Round;
  int maxLevelDiff = 1;  // subdomains that share an interface differ by at most this many levels
  int maxLevel = 8;      // no subdomain takes a step longer than 2^maxLevel times the finest one's
  // A global step starts again when a subdomain's step in use exceeds its stable step (from the
  // criteria gathered since the step began) by this factor (src_lts/Driver, the guard).
  double repeatMargin = 1.25;
  SourceLoc loc;
};

}  // namespace vrsph
