// vrsph-bench: CPU throughput of the solver (particle-steps/s and pair interactions/s) on
// periodic fluid-only boxes and dam-break tanks, at 1 and 2 OpenMP threads, plus the cost of the
// optional inner-loop features ("skip what you don't use"). Results: docs/results/cpu-throughput.md.
//
// Method, per case and size: build the CaseDef in code, generate, make the CPU solver; one untimed
// global step primes the driver, a second untimed step runs with pair counting on; then global
// steps (IP, PRE, IC, COR) are timed with counting off, at each thread count in turn, for at least
// two steps and until the time target is reached.
//
// A pair is one (particle, neighbour) pair within the kernel support, evaluated once, r > 0: a
// fluid particle gathers from fluid and boundary neighbours (CpuSubdomain::takePairCount), and in
// the boundary pass each boundary particle gathers from its fluid neighbours (counted here, since
// the subdomain's count leaves that pass out). Both interaction phases of a step (IP, IC) count.
#include <omp.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/SolverSetup.h"
#include "bench/BenchCases.h"
#include "case/CaseDef.h"
#include "case/ParticleGenerator.h"
#include "core/GridGeometry.h"
#include "cpu/CellSort.h"
#include "cpu/CpuSubdomain.h"
#include "src_mr/VresCoupler.h"

namespace vrsph {
namespace {

using namespace bench;

// ---------------------------------------------------------------------------------------------
// Measurement.

struct Bench {
  CaseDef def;
  GeneratedCase gen;
  Solver solver;
  CpuSubdomain* cpu = nullptr;
  std::size_t particles = 0, fluid = 0, bound = 0;
  std::uint64_t pairsPerStep = 0;       // IP + IC
  std::uint64_t fluidPairsPerStep = 0;  // fluid particles' gathers only (IP + IC)
  double setupSeconds = 0;
};

/// Generates the case, primes the driver, counts the pairs of one step (all untimed).
void setUp(Bench& b, int threads) {
  const auto t0 = Clock::now();
  omp_set_num_threads(threads);
  b.gen = generateCase(b.def);
  b.solver = makeCpuSolver(b.def, b.gen);
  b.cpu = dynamic_cast<CpuSubdomain*>(b.solver.subdomains.front().get());
  if (!b.cpu) throw std::runtime_error("the CPU solver's subdomain is not a CpuSubdomain");
  b.particles = b.cpu->particleCount();
  b.fluid = b.cpu->fluidCount();
  b.bound = b.particles - b.fluid;
  b.solver.driver->advance();  // primes (an extra IP at t = 0) and warms the allocations
  b.cpu->takePairCount();
  const std::uint64_t boundIP = boundaryPassPairs(*b.cpu);
  b.cpu->setPairCounting(true);
  b.solver.driver->advance();
  b.cpu->setPairCounting(false);
  b.fluidPairsPerStep = b.cpu->takePairCount();
  const std::uint64_t boundIC = boundaryPassPairs(*b.cpu);  // positions one step on: close to IC's
  b.pairsPerStep = b.fluidPairsPerStep + boundIP + boundIC;
  b.setupSeconds = seconds(t0, Clock::now());
}

/// CPU seconds of this process (all threads): with `threads` threads on an otherwise idle machine
/// cpu / wall is close to `threads`; well below means other processes took the cores.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Timing {
  int steps = 0;
  double seconds = 0;
  double cpuSeconds = 0;
  double interactSeconds = 0;  // IP + IC, from the driver's phase clock
  double perStep() const { return steps > 0 ? seconds / steps : 0; }
};

/// Advances at least minSteps global steps and until `target` seconds have passed.
Timing timeSteps(Solver& s, int threads, double target, int minSteps, int maxSteps) {
  omp_set_num_threads(threads);
  const auto phase0 = s.driver->phaseSeconds();
  Timing t;
  const double cpu0 = processCpuSeconds();
  const auto t0 = Clock::now();
  while (t.steps < maxSteps && (t.steps < minSteps || t.seconds < target)) {
    s.driver->advance();
    ++t.steps;
    t.seconds = seconds(t0, Clock::now());
  }
  t.cpuSeconds = processCpuSeconds() - cpu0;
  const auto phase1 = s.driver->phaseSeconds();
  t.interactSeconds = (phase1[static_cast<int>(Phase::IP)] - phase0[static_cast<int>(Phase::IP)]) +
                      (phase1[static_cast<int>(Phase::IC)] - phase0[static_cast<int>(Phase::IC)]);
  return t;
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

struct Options {
  bool quick = false;
  std::string json;
  std::vector<double> sizes{1e4, 1e5, 1e6};
  std::vector<int> threads{1, 2};
  std::vector<std::string> cases;  // empty: all
  double target = 1.5;             // seconds of timed steps per (case, size, threads)
  bool featureDemo = true;
  int retries = 0;    // repeats of a measurement whose cpu share is below kMinShare
  bool vres = false;  // the variable-resolution cost rows instead of the throughput table
};

/// Below this share of its cores a measurement counts as disturbed by other processes.
constexpr double kMinShare = 0.9;

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app{"vrsph-bench: CPU particle-steps/s and pair interactions/s (docs/results/cpu-throughput.md)"};
  app.add_flag("--quick", o.quick, "sizes 1e4 and 1e5 only, 0.4 s per measurement");
  app.add_option("--json", o.json, "also write the rows as JSON to this file");
  CLI::Option* sizes =
      app.add_option("--sizes", o.sizes, "particle counts (default 1e4,1e5,1e6)")->delimiter(',');
  app.add_option("--threads", o.threads, "OpenMP thread counts (default 1,2)")->delimiter(',');
  app.add_option("--cases", o.cases, "taylorgreen2d, periodicbox3d, dambreak2d, dambreak3d (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(caseNames()));
  CLI::Option* target = app.add_option("--target", o.target, "seconds of timed steps per measurement (1.5)");
  app.add_option(
      "--retries", o.retries,
      "repeat a measurement while the process got less than 90% of its threads' cores (cpu share), "
      "keep the fastest");
  app.add_flag(
      "--vres", o.vres,
      "variable-resolution cost: periodicbox3d with a refined central box against periodicbox3d of the "
      "same count (default sizes 1e5,1e6; threads: the largest given)");
  bool onlyDemo = false, noDemo = false;
  app.add_flag("--only-feature-demo", onlyDemo, "only the feature-skipping comparison");
  app.add_flag("--no-feature-demo", noDemo, "skip the feature-skipping comparison");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  if (onlyDemo) o.cases = {"none"};
  if (noDemo) o.featureDemo = false;
  if (o.vres && sizes->count() == 0) o.sizes = {1e5, 1e6};
  if (o.quick) {
    if (sizes->count() == 0) o.sizes = {1e4, 1e5};
    if (target->count() == 0) o.target = 0.4;
  }
  return o;
}

struct Row {
  std::string name;
  int dim = 0;
  std::size_t particles = 0, bound = 0;
  int threads = 0;
  Timing t;
  std::uint64_t pairsPerStep = 0, fluidPairsPerStep = 0;
  std::size_t fluid = 0;
  double setupSeconds = 0;
  int attempts = 1;
  std::string error;

  double particleStepsPerSecond() const {
    return t.seconds > 0 ? double(particles) * t.steps / t.seconds : 0;
  }
  double pairsPerSecond() const { return t.seconds > 0 ? double(pairsPerStep) * t.steps / t.seconds : 0; }
  /// Neighbours of a fluid particle (fluid and boundary, self excluded) per interaction.
  double neighbours() const { return fluid > 0 ? double(fluidPairsPerStep) / 2 / double(fluid) : 0; }
  /// Share of `threads` cores this process had while timed (1: the cores were ours).
  double cpuShare() const { return t.seconds > 0 ? t.cpuSeconds / (t.seconds * threads) : 0; }
};

void printHeader() {
  std::cout << "| case | dim | particles | of which boundary | threads | steps timed | s/step | "
               "particle-steps/s | pairs/s | mean neighbours per fluid particle | cpu share |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n";
}

void printRow(const Row& r) {
  if (!r.error.empty()) {
    std::cout << "| " << r.name << " | " << r.dim << " | " << r.particles << " | " << r.bound << " | "
              << r.threads << " | failed: " << r.error << " | | | | | |\n";
    return;
  }
  std::cout << "| " << r.name << " | " << r.dim << " | " << r.particles << " | " << r.bound << " | "
            << r.threads << " | " << r.t.steps << " | " << fmtStep(r.t.perStep()) << " | "
            << fmtSci(r.particleStepsPerSecond()) << " | " << fmtSci(r.pairsPerSecond()) << " | "
            << fmtFix(r.neighbours(), 1) << " | " << fmtFix(r.cpuShare(), 2) << " |" << std::endl;
}

nlohmann::json rowJson(const Row& r) {
  nlohmann::json j = {{"case", r.name},
                      {"dim", r.dim},
                      {"particles", r.particles},
                      {"fluid", r.fluid},
                      {"boundary", r.bound},
                      {"threads", r.threads},
                      {"steps", r.t.steps},
                      {"seconds", r.t.seconds},
                      {"seconds_per_step", r.t.perStep()},
                      {"interaction_seconds", r.t.interactSeconds},
                      {"cpu_seconds", r.t.cpuSeconds},
                      {"cpu_share", r.cpuShare()},
                      {"particle_steps_per_second", r.particleStepsPerSecond()},
                      {"pairs_per_step", r.pairsPerStep},
                      {"fluid_pairs_per_step", r.fluidPairsPerStep},
                      {"pairs_per_second", r.pairsPerSecond()},
                      {"mean_neighbours_per_fluid_particle", r.neighbours()},
                      {"setup_seconds", r.setupSeconds},
                      {"attempts", r.attempts}};
  if (!r.error.empty()) j["error"] = r.error;
  return j;
}

int maxThreads(const Options& o) {
  return *std::max_element(o.threads.begin(), o.threads.end());
}

/// The "skip what you don't use" measurement: the 2D Taylor-Green case (1e5 particles) as set up
/// (laminar viscosity only) against the same particles with forceAllFeatures() (viscosity,
/// density diffusion and shifting all evaluated, with zero coefficients). The two solvers are
/// timed in alternating rounds so that a change of machine load hits both alike.
nlohmann::json featureDemo(const Options& o) {
  const CaseInfo& ci = kCases[0];
  const double size = 1e5;
  Bench plain, forced;
  plain.def = makeCase(ci, size);
  forced.def = plain.def;
  setUp(plain, maxThreads(o));
  {
    // forceAllFeatures must come before the first step, so set the forced solver up by hand.
    omp_set_num_threads(maxThreads(o));
    forced.gen = generateCase(forced.def);
    forced.solver = makeCpuSolver(forced.def, forced.gen);
    forced.cpu = dynamic_cast<CpuSubdomain*>(forced.solver.subdomains.front().get());
    forced.cpu->forceAllFeatures();
    forced.solver.driver->advance();
    forced.solver.driver->advance();
  }
  std::cout << "\n### Feature skipping: " << ci.name << ", " << plain.particles
            << " particles (laminar viscosity only) vs the same with forceAllFeatures()\n\n"
            << "| threads | rounds | steps timed (each) | s/step as is | s/step all features | ratio "
               "all/as-is | cpu share |\n"
            << "|---|---|---|---|---|---|---|\n";
  nlohmann::json out = nlohmann::json::array();
  const int rounds = 4;
  for (int th : o.threads) {
    Timing a, b;
    const auto share = [&] { return (a.cpuSeconds + b.cpuSeconds) / ((a.seconds + b.seconds) * th); };
    for (int attempt = 0; attempt <= o.retries && (attempt == 0 || share() < kMinShare); ++attempt) {
      a = Timing{}, b = Timing{};
      for (int r = 0; r < rounds; ++r) {
        const Timing ta = timeSteps(plain.solver, th, o.target / rounds, 2, 100000);
        const Timing tb = timeSteps(forced.solver, th, 0, ta.steps, ta.steps);  // same step count
        a.steps += ta.steps, a.seconds += ta.seconds, a.interactSeconds += ta.interactSeconds;
        b.steps += tb.steps, b.seconds += tb.seconds, b.interactSeconds += tb.interactSeconds;
        a.cpuSeconds += ta.cpuSeconds, b.cpuSeconds += tb.cpuSeconds;
      }
    }
    const double ratio = b.perStep() / a.perStep();
    std::cout << "| " << th << " | " << rounds << " | " << a.steps << " / " << b.steps << " | "
              << fmtStep(a.perStep()) << " | " << fmtStep(b.perStep()) << " | " << fmtFix(ratio, 2) << " | "
              << fmtFix(share(), 2) << " |" << std::endl;
    out.push_back({{"threads", th},
                   {"particles", plain.particles},
                   {"as_is",
                    {{"steps", a.steps},
                     {"seconds", a.seconds},
                     {"interaction_seconds", a.interactSeconds},
                     {"cpu_seconds", a.cpuSeconds}}},
                   {"all_features",
                    {{"steps", b.steps},
                     {"seconds", b.seconds},
                     {"interaction_seconds", b.interactSeconds},
                     {"cpu_seconds", b.cpuSeconds}}},
                   {"ratio_seconds_per_step", ratio}});
  }
  // Untimed check that the forced features changed the work only: same step count, same states.
  const SnapshotData sa = plain.cpu->snapshot(0, 0), sb = forced.cpu->snapshot(0, 0);
  std::vector<Real3> byId(plain.particles);
  std::vector<char> seen(plain.particles, 0);
  for (std::size_t i = 0; i < sa.size(); ++i) byId[sa.id[i]] = sa.pos[i], seen[sa.id[i]] = 1;
  double dmax = sa.size() == sb.size() ? 0 : HUGE_VAL;  // a particle excluded in one run only
  for (std::size_t i = 0; i < sb.size(); ++i)
    dmax = std::max(dmax, seen[sb.id[i]] ? double(norm(sb.pos[i] - byId[sb.id[i]])) : HUGE_VAL);
  const double rel = dmax / double(plain.def.dp);
  std::cout << "\nAfter " << plain.solver.driver->globalSteps()
            << " steps each: max |x_all - x_as_is| = " << fmtSci(rel) << " dp\n";
  return {
      {"runs", out}, {"steps_each", plain.solver.driver->globalSteps()}, {"max_position_difference_dp", rel}};
}

// ---------------------------------------------------------------------------------------------
// Variable-resolution cost (--vres): the shares of the VR phase (the coupler: interface sampling,
// creation, the buffers' interpolation) and of COR (the corrector with the interface transitions)
// in the driver's own phase clock, on periodicbox3d-vres against periodicbox3d of the same count.

struct VresCost {
  std::string name;
  std::size_t particles = 0;
  std::string perSubdomain;
  Timing t;
  double vr = 0, cor = 0, ip = 0;  // seconds in the timed steps
  VresCoupler::Profile vrParts;    // of vr (VresCoupler::profile)
  std::uint64_t created = 0, removed = 0;
};

VresCost measureVresCost(const CaseDef& def, int threads, double target) {
  omp_set_num_threads(threads);
  VresCost c;
  c.name = def.name;
  GeneratedCase gen = generateCase(def);
  Solver s = makeCpuSolver(def, gen);
  for (const auto& sd : s.subdomains) {
    c.particles += sd->particleCount();
    c.perSubdomain += (c.perSubdomain.empty() ? "" : " + ") + std::to_string(sd->particleCount());
  }
  s.driver->advance();  // primes and warms the allocations
  const auto* coupler = dynamic_cast<const VresCoupler*>(s.coupler.get());
  const auto events = [&](bool created) {
    std::uint64_t n = 0;
    if (coupler)
      for (const VresCoupler::InterfaceStats& st : coupler->stats()) n += created ? st.created : st.removed;
    return n;
  };
  const std::uint64_t c0 = events(true), r0 = events(false);
  const auto p0 = s.driver->phaseSeconds();
  const VresCoupler::Profile q0 = coupler ? coupler->profile() : VresCoupler::Profile{};
  c.t = timeSteps(s, threads, target, 3, 100000);
  const auto p1 = s.driver->phaseSeconds();
  if (coupler) {
    const VresCoupler::Profile& q1 = coupler->profile();
    c.vrParts = {q1.sample - q0.sample, q1.spawn - q0.spawn, q1.fill - q0.fill};
  }
  c.vr = p1[static_cast<int>(Phase::VR)] - p0[static_cast<int>(Phase::VR)];
  c.cor = p1[static_cast<int>(Phase::COR)] - p0[static_cast<int>(Phase::COR)];
  c.ip = p1[static_cast<int>(Phase::IP)] - p0[static_cast<int>(Phase::IP)];
  c.created = events(true) - c0, c.removed = events(false) - r0;
  return c;
}

int runVres(const Options& o) {
  const int threads = *std::max_element(o.threads.begin(), o.threads.end());
  std::cout
      << "# vrsph-bench --vres\n\nperiodicbox3d-vres (Taylor-Green extruded in y, a central box of 0.48 of "
         "the period refined by 2) against periodicbox3d of the same particle count, "
      << threads << " threads, load average at start " << loadAverage()
      << ". Shares from the driver's phase clock. The cell sort a coupler needs at the step's end is in VR; "
         "the IP that follows then skips it, so compare VR + IP with the uniform run's IP.\n\n"
      << "| case | particles (per subdomain) | steps | s/step | particle-steps/s | VR share | of it: "
         "sampling, "
         "creation, buffer fill | IP share | COR share (incl. transitions) | created, removed per step | cpu "
         "share |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (double size : o.sizes) {
    const VresCost v = measureVresCost(periodicVresCase(size), threads, o.target);
    const VresCost u = measureVresCost(makeCase(kCases[1], double(v.particles)), threads, o.target);
    for (const VresCost* c : {&v, &u}) {
      const double step = c->t.perStep();
      std::cout << "| " << c->name << " | " << c->particles << " (" << c->perSubdomain << ") | " << c->t.steps
                << " | " << fmtStep(step) << " | " << fmtSci(double(c->particles) / step) << " | "
                << fmtFix(100 * c->vr / c->t.seconds, 1) << "% | "
                << fmtFix(100 * c->vrParts.sample / c->t.seconds, 1) << "%, "
                << fmtFix(100 * c->vrParts.spawn / c->t.seconds, 1) << "%, "
                << fmtFix(100 * c->vrParts.fill / c->t.seconds, 1) << "% | "
                << fmtFix(100 * c->ip / c->t.seconds, 1) << "% | " << fmtFix(100 * c->cor / c->t.seconds, 1)
                << "% | " << fmtFix(double(c->created) / c->t.steps, 1) << ", "
                << fmtFix(double(c->removed) / c->t.steps, 1) << " | "
                << fmtFix(c->t.cpuSeconds / (threads * c->t.seconds), 2) << " |" << std::endl;
    }
  }
  return 0;
}

int run(const Options& o) {
  if (o.vres) return runVres(o);
  const std::string loadStart = loadAverage();
  std::cout << "# vrsph-bench" << (o.quick ? " (quick)" : "") << "\n\n"
            << "OpenMP max threads " << omp_get_max_threads() << ", threads measured";
  for (int t : o.threads) std::cout << " " << t;
  std::cout << "; target " << o.target << " s per measurement; load average at start " << loadStart << "\n\n";
  printHeader();
  nlohmann::json rows = nlohmann::json::array();
  const auto tAll = Clock::now();
  for (const CaseInfo& ci : kCases) {
    if (!o.cases.empty() && std::find(o.cases.begin(), o.cases.end(), ci.name) == o.cases.end()) continue;
    for (double size : o.sizes) {
      Bench b;
      Row base;
      base.name = ci.name;
      base.dim = ci.dim;
      try {
        b.def = makeCase(ci, size);
        setUp(b, maxThreads(o));
      } catch (const std::exception& e) {
        base.error = e.what();
        base.threads = 0;
        printRow(base);
        rows.push_back(rowJson(base));
        continue;
      }
      for (int th : o.threads) {
        Row r = base;
        r.particles = b.particles, r.bound = b.bound, r.fluid = b.fluid;
        r.threads = th;
        r.pairsPerStep = b.pairsPerStep, r.fluidPairsPerStep = b.fluidPairsPerStep;
        r.setupSeconds = b.setupSeconds;
        try {
          r.t = timeSteps(b.solver, th, o.target, 2, 100000);
          for (int k = 0; k < o.retries && r.cpuShare() < kMinShare; ++k) {
            Row again = r;
            again.t = timeSteps(b.solver, th, o.target, 2, 100000);
            ++r.attempts;
            if (again.t.perStep() < r.t.perStep()) r.t = again.t;
          }
        } catch (const std::exception& e) {
          r.error = e.what();
        }
        printRow(r);
        rows.push_back(rowJson(r));
        if (!r.error.empty()) break;
      }
    }
  }
  nlohmann::json demo;
  if (o.featureDemo) {
    try {
      demo = featureDemo(o);
    } catch (const std::exception& e) {
      std::cout << "feature demo failed: " << e.what() << "\n";
    }
  }
  const double total = seconds(tAll, Clock::now());
  const std::string loadEnd = loadAverage();
  std::cout << "\nTotal " << fmtFix(total, 1) << " s; load average at end " << loadEnd << "\n";
  if (!o.json.empty()) {
    nlohmann::json j = {{"quick", o.quick},
                        {"target_seconds", o.target},
                        {"threads", o.threads},
                        {"load_average_start", loadStart},
                        {"load_average_end", loadEnd},
                        {"total_seconds", total},
                        {"rows", rows},
                        {"feature_demo", demo}};
    std::ofstream out(o.json);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << "vrsph-bench: cannot write " << o.json << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace vrsph

int main(int argc, char** argv) {
  try {
    return vrsph::run(vrsph::parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "vrsph-bench: " << e.what() << "\n";
    return 1;
  }
}
