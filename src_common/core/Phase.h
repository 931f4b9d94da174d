// The step phases of docs/design.md (and of the seed paper).
#pragma once

namespace vrsph {

enum class Phase { IP = 0, PRE = 1, IC = 2, COR = 3, VR = 4 };
constexpr int kPhaseCount = 5;

inline const char* phaseName(Phase p) {
  switch (p) {
    case Phase::IP:
      return "IP";
    case Phase::PRE:
      return "PRE";
    case Phase::IC:
      return "IC";
    case Phase::COR:
      return "COR";
    case Phase::VR:
      return "VR";
  }
  return "?";
}

}  // namespace vrsph
