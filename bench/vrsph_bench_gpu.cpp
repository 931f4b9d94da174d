// vrsph-bench-gpu: GPU throughput of the CUDA backend (particle-steps/s and pair interactions/s)
// on the cases of vrsph-bench (bench/BenchCases.h) at 1e5 to 2e7 particles, with the card's
// ceilings measured in the same run. Method and results: docs/results/gpu-throughput.md.
//
// Per case and size: generate, make the GPU solver (makeGpuSolver) and drive it with our own
// Driver over a thin Subdomain wrapper that can record cudaEvents around each phase. Untimed:
// 2 warm-up global steps (the first also primes), 1 step with pair counting on, 1 step to size
// the measurement. Timed: N global steps (N >= 3, about --target seconds) with counting and
// events off, cudaDeviceSynchronize before reading the clock. Then (not in the headline figure)
// a few steps with phase events on, for the per-phase shares, and the interaction launcher alone
// on a copy of the particles, for the share of a step spent outside the interaction kernels.
//
// Exit status: 0 on success and when no CUDA device is visible ("no CUDA device: skipped");
// 1 when a device is there but unusable, or on a CUDA / solver error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/SolverSetup.h"
#include "bench/BenchCases.h"
#include "bench/GpuBenchTools.h"
#include "case/CaseDef.h"
#include "case/ParticleGenerator.h"
#include "gpu/GpuSubdomain.h"
#include "src_lts/Driver.h"
#include "src_mr/VresCoupler.h"

namespace vrsph {
namespace {

using namespace bench;
namespace g = bench::gpu;

// ---------------------------------------------------------------------------------------------
// Assumptions of the roofline columns (docs/results/gpu-throughput.md explains the counts).

/// FP64 operations (add, sub, mul, div, sqrt each 1; compares and pow excluded) of one
/// fluid-fluid pair in PairTerms.h fluidPair, per feature set: Wendland + laminar viscosity
/// (taylorgreen2d, periodicbox3d) and Wendland + artificial viscosity + Fourtakas diffusion
/// (dam breaks).
constexpr double kBodyFlopsLaminar = 52;   // 50 before the divisions became products (2026-12-15)
constexpr double kBodyFlopsDamBreak = 68;  // 64 before
/// FP64 operations per candidate of the neighbour loop (rab: 3, r2: 5) and candidates per pair
/// inside the support: cells of half the support, rows and row ends beyond the support trimmed
/// (GridView.h); a Monte Carlo over the position in the cell gives 21.6 of the 5x5 cells in 2D
/// (0.863 x 6.25 / pi) and 84.2 of the 5x5x5 in 3D (0.674 x 15.625 / (4 pi / 3)).
constexpr double kFlopsPerCandidate = 8;
constexpr double kPi = 3.14159265358979323846;
double candidatesPerPair(int dim) {
  return dim == 2 ? 0.863 * 6.25 / kPi : 0.674 * 15.625 / (4 * kPi / 3);
}
double flopsPerPair(const CaseInfo& ci) {
  const bool laminar = ci.kind == CaseKind::TaylorGreen2D || ci.kind == CaseKind::PeriodicBox3D;
  return (laminar ? kBodyFlopsLaminar : kBodyFlopsDamBreak) + kFlopsPerCandidate * candidatesPerPair(ci.dim);
}
/// Bytes one pair reads of its neighbour b if nothing were reused from cache: pos, vel (3 x 8
/// each), rho, press (8 each).
constexpr double kBytesPerPair = 64;

// ---------------------------------------------------------------------------------------------

/// The subdomain as the driver sees it, with cudaEvents around the phases when `events` is set.
class TimedSubdomain : public Subdomain {
 public:
  explicit TimedSubdomain(Subdomain& s) : s_(s) {}
  g::PhaseEvents* events = nullptr;

  int index() const override { return s_.index(); }
  const SimParams& params() const override { return s_.params(); }
  int stages() const override { return s_.stages(); }
  void interact(Phase phase) override {
    begin(phase);
    s_.interact(phase);
    end(phase);
  }
  void predict(real dt) override {
    begin(Phase::PRE);
    s_.predict(dt);
    end(Phase::PRE);
  }
  void correct(real dt, double tEnd) override {
    begin(Phase::COR);
    s_.correct(dt, tEnd);
    end(Phase::COR);
  }
  StabilityCriteria criteria() const override { return s_.criteria(); }
  void resetCriteria() override { s_.resetCriteria(); }
  void setReferenceStep(real dt) override { s_.setReferenceStep(dt); }
  std::size_t particleCount() const override { return s_.particleCount(); }
  std::size_t fluidCount() const override { return s_.fluidCount(); }
  std::uint64_t takePairCount() override { return s_.takePairCount(); }
  std::vector<ExcludedParticle> takeExcluded() override { return s_.takeExcluded(); }
  std::vector<BodyLoad> bodyLoads() const override { return s_.bodyLoads(); }
  std::uint64_t openCreated() const override { return s_.openCreated(); }
  std::uint64_t openRemoved() const override { return s_.openRemoved(); }
  SnapshotData snapshot(double time, std::int64_t step) const override { return s_.snapshot(time, step); }
  SubdomainState saveState() const override { return s_.saveState(); }
  void loadState(const SubdomainState& st) override { s_.loadState(st); }
  void setIdAllocator(IdAllocator* ids) override { s_.setIdAllocator(ids); }
  CouplingSource couplingSource() override { return s_.couplingSource(); }
  int addSamplePoints(const std::vector<Real3>& x) override { return s_.addSamplePoints(x); }
  void requestSamples(int set) override { s_.requestSamples(set); }
  const InterfaceSample* sampleFluid(int set) override { return s_.sampleFluid(set); }
  void addBufferParticles(const std::vector<Real3>& x, int iface) override {
    s_.addBufferParticles(x, iface);
  }
  void fillBuffer(const CouplingSource& partner, int iface, FillMode mode) override {
    s_.fillBuffer(partner, iface, mode);
  }
  std::vector<InterfaceEvents> takeInterfaceEvents() override { return s_.takeInterfaceEvents(); }
  void couplingWritten() override { s_.couplingWritten(); }

 private:
  void begin(Phase p) {
    if (events) events->begin(static_cast<int>(p));
  }
  void end(Phase p) {
    if (events) events->end(static_cast<int>(p));
  }
  Subdomain& s_;
};

struct Options {
  bool quick = false;
  std::string json;
  std::vector<double> sizes{1e5, 1e6, 1e7, 2e7};
  bool sizesSet = false;
  std::vector<std::string> cases;  // empty: all
  double target = 1.5;             // seconds of timed steps per measurement
  double budget = 270;             // seconds for the whole run; later measurements are skipped
  int minSteps = 3;
  bool vres = false;  // the variable-resolution cost rows instead of the throughput table
};

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{
      "vrsph-bench-gpu: GPU throughput against the card's ceilings (docs/results/gpu-throughput.md)"};
  app.add_flag("--quick", o.quick, "sizes 1e5 and 1e6 only");
  app.add_option("--json", o.json, "also write the rows as JSON to this file");
  CLI::Option* sizes =
      app.add_option("--sizes", o.sizes,
                     "particle counts (default 1e5,1e6,1e7,2e7; 2e7 only for the periodic cases)")
          ->delimiter(',');
  app.add_option("--cases", o.cases, "taylorgreen2d, periodicbox3d, dambreak2d, dambreak3d (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(caseNames()));
  app.add_option("--target", o.target, "seconds of timed steps per measurement (1.5; at least 3 steps)");
  app.add_flag("--vres", o.vres,
               "variable-resolution cost: periodicbox3d with a refined central box against periodicbox3d "
               "of the same particle count (default sizes 1e6,1e7)");
  app.add_option("--budget", o.budget,
                 "wall seconds for the whole run (270): a measurement predicted to end past it is skipped");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  o.sizesSet = sizes->count() > 0;
  if (o.quick && !o.sizesSet) o.sizes = {1e5, 1e6};
  if (o.vres && !o.sizesSet) o.sizes = {1e6, 1e7};
  return o;
}

struct Row {
  std::string name;
  int dim = 0;
  double target = 0;
  std::size_t particles = 0, fluid = 0, bound = 0;
  std::uint64_t pairsPerStep = 0, fluidPairsPerStep = 0;
  int steps = 0;
  double seconds = 0;                       // timed block, wall
  bool fused = false;                       // the timed block's corrector ran in the IC pass
  bool canFuse = false;                     // the case allows both correctors (GpuSubdomain)
  double otherSeconds = 0;                  // the same N steps with the other corrector (A/B)
  std::array<double, kPhaseCount> phase{};  // event block: GPU-timeline seconds per phase
  int eventSteps = 0;
  double eventWall = 0;            // event block, wall
  double interactionCall = 0;      // seconds per interaction launch (kernels only)
  double interactionCallFull = 0;  // the same without the row trim (whole block of cells)
  double bareCall = 0;             // seconds per launch of the bare float pair loop (the ceiling)
  std::uint64_t barePairs = 0;     // pairs it evaluates per launch (fluid-fluid)
  double flopsPerPair = 0;
  double bytesPerParticle = 0;  // device memory of solver + interaction copy
  double setupSeconds = 0, totalSeconds = 0;
  std::string note;  // skipped / failed

  double perStep() const { return steps > 0 ? seconds / steps : 0; }
  double particleStepsPerSecond() const { return seconds > 0 ? double(particles) * steps / seconds : 0; }
  double pairsPerSecond() const { return seconds > 0 ? double(pairsPerStep) * steps / seconds : 0; }
  double neighbours() const { return fluid > 0 ? double(fluidPairsPerStep) / 2 / double(fluid) : 0; }
  double phaseShare(Phase p) const {
    return eventWall > 0 ? phase[static_cast<std::size_t>(p)] / eventWall : 0;
  }
  /// Share of a step outside the interaction kernels: 1 - 2 interaction launches / step. The
  /// launch timed alone is the plain one (no fused corrector), so fusing counts only for what it
  /// saves, not for the work it moves into the IC kernel.
  double outsideShare() const { return perStep() > 0 ? 1 - 2 * interactionCall / perStep() : 0; }
  double perStepOther() const { return steps > 0 ? otherSeconds / steps : 0; }
  double outsideShareOther() const {
    return perStepOther() > 0 ? 1 - 2 * interactionCall / perStepOther() : 0;
  }
  /// Pairs per second of the interaction kernels alone (both launches' pairs over their time).
  double kernelPairsPerSecond() const {
    return interactionCall > 0 ? double(pairsPerStep) / (2 * interactionCall) : 0;
  }
  double barePairsPerSecond() const { return bareCall > 0 ? double(barePairs) / bareCall : 0; }
};

// ---------------------------------------------------------------------------------------------

struct Ceilings {
  g::DeviceProps dev;
  double copyBytesPerSecond = 0;
  std::string copyNote;
};

double nowSeconds() {
  static const auto t0 = Clock::now();
  return seconds(t0, Clock::now());
}

std::size_t freeDeviceBytes() {
  std::size_t f = 0, t = 0;
  g::memInfo(f, t);
  return f;
}

/// One measurement; throws on a solver or CUDA error.
void measure(const CaseInfo& ci, double size, const Options& o, Row& r) {
  const double t0 = nowSeconds();
  CaseDef def = makeCase(ci, size);
  GeneratedCase gen = generateCase(def);
  const std::size_t free0 = freeDeviceBytes();
  Solver solver = makeGpuSolver(def, gen);
  auto* gpuSd = dynamic_cast<vrsph::gpu::GpuSubdomain*>(solver.subdomains.front().get());
  if (!gpuSd) throw std::runtime_error("the GPU solver's subdomain is not a GpuSubdomain");
  TimedSubdomain timed(*gpuSd);
  Driver driver({&timed}, nullptr, driverConfigFor(def, gen));
  solver.driver.reset();
  gen = GeneratedCase{};  // the host copy is no longer needed
  r.particles = timed.particleCount();
  r.fluid = timed.fluidCount();
  r.bound = r.particles - r.fluid;
  r.flopsPerPair = flopsPerPair(ci);

  // Untimed: warm-up, pair count, one step to size N.
  driver.advance();
  driver.advance();
  g::synchronize();
  const std::size_t freeSolver = freeDeviceBytes();
  gpuSd->takePairCount();
  const std::uint64_t boundIP = r.bound > 0 ? boundaryPassPairs(timed) : 0;
  gpuSd->setPairCounting(true);
  driver.advance();
  gpuSd->setPairCounting(false);
  r.fluidPairsPerStep = gpuSd->takePairCount();
  const std::uint64_t boundIC = r.bound > 0 ? boundaryPassPairs(timed) : 0;
  r.pairsPerStep = r.fluidPairsPerStep + boundIP + boundIC;
  g::synchronize();
  const double s0 = nowSeconds();
  driver.advance();
  g::synchronize();
  const double oneStep = nowSeconds() - s0;
  r.setupSeconds = s0 - t0;
  const int n =
      static_cast<int>(std::clamp(std::ceil(o.target / std::max(oneStep, 1e-6)), double(o.minSteps), 1e5));

  // Timed: N steps, counting and events off.
  g::synchronize();
  const double a0 = nowSeconds();
  for (int k = 0; k < n; ++k) driver.advance();
  g::synchronize();
  r.seconds = nowSeconds() - a0;
  r.steps = n;
  // A/B in the same run where the case allows both correctors: the same number of steps with the
  // other one (the corrector fused into the IC pass, or the separate pass), then back.
  r.fused = gpuSd->fusedCorrector();
  gpuSd->setFusedCorrector(!r.fused);
  r.canFuse = gpuSd->fusedCorrector() != r.fused;
  if (r.canFuse) {
    driver.advance();  // untimed: the first step of the other path
    g::synchronize();
    const double b0 = nowSeconds();
    for (int k = 0; k < n; ++k) driver.advance();
    g::synchronize();
    r.otherSeconds = nowSeconds() - b0;
  }
  gpuSd->setFusedCorrector(r.fused);

  // Phase shares: a quarter as many steps with events on (at least 3).
  g::PhaseEvents ev;
  timed.events = &ev;
  const int m = std::max(o.minSteps, n / 4);
  const double e0 = nowSeconds();
  for (int k = 0; k < m; ++k) {
    driver.advance();
    ev.collect();
  }
  g::synchronize();
  r.eventWall = (nowSeconds() - e0) / m;
  timed.events = nullptr;
  for (int p = 0; p < kPhaseCount; ++p)
    r.phase[static_cast<std::size_t>(p)] = ev.seconds()[static_cast<std::size_t>(p)] / m;
  r.eventSteps = m;

  // The interaction kernels alone, on a copy of the current particles.
  std::size_t extra = 0;
  r.interactionCall = g::timeInteraction(*gpuSd, solverOptionsFor(def, SubdomainDef{}), std::max(3, n / 2),
                                         extra, &r.interactionCallFull);
  r.bareCall = g::timeBarePairLoop(*gpuSd, std::max(3, n / 2), r.barePairs);
  const std::size_t used = free0 > freeSolver ? free0 - freeSolver : 0;
  r.bytesPerParticle = double(used + extra) / double(std::max<std::size_t>(r.particles, 1));
  r.totalSeconds = nowSeconds() - t0;
}

// ---------------------------------------------------------------------------------------------

std::string pct(double f) {
  return fmtFix(100 * f, 1) + "%";
}

void printHeader() {
  std::cout
      << "| case | dim | particles | of which boundary | steps timed | s/step | particle-steps/s | pairs/s | "
         "mean neighbours | IP | PRE | IC | COR | outside interaction kernels | kernel pairs/s | "
         "FLOP/pair | GFLOP/s | of FP64 peak | GB/s at 64 B/pair | of copy BW | kernel speed-up of the row "
         "trim | corrector | other corrector: s/step, outside | bare float loop pairs/s | kernel of bare | "
         "device B/particle |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|--"
         "-|---|"
         "\n";
}

void printRow(const Row& r, const Ceilings& c) {
  if (!r.note.empty()) {
    std::cout << "| " << r.name << " | " << r.dim << " | "
              << (r.particles ? std::to_string(r.particles) : fmtSci(r.target)) << " | | " << r.note
              << " | | | | | | | | | | | | | | | | | | | | | |" << std::endl;
    return;
  }
  const double flops = r.pairsPerSecond() * r.flopsPerPair;
  const double bytes = r.pairsPerSecond() * kBytesPerPair;
  std::cout << "| " << r.name << " | " << r.dim << " | " << r.particles << " | " << r.bound << " | "
            << r.steps << " | " << fmtStep(r.perStep()) << " | " << fmtSci(r.particleStepsPerSecond())
            << " | " << fmtSci(r.pairsPerSecond()) << " | " << fmtFix(r.neighbours(), 1) << " | "
            << pct(r.phaseShare(Phase::IP)) << " | " << pct(r.phaseShare(Phase::PRE)) << " | "
            << pct(r.phaseShare(Phase::IC)) << " | " << pct(r.phaseShare(Phase::COR)) << " | "
            << pct(r.outsideShare()) << " | " << fmtSci(r.kernelPairsPerSecond()) << " | "
            << fmtFix(r.flopsPerPair, 0) << " | " << fmtFix(flops * 1e-9, 0) << " | "
            << (c.dev.fp64VectorPeak > 0 ? pct(flops / c.dev.fp64VectorPeak) : "?") << " | "
            << fmtFix(bytes * 1e-9, 0) << " | "
            << (c.copyBytesPerSecond > 0 ? pct(bytes / c.copyBytesPerSecond) : "?") << " | "
            << (r.interactionCall > 0 ? fmtFix(r.interactionCallFull / r.interactionCall, 3) : "?") << " | "
            << (r.fused ? "fused in IC" : "separate") << " | "
            << (r.canFuse ? fmtStep(r.perStepOther()) + ", " + pct(r.outsideShareOther()) : "-") << " | "
            << fmtSci(r.barePairsPerSecond()) << " | "
            << (r.barePairsPerSecond() > 0 ? pct(r.kernelPairsPerSecond() / r.barePairsPerSecond()) : "?")
            << " | " << fmtFix(r.bytesPerParticle, 0) << " |" << std::endl;
}

nlohmann::json rowJson(const Row& r, const Ceilings& c) {
  nlohmann::json j = {{"case", r.name}, {"dim", r.dim}, {"target_particles", r.target}};
  if (!r.note.empty()) {
    j["note"] = r.note;
    return j;
  }
  const double flops = r.pairsPerSecond() * r.flopsPerPair;
  j.update({{"particles", r.particles},
            {"fluid", r.fluid},
            {"boundary", r.bound},
            {"steps", r.steps},
            {"seconds", r.seconds},
            {"seconds_per_step", r.perStep()},
            {"particle_steps_per_second", r.particleStepsPerSecond()},
            {"pairs_per_step", r.pairsPerStep},
            {"fluid_pairs_per_step", r.fluidPairsPerStep},
            {"pairs_per_second", r.pairsPerSecond()},
            {"mean_neighbours_per_fluid_particle", r.neighbours()},
            {"event_steps", r.eventSteps},
            {"event_wall_seconds_per_step", r.eventWall},
            {"phase_seconds_per_step",
             {{"IP", r.phase[0]}, {"PRE", r.phase[1]}, {"IC", r.phase[2]}, {"COR", r.phase[3]}}},
            {"interaction_launch_seconds", r.interactionCall},
            {"interaction_launch_seconds_full_block", r.interactionCallFull},
            {"outside_interaction_share", r.outsideShare()},
            {"fused_corrector", r.fused},
            {"seconds_per_step_other_corrector", r.perStepOther()},
            {"outside_interaction_share_other_corrector", r.outsideShareOther()},
            {"kernel_pairs_per_second", r.kernelPairsPerSecond()},
            {"bare_float_loop_seconds_per_launch", r.bareCall},
            {"bare_float_loop_pairs_per_launch", r.barePairs},
            {"bare_float_loop_pairs_per_second", r.barePairsPerSecond()},
            {"flops_per_pair_assumed", r.flopsPerPair},
            {"flops_per_second", flops},
            {"fp64_vector_peak_share", c.dev.fp64VectorPeak > 0 ? flops / c.dev.fp64VectorPeak : 0},
            {"bytes_per_second_at_64_bytes_per_pair", r.pairsPerSecond() * kBytesPerPair},
            {"device_bytes_per_particle", r.bytesPerParticle},
            {"setup_seconds", r.setupSeconds},
            {"total_seconds", r.totalSeconds}});
  return j;
}

// ---------------------------------------------------------------------------------------------
// Variable-resolution cost (--vres): the VR phase (the coupler: interface sampling, creation,
// the buffers' interpolation) and the step-end transitions as shares of a global step, and the
// device bytes per particle, on periodicbox3d-vres against periodicbox3d of the same count.

/// The coupler as the driver sees it, timed to the wall with the device drained before and after
/// each call when `on` (so its kernels are inside the interval and nothing before them is).
class TimedCoupler : public Coupler {
 public:
  explicit TimedCoupler(Coupler& c) : c_(c) {}
  bool on = false;
  double seconds = 0;
  int calls = 0;
  void couple(const CouplingEvent& e) override {
    if (!on) return c_.couple(e);
    g::synchronize();
    const double t0 = nowSeconds();
    c_.couple(e);
    g::synchronize();
    seconds += nowSeconds() - t0;
    ++calls;
  }
  std::vector<double> saveState() const override { return c_.saveState(); }
  void loadState(const std::vector<double>& st) override { c_.loadState(st); }

 private:
  Coupler& c_;
};

/// The subdomain with its corrector (integration, the interface transitions, exclusion) timed
/// the same way when `on`.
class TimedCorrector : public TimedSubdomain {
 public:
  using TimedSubdomain::TimedSubdomain;
  bool on = false;
  double seconds = 0;
  void correct(real dt, double tEnd) override {
    if (!on) return TimedSubdomain::correct(dt, tEnd);
    g::synchronize();
    const double t0 = nowSeconds();
    TimedSubdomain::correct(dt, tEnd);
    g::synchronize();
    seconds += nowSeconds() - t0;
  }
};

struct VresRow {
  std::string name;
  double target = 0;
  std::vector<std::size_t> particles;  // per subdomain
  std::size_t total = 0;
  int steps = 0;
  double seconds = 0;                      // the timed block, no synchronisation inside
  double syncedPerStep = 0;                // the block with the VR and COR intervals drained
  double vrPerStep = 0;                    // VR calls, per global step
  VresCoupler::Profile vrParts;            // the VR's parts (VresCoupler::profile), per global step
  double corPerStep = 0;                   // COR of all subdomains, per global step
  double bytesPerParticle = 0;             // solver's device memory after the warm-up
  std::uint64_t created = 0, removed = 0;  // in the timed block, all interfaces
  std::string note;
  double perStep() const { return steps > 0 ? seconds / steps : 0; }
  double particleStepsPerSecond() const { return seconds > 0 ? double(total) * steps / seconds : 0; }
};

std::uint64_t interfaceEvents(const Solver& s, bool created) {
  const auto* c = dynamic_cast<const VresCoupler*>(s.coupler.get());
  std::uint64_t n = 0;
  if (c)
    for (const VresCoupler::InterfaceStats& st : c->stats()) n += created ? st.created : st.removed;
  return n;
}

/// One row: the case made, warmed up (2 steps), N steps timed plain, then N steps with the VR
/// and COR intervals drained and timed.
void measureVres(const CaseDef& def, const Options& o, VresRow& r) {
  GeneratedCase gen = generateCase(def);
  const std::size_t free0 = freeDeviceBytes();
  Solver solver = makeGpuSolver(def, gen);
  std::vector<std::unique_ptr<TimedCorrector>> timed;
  std::vector<Subdomain*> raw;
  for (const auto& sd : solver.subdomains) {
    timed.push_back(std::make_unique<TimedCorrector>(*sd));
    raw.push_back(timed.back().get());
  }
  std::unique_ptr<TimedCoupler> coupler;
  if (solver.coupler) coupler = std::make_unique<TimedCoupler>(*solver.coupler);
  Driver driver(raw, coupler.get(), driverConfigFor(def, gen));
  solver.driver.reset();
  gen = GeneratedCase{};
  driver.advance();
  driver.advance();
  g::synchronize();
  const std::size_t freeSolver = freeDeviceBytes();
  for (Subdomain* sd : raw) r.particles.push_back(sd->particleCount());
  r.total = 0;
  for (std::size_t n : r.particles) r.total += n;
  r.bytesPerParticle =
      double(free0 > freeSolver ? free0 - freeSolver : 0) / double(std::max<std::size_t>(r.total, 1));
  const double s0 = nowSeconds();
  driver.advance();
  g::synchronize();
  const double oneStep = nowSeconds() - s0;
  const int n =
      static_cast<int>(std::clamp(std::ceil(o.target / std::max(oneStep, 1e-6)), double(o.minSteps), 1e4));
  const std::uint64_t c0 = interfaceEvents(solver, true), d0 = interfaceEvents(solver, false);
  g::synchronize();
  const double a0 = nowSeconds();
  for (int k = 0; k < n; ++k) driver.advance();
  g::synchronize();
  r.seconds = nowSeconds() - a0;
  r.steps = n;
  r.created = interfaceEvents(solver, true) - c0;
  r.removed = interfaceEvents(solver, false) - d0;
  if (coupler) coupler->on = true;
  for (auto& t : timed) t->on = true;
  const auto* vres = dynamic_cast<const VresCoupler*>(solver.coupler.get());
  const VresCoupler::Profile p0 = vres ? vres->profile() : VresCoupler::Profile{};
  const double b0 = nowSeconds();
  for (int k = 0; k < n; ++k) driver.advance();
  g::synchronize();
  r.syncedPerStep = (nowSeconds() - b0) / n;
  r.vrPerStep = coupler ? coupler->seconds / n : 0;
  if (vres) {
    const VresCoupler::Profile& p1 = vres->profile();
    r.vrParts = {(p1.sample - p0.sample) / n, (p1.spawn - p0.spawn) / n, (p1.fill - p0.fill) / n};
  }
  for (auto& t : timed) r.corPerStep += t->seconds / n;
}

int runVres(const Options& o, const Ceilings& c) {
  std::cout << "Variable-resolution cost on " << c.dev.name
            << ": periodicbox3d-vres (Taylor-Green extruded in y, a central box of 0.48 of the period "
               "refined by 2, holding about half of the particles) against periodicbox3d of the same "
               "count. Plain: N global steps timed as a block. Synced: the same N steps with the device "
               "drained around each VR call and each corrector, whose intervals give the shares (of the "
               "synced step).\n\n"
            << "| case | particles (per subdomain) | steps | s/step | particle-steps/s | synced s/step | VR "
               "share | of it: sampling, creation, buffer fill | "
               "COR share (incl. transitions) | created, removed per step | device B/particle |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  int failures = 0;
  for (double size : o.sizes) {
    VresRow v, u;
    v.name = "periodicbox3d-vres", v.target = size;
    u.name = "periodicbox3d", u.target = size;
    try {
      measureVres(periodicVresCase(size), o, v);
      measureVres(makeCase(kCases[1], double(v.total)), o, u);
    } catch (const std::exception& e) {
      (v.note.empty() ? v.note : u.note) = std::string("failed: ") + e.what();
      ++failures;
    }
    for (const VresRow* r : {&v, &u}) {
      if (!r->note.empty() || r->steps == 0) {
        std::cout << "| " << r->name << " | " << fmtSci(r->target) << " | " << r->note
                  << " | | | | | | | | |\n";
        continue;
      }
      std::string per;
      for (std::size_t k = 0; k < r->particles.size(); ++k)
        per += (k ? " + " : "") + std::to_string(r->particles[k]);
      std::cout << "| " << r->name << " | " << r->total << " (" << per << ") | " << r->steps << " | "
                << fmtStep(r->perStep()) << " | " << fmtSci(r->particleStepsPerSecond()) << " | "
                << fmtStep(r->syncedPerStep) << " | " << pct(r->vrPerStep / r->syncedPerStep) << " | "
                << pct(r->vrParts.sample / r->syncedPerStep) << ", "
                << pct(r->vrParts.spawn / r->syncedPerStep) << ", " << pct(r->vrParts.fill / r->syncedPerStep)
                << " | " << pct(r->corPerStep / r->syncedPerStep) << " | "
                << fmtFix(double(r->created) / r->steps, 1) << ", "
                << fmtFix(double(r->removed) / r->steps, 1) << " | " << fmtFix(r->bytesPerParticle, 0) << " |"
                << std::endl;
    }
  }
  return failures > 0 ? 1 : 0;
}

int run(const Options& o) {
  std::cout << "# vrsph-bench-gpu" << (o.quick ? " (quick)" : "") << ", " << kPrecisionName
            << " precision\n\n";
  Ceilings c;
  c.dev = g::deviceProps();
  if (!c.dev.usable) {
    if (c.dev.count == 0) {
      std::cout << "no CUDA device: skipped (" << c.dev.reason << ")\n";
      return 0;
    }
    std::cerr << "vrsph-bench-gpu: CUDA device " << c.dev.name << " not usable: " << c.dev.reason << "\n";
    return 1;
  }
  nowSeconds();
  c.copyBytesPerSecond = g::copyBandwidth(std::size_t(1) << 30, 5, c.copyNote);
  std::size_t free0 = 0, total = 0;
  g::memInfo(free0, total);
  std::cout << "Device: " << c.dev.name << " (compute " << c.dev.major << "." << c.dev.minor << ", "
            << c.dev.sms << " SMs at " << fmtFix(c.dev.clockGHz, 3) << " GHz peak clock, "
            << fmtFix(double(total) / (1 << 30), 1) << " GiB, " << fmtFix(double(free0) / (1 << 30), 1)
            << " GiB free, bus " << c.dev.busWidthBits << " bit at " << fmtFix(c.dev.memClockGHz, 3)
            << " GHz)\n\n"
            << "Ceilings:\n"
            << "- device-to-device copy, 1 GiB, best of 5, read + write: "
            << (c.copyBytesPerSecond > 0 ? fmtFix(c.copyBytesPerSecond * 1e-9, 0) + " GB/s"
                                         : "not measured: " + c.copyNote)
            << "\n- FP64 vector peak (assumed: SMs x " << c.dev.fp64LanesPerSm
            << " lanes x 2 (FMA) x peak clock; " << c.dev.peakNote
            << "): " << fmtFix(c.dev.fp64VectorPeak * 1e-12, 1) << " TFLOP/s"
            << (c.dev.fp64TensorPeak > 0 ? "; FP64 tensor (DMMA, unused by the pair loop): " +
                                               fmtFix(c.dev.fp64TensorPeak * 1e-12, 1) + " TFLOP/s"
                                         : "")
            << "\n- the build uses --fmad=false (no FMA contraction, unless VRSPH_CUDA_FMAD=ON), so each"
               " FP64 instruction does 1 FLOP: half the vector peak is the ceiling of this code\n"
            << "- FLOP/pair: fluidPair body (laminar " << kBodyFlopsLaminar << ", dam break "
            << kBodyFlopsDamBreak << ", pow excluded) + " << kFlopsPerCandidate
            << " per neighbour-loop candidate x candidates/pair (2D " << fmtFix(candidatesPerPair(2), 2)
            << ", 3D " << fmtFix(candidatesPerPair(3), 2) << "); bytes/pair: " << kBytesPerPair
            << " (neighbour pos, vel, rho, press, no cache reuse)\n"
            << "- target " << o.target << " s per measurement (at least " << o.minSteps << " steps), budget "
            << o.budget << " s\n\n";
  if (o.vres) return runVres(o, c);
  printHeader();

  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, double> bppByCase;  // device bytes per particle, measured
  double bppMax = 0;
  int failures = 0;
  for (const CaseInfo& ci : kCases) {
    if (!o.cases.empty() && std::find(o.cases.begin(), o.cases.end(), ci.name) == o.cases.end()) continue;
    const bool periodic = ci.kind == CaseKind::TaylorGreen2D || ci.kind == CaseKind::PeriodicBox3D;
    double lastParticles = 0, lastTotal = 0;
    for (double size : o.sizes) {
      Row r;
      r.name = ci.name;
      r.dim = ci.dim;
      r.target = size;
      if (!o.sizesSet && size > 1e7 && !periodic) continue;  // 2e7: periodic cases only
      // Memory: bytes per particle of this case if measured, else the largest seen, + 10%.
      const double bpp = bppByCase.count(ci.name) ? bppByCase[ci.name] : bppMax;
      std::size_t freeNow = 0, tot = 0;
      g::memInfo(freeNow, tot);
      if (bpp > 0 && 1.1 * bpp * size > 0.95 * double(freeNow)) {
        r.note = "skipped: needs about " + fmtFix(1.1 * bpp * size / (1 << 30), 1) + " GiB (" +
                 fmtFix(bpp, 0) + " B/particle measured), " + fmtFix(double(freeNow) / (1 << 30), 1) +
                 " GiB free";
      } else if (lastTotal > 0) {
        // Time: the last size's whole measurement scaled by particle count.
        const double predicted = lastTotal * size / lastParticles;
        if (nowSeconds() + predicted > o.budget)
          r.note = "skipped: predicted " + fmtFix(predicted, 0) + " s would pass the " + fmtFix(o.budget, 0) +
                   " s budget (at " + fmtFix(nowSeconds(), 0) + " s)";
      }
      if (r.note.empty()) {
        try {
          measure(ci, size, o, r);
          bppByCase[ci.name] = std::max(bppByCase[ci.name], r.bytesPerParticle);
          bppMax = std::max(bppMax, r.bytesPerParticle);
          lastParticles = double(r.particles);
          lastTotal = r.totalSeconds;
        } catch (const std::exception& e) {
          r.note = std::string("failed: ") + e.what();
          ++failures;
        }
      }
      printRow(r, c);
      rows.push_back(rowJson(r, c));
      if (!r.note.empty() && r.note.rfind("failed", 0) == 0) break;  // larger sizes would fail too
    }
  }
  std::cout << "\nTotal " << fmtFix(nowSeconds(), 1) << " s\n";
  if (!o.json.empty()) {
    nlohmann::json j = {{"quick", o.quick},
                        {"precision", kPrecisionName},
                        {"target_seconds", o.target},
                        {"budget_seconds", o.budget},
                        {"device",
                         {{"name", c.dev.name},
                          {"compute", std::to_string(c.dev.major) + "." + std::to_string(c.dev.minor)},
                          {"sms", c.dev.sms},
                          {"clock_ghz", c.dev.clockGHz},
                          {"memory_bytes", c.dev.totalBytes},
                          {"fp64_lanes_per_sm", c.dev.fp64LanesPerSm},
                          {"fp64_vector_peak", c.dev.fp64VectorPeak},
                          {"fp64_tensor_peak", c.dev.fp64TensorPeak},
                          {"peak_note", c.dev.peakNote},
                          {"copy_bytes_per_second", c.copyBytesPerSecond}}},
                        {"bytes_per_pair_assumed", kBytesPerPair},
                        {"total_seconds", nowSeconds()},
                        {"rows", rows}};
    std::ofstream out(o.json);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << "vrsph-bench-gpu: cannot write " << o.json << "\n";
      return 1;
    }
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace
}  // namespace vrsph

int main(int argc, char** argv) {
  try {
    return vrsph::run(vrsph::parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "vrsph-bench-gpu: " << e.what() << "\n";
    return 1;
  }
}
