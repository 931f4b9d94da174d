// The driver running the local-time-stepping schedule across subdomains (docs/design.md, "Local
// time stepping"): recording subdomains whose stable step is their h (c0 = 1, CFL 1, no
// criteria unless a test gives them), and a recording coupler. Checks the order of the phases, each
// local step's dt and end time, which subdomains each VR sees at its tick and in which state, the
// level rules, and the guard that starts a global step again when a level turns unstable inside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/InstabilityError.h"
#include "src_lts/Driver.h"

namespace vrsph {
namespace {

struct Log {
  std::vector<std::string> lines;
  std::string str() const {
    std::ostringstream o;
    for (const auto& l : lines) o << l << "; ";
    return o.str();
  }
};

std::string fmt(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

class RecordingSubdomain : public Subdomain {
 public:
  RecordingSubdomain(int index, double h, Log& log) : index_(index), log_(log) {
    p_.h = static_cast<real>(h);
    p_.c0 = 1;
    p_.cfl = 1;
  }
  int index() const override { return index_; }
  const SimParams& params() const override { return p_; }
  int stages() const override { return 2; }
  void interact(Phase phase) override {
    log_.lines.push_back(std::string(phaseName(phase)) + " " + id());
    // The stable step is h / (1 + viscDtMax) (c0 = 1, CFL 1).
    if (visc) crit_.viscDtMax = std::max(crit_.viscDtMax, static_cast<real>(visc(t_)));
  }
  void predict(real dt) override { log_.lines.push_back("PRE " + id() + " dt " + fmt(double(dt))); }
  void correct(real dt, double tEnd) override {
    log_.lines.push_back("COR " + id() + " dt " + fmt(double(dt)) + " t " + fmt(tEnd));
    t_ = tEnd;
  }
  StabilityCriteria criteria() const override { return crit_; }
  void resetCriteria() override { crit_ = {}; }
  std::size_t particleCount() const override { return 1; }
  std::size_t fluidCount() const override { return 1; }
  std::uint64_t takePairCount() override { return 0; }
  std::vector<ExcludedParticle> takeExcluded() override { return {}; }
  std::vector<BodyLoad> bodyLoads() const override { return {}; }
  std::uint64_t openCreated() const override { return 0; }
  std::uint64_t openRemoved() const override { return 0; }
  void setIdAllocator(IdAllocator*) override {}
  CouplingSource couplingSource() override { return {}; }
  int addSamplePoints(const std::vector<Real3>&) override { return 0; }
  void requestSamples(int) override {}
  const InterfaceSample* sampleFluid(int) override { return nullptr; }
  void addBufferParticles(const std::vector<Real3>&, int) override {}
  void fillBuffer(const CouplingSource&, int, FillMode) override {}
  std::vector<InterfaceEvents> takeInterfaceEvents() override { return {}; }
  void couplingWritten() override {}
  SnapshotData snapshot(double, std::int64_t) const override { return {}; }
  SubdomainState saveState() const override {
    ++saves;
    SubdomainState st;
    st.time = t_;
    st.criteria = crit_;
    return st;
  }
  void finish() override { log_.lines.push_back("FIN " + id()); }
  void loadState(const SubdomainState& st) override {
    log_.lines.push_back("RESTORE " + id() + " t " + fmt(st.time));
    t_ = st.time;
    crit_ = st.criteria;
  }

  /// The viscous criterion an interaction finds at the time the subdomain has reached.
  std::function<double(double)> visc;
  mutable int saves = 0;

 private:
  double t_ = 0;
  StabilityCriteria crit_;
  std::string id() const { return std::to_string(index_); }
  int index_;
  SimParams p_;
  Log& log_;
};

/// Logs each VR as "VR tick: s=state ..." with state e (step end), p (predicted) or - (not at the tick).
class RecordingCoupler : public Coupler {
 public:
  explicit RecordingCoupler(Log& log) : log_(log) {}
  void couple(const CouplingEvent& e) override {
    std::string l = "VR " + std::to_string(e.tick) + " t " + fmt(e.time) + ":";
    for (std::size_t s = 0; s < e.atTick.size(); ++s)
      l += " " + std::string(!e.atTick[s] ? "-" : e.predicted[s] ? "p" : "e");
    log_.lines.push_back(l);
    events.push_back(e);
  }
  std::vector<CouplingEvent> events;
  std::vector<double> saveState() const override { return {}; }
  void loadState(const std::vector<double>&) override {}

 private:
  Log& log_;
};

struct Rig {
  Log log;
  std::vector<std::unique_ptr<RecordingSubdomain>> sds;
  RecordingCoupler coupler{log};
  std::unique_ptr<Driver> driver;
  Rig(const std::vector<double>& h, DriverConfig cfg) {
    std::vector<Subdomain*> raw;
    for (std::size_t i = 0; i < h.size(); ++i) {
      sds.push_back(std::make_unique<RecordingSubdomain>(static_cast<int>(i), h[i], log));
      raw.push_back(sds.back().get());
    }
    driver = std::make_unique<Driver>(raw, &coupler, cfg);
  }
  /// One global step's log, without the first step's priming interactions (one IP per subdomain).
  std::vector<std::string> step() {
    const std::size_t priming = driver->globalSteps() == 0 ? sds.size() : 0;
    driver->advance();
    std::vector<std::string> l(log.lines.begin() + static_cast<std::ptrdiff_t>(priming), log.lines.end());
    log.lines.clear();
    return l;
  }
};

DriverConfig ltsConfig(std::vector<std::pair<int, int>> coupled, LevelRule rule = LevelRule::Round) {
  DriverConfig c;
  c.lts = true;
  c.rule = rule;
  c.coupled = std::move(coupled);
  return c;
}

TEST(DriverLts, TwoLevelsMeetAtTheFineStepEndsAndTheCoarsePredictor) {
  Rig r({1e-3, 2e-3}, ltsConfig({{0, 1}}));
  const std::vector<std::string> want{"IP 1",
                                      "PRE 1 dt 0.002",
                                      "IP 0",
                                      "PRE 0 dt 0.001",
                                      "IC 0",
                                      "COR 0 dt 0.001 t 0.001",
                                      "VR 2 t 0.001: e p",  // the fine step end meets the coarse predictor
                                      "IC 1",
                                      "COR 1 dt 0.002 t 0.002",
                                      "IP 0",
                                      "PRE 0 dt 0.001",
                                      "IC 0",
                                      "COR 0 dt 0.001 t 0.002",
                                      "VR 4 t 0.002: e e"};
  EXPECT_EQ(r.step(), want) << r.log.str();
  EXPECT_EQ(r.driver->levels(), (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(r.driver->time(), 2e-3);
  EXPECT_EQ(r.driver->state().localSteps, (std::vector<std::int64_t>{2, 1}));
}

// --sync-timing: every event's clock waits for its own subdomain's work (a VR for the coupler's,
// through any subdomain), so that an asynchronous backend books each subdomain's time to it.
TEST(DriverLts, SynchronousTimingWaitsAfterEachEvent) {
  Rig r({1e-3, 2e-3}, ltsConfig({{0, 1}}));
  const std::vector<std::string> unsynced = r.step();
  for (const std::string& l : unsynced) EXPECT_NE(l.rfind("FIN", 0), 0u) << r.log.str();
  r.driver->setSynchronousTiming(true);
  const std::vector<std::string> l = r.step();
  ASSERT_EQ(l.size(), 2 * unsynced.size());
  for (std::size_t i = 0; i < l.size(); i += 2) {
    const bool vr = l[i].rfind("VR", 0) == 0;
    const std::string who = vr ? "0" : l[i].substr(l[i].find(' ') + 1, 1);
    EXPECT_EQ(l[i + 1], "FIN " + who) << "after " << l[i];
  }
}

TEST(DriverLts, ThreeLevelsExchangeOnlyBetweenSidesAtTheSameTick) {
  Rig r({1e-3, 2e-3, 4e-3}, ltsConfig({{0, 1}, {1, 2}}));
  std::vector<std::string> vr;
  for (const std::string& l : r.step())
    if (l.rfind("VR", 0) == 0) vr.push_back(l);
  // Ticks of 0.5 ms. Level 2 is at a tick only at its predictor (4) and its end (8); level 1 at
  // its predictors (2, 6) and ends (4, 8).
  EXPECT_EQ(vr, (std::vector<std::string>{"VR 2 t 0.001: e p -", "VR 4 t 0.002: e e p", "VR 6 t 0.003: e p -",
                                          "VR 8 t 0.004: e e e"}))
      << r.log.str();
  EXPECT_EQ(r.driver->state().localSteps, (std::vector<std::int64_t>{4, 2, 1}));
  for (const CouplingEvent& e : r.coupler.events) EXPECT_FALSE(e.everyHalfStep);
}

// VResMidStepRefill: a VR at every tick (each finest predictor too), and each event tells where a
// side that is not at the tick already is (the coarser levels step first), which the coupler's
// interpolation in time needs.
TEST(DriverLts, MidStepCouplingMeetsEveryLevelAtEachHalfStepAndSaysWhereThePartnerIs) {
  DriverConfig cfg = ltsConfig({{0, 1}, {1, 2}});
  cfg.midStepCoupling = true;
  Rig r({1e-3, 2e-3, 4e-3}, cfg);
  std::vector<std::string> vr;
  for (const std::string& l : r.step())
    if (l.rfind("VR", 0) == 0) vr.push_back(l);
  EXPECT_EQ(vr,
            (std::vector<std::string>{"VR 1 t 0.0005: p - -", "VR 2 t 0.001: e p -", "VR 3 t 0.0015: p - -",
                                      "VR 4 t 0.002: e e p", "VR 5 t 0.0025: p - -", "VR 6 t 0.003: e p -",
                                      "VR 7 t 0.0035: p - -", "VR 8 t 0.004: e e e"}))
      << r.log.str();
  ASSERT_EQ(r.coupler.events.size(), 8u);
  for (const CouplingEvent& e : r.coupler.events) {
    EXPECT_TRUE(e.everyHalfStep);
    EXPECT_EQ(e.level, (std::vector<int>{0, 1, 2}));
    // Level k's state is at the next multiple of 2^k ticks: the end of its present half step.
    const std::int64_t t = e.tick;
    EXPECT_EQ(e.stateTick, (std::vector<std::int64_t>{t, (t + 1) / 2 * 2, (t + 3) / 4 * 4})) << "tick " << t;
  }
}

TEST(DriverLts, MaxLevelDiffLowersTheCoarseSideAndDtGKeepsEveryLevelStable) {
  // Stable steps 1, 4 ms: level 2 for the coarse side, lowered to 1 by maxleveldiff 1; dt_g =
  // min(1 ms x 2, 4 ms x 1) = 2 ms.
  Rig r({1e-3, 4e-3}, ltsConfig({{0, 1}}));
  r.step();
  EXPECT_EQ(r.driver->levels(), (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(r.driver->time(), 2e-3);
  // Uncoupled, the coarse side keeps level 2.
  Rig u({1e-3, 4e-3}, ltsConfig({}));
  u.step();
  EXPECT_EQ(u.driver->levels(), (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(u.driver->time(), 4e-3);
}

TEST(DriverLts, RoundTakesARatioJustBelowTwoWithoutExceedingEitherStep) {
  // A coarse stable step 1.999 ms: round gives it level 1 and dt_g = 1.999 ms, so the fine level
  // steps 0.9995 ms (<= 1 ms); floor keeps both at level 0 and steps 1 ms.
  Rig r({1e-3, 1.999e-3}, ltsConfig({{0, 1}}));
  const std::vector<std::string> l = r.step();
  EXPECT_EQ(r.driver->levels(), (std::vector<int>{0, 1}));
  EXPECT_EQ(l[1], "PRE 1 dt 0.001999");
  EXPECT_EQ(l[3], "PRE 0 dt 0.0009995");
  Rig f({1e-3, 1.999e-3}, ltsConfig({{0, 1}}, LevelRule::Floor));
  f.step();
  EXPECT_EQ(f.driver->levels(), (std::vector<int>{0, 0}));
  EXPECT_DOUBLE_EQ(f.driver->time(), 1e-3);
}

TEST(DriverLts, OffIsTheUniformStepAtTheSmallestStableStep) {
  DriverConfig c;  // lts off
  Rig r({1e-3, 2e-3}, c);
  const std::vector<std::string> want{"IP 0",
                                      "IP 1",
                                      "PRE 0 dt 0.001",
                                      "PRE 1 dt 0.001",
                                      "IC 0",
                                      "IC 1",
                                      "COR 0 dt 0.001 t 0.001",
                                      "COR 1 dt 0.001 t 0.001",
                                      "VR 2 t 0.001: e e"};
  EXPECT_EQ(r.step(), want) << r.log.str();
}

TEST(DriverLts, LocalStepObserverAndLevelHistory) {
  Rig r({1e-3, 2e-3}, ltsConfig({{0, 1}}));
  std::vector<std::string> seen;
  r.driver->onLocalStep([&](int s, double t) { seen.push_back(std::to_string(s) + "@" + fmt(t)); });
  r.step();
  r.step();
  EXPECT_EQ(seen,
            (std::vector<std::string>{"0@0.001", "1@0.002", "0@0.002", "0@0.003", "1@0.004", "0@0.004"}));
  const DriverState& st = r.driver->state();
  EXPECT_EQ(st.levelMin, (std::vector<int>{0, 1}));
  EXPECT_EQ(st.levelMax, (std::vector<int>{0, 1}));
  EXPECT_EQ(st.levelSum, (std::vector<std::int64_t>{0, 2}));
}

TEST(DriverLts, NeedsTheSymplecticIntegrator) {
  class VerletSubdomain : public RecordingSubdomain {
   public:
    using RecordingSubdomain::RecordingSubdomain;
    int stages() const override { return 1; }
  };
  Log log;
  VerletSubdomain a(0, 1e-3, log), b(1, 2e-3, log);
  EXPECT_THROW(Driver({&a, &b}, nullptr, ltsConfig({})), std::invalid_argument);
  EXPECT_NO_THROW(Driver({&a, &b}, nullptr, DriverConfig{}));
}

// The fine side's criterion jumps (its stable step halves) from t = 2.5 ms, inside the second
// global step: its local step at 3 -> 4 ms, taken with 1 ms, is over 1.25 x the stable 0.5 ms,
// so the step starts again from 2 ms with the fine side at 0.5 ms (and the coarse side lowered
// to one level above it, 1 ms). The abandoned attempt's local steps are not counted.
TEST(DriverLts, AnUnstableLocalStepStartsTheGlobalStepAgainWithNewLevels) {
  Rig r({1e-3, 2e-3}, ltsConfig({{0, 1}}));
  r.sds[0]->visc = [](double t) { return t >= 2.5e-3 ? 1.0 : 0.0; };
  std::vector<StepRepeat> repeats;
  std::vector<std::string> seen;
  r.driver->onLocalStep([&](int s, double t) { seen.push_back(std::to_string(s) + "@" + fmt(t)); });
  r.driver->onRepeat([&](const StepRepeat& x) {
    repeats.push_back(x);
    seen.clear();  // as ForceOutput::discard does
  });
  r.step();
  EXPECT_TRUE(repeats.empty());
  ASSERT_TRUE(r.driver->guardPeak().has_value());  // the headroom of a quiet step: its steps are stable
  EXPECT_LE(r.driver->guardPeak()->dtInUse, r.driver->guardPeak()->dtStable * (1 + 1e-12));
  seen.clear();
  const std::vector<std::string> l = r.step();
  ASSERT_EQ(repeats.size(), 1u) << r.log.str();
  EXPECT_EQ(repeats[0].globalStep, 1);
  EXPECT_DOUBLE_EQ(repeats[0].time, 2e-3);
  EXPECT_EQ(repeats[0].subdomain, 0);
  EXPECT_EQ(repeats[0].level, 0);
  EXPECT_DOUBLE_EQ(repeats[0].dtInUse, 1e-3);
  EXPECT_NEAR(repeats[0].dtStable, 0.5e-3, 1e-12);
  EXPECT_DOUBLE_EQ(repeats[0].reachedTime, 4e-3);
  ASSERT_TRUE(r.driver->guardPeak().has_value());  // the closest approach is the step that failed
  EXPECT_DOUBLE_EQ(r.driver->guardPeak()->dtInUse / r.driver->guardPeak()->dtStable,
                   repeats[0].dtInUse / repeats[0].dtStable);
  EXPECT_EQ(r.driver->state().repeats, 1);
  EXPECT_NE(std::find(l.begin(), l.end(), "RESTORE 0 t 0.002"), l.end());
  EXPECT_NE(std::find(l.begin(), l.end(), "RESTORE 1 t 0.002"), l.end());
  EXPECT_EQ(l.back(), "VR 4 t 0.003: e e");  // the repeated step: ticks of 0.25 ms, to 3 ms
  EXPECT_EQ(r.driver->levels(), (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(r.driver->time(), 3e-3);
  EXPECT_EQ(r.driver->state().localSteps, (std::vector<std::int64_t>{4, 2}));
  EXPECT_EQ(seen, (std::vector<std::string>{"0@0.0025", "1@0.003", "0@0.003"}));
  // The state is kept once per global step of more than one level, not per attempt.
  EXPECT_EQ(r.sds[0]->saves, 2);
}

TEST(DriverLts, UniformSteppingKeepsNoStateAndRepeatsNothing) {
  DriverConfig c;  // lts off: the uniform loop, which takes each step's dt from the step before
  Rig r({1e-3, 2e-3}, c);
  r.sds[0]->visc = [](double t) { return t >= 2.5e-3 ? 1.0 : 0.0; };
  for (int k = 0; k < 4; ++k) r.step();
  EXPECT_EQ(r.sds[0]->saves, 0);
  EXPECT_EQ(r.driver->state().repeats, 0);
  EXPECT_FALSE(r.driver->guardPeak().has_value());
}

TEST(DriverLts, AFlowFasterThanAnyGlobalStepStopsTheRunWithADiagnosis) {
  DriverConfig c = ltsConfig({{0, 1}});
  c.maxRepeats = 3;
  Rig r({1e-3, 2e-3}, c);
  int calls = 0;  // each interaction finds a criterion twice the last one's
  r.sds[0]->visc = [&](double t) { return t >= 2.5e-3 ? std::ldexp(1.0, ++calls) : 0.0; };
  std::string message;
  try {
    for (int k = 0; k < 10; ++k) r.step();
  } catch (const InstabilityError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("repeated 3 times"), std::string::npos) << message;
  EXPECT_NE(message.find("subdomain 0"), std::string::npos) << message;
  EXPECT_GE(r.driver->state().repeats, 3);
}

}  // namespace
}  // namespace vrsph
