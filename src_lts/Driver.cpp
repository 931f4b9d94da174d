#include "src_lts/Driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/InstabilityError.h"
#include "physics/TimeStep.h"

namespace vrsph {

Driver::Driver(std::vector<Subdomain*> subdomains, Coupler* coupler, DriverConfig config)
    : sd_(std::move(subdomains)), coupler_(coupler), cfg_(std::move(config)) {
  if (sd_.empty()) throw std::invalid_argument("Driver: no subdomain");
  stages_ = sd_.front()->stages();
  for (const Subdomain* s : sd_)
    if (s->stages() != stages_) throw std::invalid_argument("Driver: subdomains with different integrators");
  cfg_.dtMinPer.resize(sd_.size(), cfg_.dtMinPer.empty() ? 0.0 : cfg_.dtMinPer.back());
  st_.localSteps.assign(sd_.size(), 0);
  st_.levelMin.assign(sd_.size(), 0);
  st_.levelMax.assign(sd_.size(), 0);
  st_.levelSum.assign(sd_.size(), 0);
  levels_.assign(sd_.size(), 0);
  subdomainSeconds_.assign(sd_.size(), 0.0);
  if (cfg_.lts && stages_ != 2)
    throw std::invalid_argument("local time stepping needs the symplectic integrator (StepAlgorithm 2)");
}

double Driver::stableStep(std::size_t i, bool* floored) const {
  if (cfg_.dtFixed > 0) return cfg_.dtFixed;
  const double dt = stableTimeStep(sd_[i]->params(), sd_[i]->criteria());
  if (floored) *floored = dt < cfg_.dtMinPer[i];
  return std::max(dt, cfg_.dtMinPer[i]);
}

std::vector<double> Driver::stableSteps() {
  std::vector<double> dt(sd_.size());
  for (std::size_t i = 0; i < sd_.size(); ++i) {
    bool floored = false;
    dt[i] = stableStep(i, &floored);
    st_.dtMinHits += floored;
  }
  return dt;
}

CouplingEvent Driver::couplingEvent(std::int64_t tick, double tickLen) const {
  // Level k has completed a corrector at multiples of 2^(k+1) ticks and a predictor at the odd
  // multiples of 2^k; the schedule emits VR after both, so these are the states at the tick.
  CouplingEvent ev;
  ev.tick = tick;
  ev.time = st_.time + tickLen * static_cast<double>(tick);
  ev.tickLength = tickLen;
  ev.everyHalfStep = cfg_.midStepCoupling;
  for (int k : levels_) {
    const std::int64_t half = std::int64_t(1) << k;
    ev.atTick.push_back(tick % half == 0);
    ev.predicted.push_back(tick % (2 * half) != 0);
    // Between its half-step ends a level has already stepped to the next one (the schedule steps
    // the coarse level first).
    ev.stateTick.push_back((tick + half - 1) / half * half);
    ev.level.push_back(k);
  }
  return ev;
}

void Driver::recordLevels() {
  st_.levelMin.resize(sd_.size(), 0), st_.levelMax.resize(sd_.size(), 0), st_.levelSum.resize(sd_.size(), 0);
  for (std::size_t i = 0; i < sd_.size(); ++i) {
    const int k = levels_[i];
    if (st_.globalSteps == 0 || k < st_.levelMin[i]) st_.levelMin[i] = k;
    if (st_.globalSteps == 0 || k > st_.levelMax[i]) st_.levelMax[i] = k;
    st_.levelSum[i] += k;
  }
}

void Driver::keepStartState() {
  keptDriver_ = st_;
  keptParticleSteps_ = particleSteps_;
  for (Subdomain* s : sd_) s->keepState();
  if (coupler_) keptCoupler_ = coupler_->saveState();
}

void Driver::restoreStartState() {
  for (Subdomain* s : sd_) {
    // What the abandoned attempt left for the observers and the coupler goes with it.
    s->takeExcluded();
    s->takeInterfaceEvents();
    s->restoreKeptState();
  }
  if (coupler_) coupler_->loadState(keptCoupler_);
  st_ = keptDriver_;
  particleSteps_ = keptParticleSteps_;
}

std::optional<StepRepeat> Driver::runEvents(const std::vector<Event>& events, int K, double dtG, bool guard) {
  using Clock = std::chrono::steady_clock;
  // Level k steps dt_g / 2^(K - k), 2^(k + 1) ticks; all are exact powers of two of dt_g.
  const double tickLen = std::ldexp(dtG, -(K + 1));
  for (const Event& e : events) {
    const auto t0 = Clock::now();
    Subdomain* s = e.subdomain >= 0 ? sd_[e.subdomain] : nullptr;
    const real dtLocal = static_cast<real>(std::ldexp(dtG, e.level - K));
    std::optional<StepRepeat> failed;
    switch (e.phase) {
      case Phase::IP:
      case Phase::IC:
        s->interact(e.phase);
        break;
      case Phase::PRE:
        s->predict(dtLocal);
        break;
      case Phase::COR: {
        particleSteps_ += static_cast<double>(s->particleCount());
        const double tEnd = st_.time + tickLen * static_cast<double>(e.tick);
        s->correct(dtLocal, tEnd);
        ++st_.localSteps[e.subdomain];
        if (onLocalStep_) onLocalStep_(e.subdomain, tEnd);
        if (guard) {
          const double stable = stableStep(static_cast<std::size_t>(e.subdomain));
          const StepRepeat check{st_.time, st_.globalSteps, e.subdomain, e.level, dtLocal, stable, tEnd};
          if (!guardPeak_ || dtLocal * guardPeak_->dtStable > guardPeak_->dtInUse * stable)
            guardPeak_ = check;
          if (dtLocal > cfg_.repeatMargin * stable) failed = check;
        }
        break;
      }
      case Phase::VR:
        coupler_->couple(couplingEvent(e.tick, tickLen));
        break;
    }
    if (syncTiming_) (s ? s : sd_.front())->finish();  // VR: the coupler's work on any subdomain
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    phaseSeconds_[static_cast<int>(e.phase)] += seconds;
    if (e.subdomain >= 0) subdomainSeconds_[static_cast<std::size_t>(e.subdomain)] += seconds;
    if (failed) return failed;
  }
  return std::nullopt;
}

double Driver::advance() {
  using Clock = std::chrono::steady_clock;
  if (!st_.primed) {
    // The first step's stability comes from an interaction at t = 0; later steps use the data
    // gathered during the previous global step (restored from a checkpoint on restart).
    for (Subdomain* s : sd_) s->interact(Phase::IP);
    st_.primed = true;
  }
  std::vector<double> dt = stableSteps();
  bool kept = false;
  for (int attempt = 0;; ++attempt) {
    levels_ = assignLevels(dt, cfg_.lts, cfg_.rule, cfg_.maxLevel);
    limitLevelDifference(levels_, cfg_.coupled, cfg_.maxLevelDiff);
    const int K = *std::max_element(levels_.begin(), levels_.end());
    const double dtG = globalStepLength(dt, levels_);
    // A global step of one local step per subdomain is uniform stepping's step, with nothing to
    // guard; a fixed dt is the user's.
    const bool guard = cfg_.lts && K > 0 && cfg_.dtFixed <= 0;
    if (guard && !kept) {
      const auto t0 = Clock::now();
      keepStartState();
      kept = true;
      keepSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    for (std::size_t i = 0; i < sd_.size(); ++i) sd_[i]->setReferenceStep(static_cast<real>(dt[i]));
    const std::vector<Event> events =
        buildSchedule(levels_, stages_, coupler_ != nullptr, cfg_.midStepCoupling);
    for (Subdomain* s : sd_) s->resetCriteria();
    const auto t0 = Clock::now();
    const std::optional<StepRepeat> failed = runEvents(events, K, dtG, guard);
    if (!failed) {
      recordLevels();
      st_.time += std::ldexp(dtG, -(K + 1)) * static_cast<double>(ticksPerGlobalStep(levels_));
      ++st_.globalSteps;
      st_.dtMinSeen = std::min(st_.dtMinSeen, dtG);
      st_.dtMaxSeen = std::max(st_.dtMaxSeen, dtG);
      st_.dtSum += dtG;
      return dtG;
    }
    if (attempt == cfg_.maxRepeats) {
      std::ostringstream m;
      m << "local time stepping: global step " << failed->globalStep << " at t=" << failed->time
        << " repeated " << cfg_.maxRepeats << " times and subdomain " << failed->subdomain << " (level "
        << failed->level << ") still steps dt=" << failed->dtInUse << " against a stable step of "
        << failed->dtStable << " at t=" << failed->reachedTime
        << "; the flow changes faster than a global step can follow (run with --lts off, or lower "
           "CFLnumber)";
      throw InstabilityError(m.str());
    }
    // The criteria of the abandoned attempt (the largest so far) set the new steps; a subdomain
    // that had not stepped yet keeps its own.
    for (std::size_t i = 0; i < sd_.size(); ++i) dt[i] = std::min(dt[i], stableStep(i));
    restoreStartState();
    ++st_.repeats;
    repeatSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    if (onRepeat_) onRepeat_(*failed);
  }
}

}  // namespace vrsph
