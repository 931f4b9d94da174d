// The VR phase as the driver sees it: buffer creation and interpolation between subdomains once
// they hold states at the same time. A single-resolution run has none.
#pragma once
#include <cstdint>
#include <vector>

namespace vrsph {

/// One VR event of the schedule.
struct CouplingEvent {
  std::int64_t tick = 0;                // within the global step, in ticks of dt_min / 2
  double time = 0;                      // absolute time at that tick
  double tickLength = 0;                // dt_min / 2 of this global step
  std::vector<int> atTick;              // per subdomain: 1 when its state is at this tick
  std::vector<int> predicted;           // per subdomain: 1 when that state is a predictor's (mid-step)
  std::vector<std::int64_t> stateTick;  // per subdomain: the tick its state is at (>= tick)
  std::vector<int> level;               // per subdomain: its level k (half a step is 2^k ticks)
  // The schedule has a VR at every tick (VResMidStepRefill): every level meets one at each of its
  // half steps, so a buffer's last refill was 2^k ticks ago and a partner ahead can be interpolated.
  bool everyHalfStep = false;
};

class Coupler {
 public:
  virtual ~Coupler() = default;
  /// Exchanges across the interfaces whose two sides are both at the event's tick.
  virtual void couple(const CouplingEvent& e) = 0;
  /// What a checkpoint keeps of the coupler (accumulated interface masses, times, counters),
  /// flattened to doubles (exact for the counts and for float or double masses).
  virtual std::vector<double> saveState() const = 0;
  virtual void loadState(const std::vector<double>& s) = 0;
};

}  // namespace vrsph
