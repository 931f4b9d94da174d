// Executes global steps: levels from the subdomains' stability data, the schedule built from
// them, and each event dispatched to a subdomain hook or the coupler. Time inside a global step
// is an integer tick count; the driver never sums local dts.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "core/Coupler.h"
#include "core/Subdomain.h"
#include "src_lts/Schedule.h"

namespace vrsph {

struct DriverConfig {
  bool lts = false;
  LevelRule rule = LevelRule::Round;
  int maxLevel = 8;
  int maxLevelDiff = 1;
  std::vector<std::pair<int, int>> coupled;  // subdomains that share an interface
  double dtFixed = 0;                        // > 0: every step uses it
  std::vector<double> dtMinPer;              // lower bound on each subdomain's step (DualSPHysics DtMin)
  // Local time stepping's guard inside a global step (docs/design.md, "Local time stepping:
  // stability inside a global step"): after each local step, a subdomain whose step in use exceeds
  // repeatMargin times the stable step of the criteria gathered so far makes the global step
  // start again from the state kept at its start; more than maxRepeats repeats of one global
  // step stop the run.
  double repeatMargin = 1.25;
  int maxRepeats = 8;
  bool midStepCoupling = false;  // a VR after each finest predictor too (VResMidStepRefill)
};

/// Why a global step was repeated: the first subdomain whose check failed.
struct StepRepeat {
  double time = 0;              // the global step's start
  std::int64_t globalStep = 0;  // its index
  int subdomain = 0, level = 0;
  double dtInUse = 0, dtStable = 0;  // its local step and the stable step of its criteria
  double reachedTime = 0;            // the time that subdomain had reached when checked
};

/// What a checkpoint keeps of the driver.
struct DriverState {
  double time = 0;
  std::int64_t globalSteps = 0;
  std::vector<std::int64_t> localSteps;
  double dtMinSeen = std::numeric_limits<double>::infinity();
  double dtMaxSeen = 0;
  double dtSum = 0;  // over global steps (statistics only)
  std::int64_t dtMinHits = 0;
  bool primed = false;
  // Per subdomain over the global steps: the lowest and highest level and the sum (for the mean).
  std::vector<int> levelMin, levelMax;
  std::vector<std::int64_t> levelSum;
  std::int64_t repeats = 0;  // global steps started again (local time stepping's guard)
};

class Driver {
 public:
  Driver(std::vector<Subdomain*> subdomains, Coupler* coupler, DriverConfig config);

  /// Runs one global step and returns its length dt_g.
  double advance();

  double time() const { return st_.time; }
  std::int64_t globalSteps() const { return st_.globalSteps; }
  const DriverState& state() const { return st_; }
  void setState(const DriverState& s) { st_ = s; }
  const std::vector<int>& levels() const { return levels_; }
  /// Called after every local step's corrector with the subdomain's index and the time it reached
  /// (forces are recorded at each local step of the subdomain that holds the body, not once per
  /// global step, which under LTS would alias a signal by 2^K).
  void onLocalStep(std::function<void(int, double)> f) { onLocalStep_ = std::move(f); }
  /// Called when a global step starts again from its kept state, after the restore: an observer
  /// drops what it recorded at the local steps of the abandoned attempt.
  void onRepeat(std::function<void(const StepRepeat&)> f) { onRepeat_ = std::move(f); }
  /// Wall seconds spent keeping the state at global step starts and in abandoned attempts
  /// (restores included).
  double keepSeconds() const { return keepSeconds_; }
  double repeatSeconds() const { return repeatSeconds_; }
  /// The guarded local step whose step in use came closest to (or past) its stable step, the
  /// largest dtInUse / dtStable since this object started (a restart starts it again): how much
  /// headroom the margin had. Empty until a guarded step ran.
  const std::optional<StepRepeat>& guardPeak() const { return guardPeak_; }
  /// Wall seconds spent in each phase, indexed by Phase.
  const std::array<double, kPhaseCount>& phaseSeconds() const { return phaseSeconds_; }
  /// Wall seconds spent in each subdomain's own phases (IP, PRE, IC, COR), indexed by subdomain.
  const std::vector<double>& subdomainSeconds() const { return subdomainSeconds_; }
  /// With on, each event's clock waits for the backend to finish its work (Subdomain::finish) so
  /// that a subdomain's wall time is its own on an asynchronous backend (the GPU books a phase's
  /// kernels to whichever later call waits on them otherwise), at the cost of the overlap of
  /// host and device work between events. For measurement (vrsph run --sync-timing).
  void setSynchronousTiming(bool on) { syncTiming_ = on; }
  /// Particle-steps advanced by this object (not those before a restart): each subdomain's
  /// particle count at each of its local steps, so that inflow and outflow are counted as they happen.
  double particleSteps() const { return particleSteps_; }

 private:
  /// Subdomain i's stable step from its criteria so far, at least its floor (floored: it was below).
  double stableStep(std::size_t i, bool* floored = nullptr) const;
  std::vector<double> stableSteps();
  void recordLevels();
  /// Runs the events of one global step; with guard, stops at the first local step that fails
  /// the check and returns it.
  std::optional<StepRepeat> runEvents(const std::vector<Event>& events, int K, double dtG, bool guard);
  void keepStartState();
  void restoreStartState();
  CouplingEvent couplingEvent(std::int64_t tick, double tickLen) const;

  std::vector<Subdomain*> sd_;
  Coupler* coupler_;
  DriverConfig cfg_;
  DriverState st_;
  int stages_ = 2;  // the same for every subdomain (checked)
  std::vector<int> levels_;
  std::function<void(int, double)> onLocalStep_;
  std::function<void(const StepRepeat&)> onRepeat_;
  // The state at the start of the global step, kept while the guard is on.
  DriverState keptDriver_;
  double keptParticleSteps_ = 0;
  std::vector<double> keptCoupler_;
  double keepSeconds_ = 0, repeatSeconds_ = 0;
  bool syncTiming_ = false;
  std::optional<StepRepeat> guardPeak_;
  std::array<double, kPhaseCount> phaseSeconds_{};
  std::vector<double> subdomainSeconds_;
  double particleSteps_ = 0;
};

}  // namespace vrsph
