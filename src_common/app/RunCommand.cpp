#include "app/RunCommand.h"

#include <omp.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "app/Checkpoint.h"
#include "app/ForceOutput.h"
#include "app/FrameOutput.h"
#include "app/InterfaceOutput.h"
#include "app/Log.h"
#include "app/ProbeOutput.h"
#include "app/RunSummary.h"
#include "app/SolverSetup.h"
#include "app/StopRequest.h"
#include "case/CaseError.h"
#include "case/LatticeJitter.h"
#include "case/ParticleGenerator.h"
#include "case/XmlCaseReader.h"
#include "core/InstabilityError.h"
#include "io/AtomicFile.h"

namespace vrsph {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kExcludedDetails = 200;  // excluded particles listed one by one in run.json

std::string formatDuration(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

/// Everything the run loop keeps besides the solver.
struct RunContext {
  explicit RunContext(const RunOptions& o) : opt(o) {}
  const RunOptions& opt;
  Clock::time_point start = Clock::now();  // the wall limit counts from here (generation included)
  CaseDef c;
  GeneratedCase g;
  Solver solver;
  Log log;
  RunReport report;
  std::vector<Subdomain*> sds;
  const InterfaceOutput* interfaces = nullptr;  // variable resolution only

  std::vector<std::size_t> counts() const {
    std::vector<std::size_t> n;
    for (Subdomain* s : sds) n.push_back(s->particleCount());
    return n;
  }
  /// Fluid mass of every subdomain, buffers excluded (each particle is in one fluid region or buffer).
  double fluidMass() const {
    double m = 0;
    for (Subdomain* s : sds) {
      const SnapshotData d = s->snapshot(0, 0);
      std::size_t n = 0;
      for (std::uint8_t t : d.type) n += t == static_cast<std::uint8_t>(ParticleType::Fluid);
      m += static_cast<double>(n) * s->params().massFluid;
    }
    return m;
  }
  void writeSummary() {
    if (interfaces) {
      report.interfaces = interfaces->summary();
      report.fluidMassEnd = fluidMass();
    }
    report.openCreated = report.openRemoved = 0;
    for (Subdomain* s : sds) report.openCreated += s->openCreated(), report.openRemoved += s->openRemoved();
    writeTextAtomically(opt.outDir + "/run.json",
                        runSummaryJson(c, g, solver.driver->state(), counts(), report).dump(2) + "\n");
  }
  void checkpoint(int nextFrame) {
    CheckpointData ck;
    ck.caseHash = hashFile(c.file);
    ck.driver = solver.driver->state();
    ck.nextFrame = nextFrame;
    ck.excludedTotal = report.excludedTotal;
    ck.excludedFirst = report.excludedFirst;
    for (Subdomain* s : sds) ck.subdomains.push_back(s->saveState());
    if (solver.coupler) ck.coupler = solver.coupler->saveState();
    ck.fluidMassStart = report.fluidMassStart;
    writeCheckpoint(opt.outDir + "/checkpoint.vrc", ck);
  }
  void collectExcluded() {
    for (Subdomain* s : sds) {
      for (ExcludedParticle& e : s->takeExcluded()) {
        ++report.excludedTotal;
        ++report.excludedByReason[e.reason];
        if (report.excludedFirst.size() < kExcludedDetails) report.excludedFirst.push_back(e);
        if (report.excludedTotal <= 10) {
          std::ostringstream m;
          m << "excluded particle id " << e.id << " (" << e.reason << ") at t=" << e.time << " pos ("
            << e.pos.x << "," << e.pos.y << "," << e.pos.z << ") rhop " << e.rho;
          log.info(m.str());
        }
      }
    }
  }
};

void restore(RunContext& rc, FrameOutput& frames) {
  const std::string path = rc.opt.restartDir + "/checkpoint.vrc";
  if (!std::filesystem::exists(path)) throw std::runtime_error("no checkpoint to restart from: " + path);
  CheckpointData ck = readCheckpoint(path);
  if (ck.caseHash != hashFile(rc.c.file))
    rc.log.warn(
        "the case file changed since the checkpoint was written; continuing with the checkpoint's particles");
  if (ck.subdomains.size() != rc.sds.size())
    throw std::runtime_error(path + ": checkpoint has " + std::to_string(ck.subdomains.size()) +
                             " subdomains, the case has " + std::to_string(rc.sds.size()));
  for (std::size_t i = 0; i < rc.sds.size(); ++i) rc.sds[i]->loadState(ck.subdomains[i]);
  if (rc.solver.coupler) rc.solver.coupler->loadState(ck.coupler);
  rc.solver.driver->setState(ck.driver);
  frames.setNextIndex(ck.nextFrame);
  frames.resumeCollection(ck.driver.time);
  rc.report.excludedTotal = ck.excludedTotal;
  rc.report.excludedFirst = ck.excludedFirst;
  for (const ExcludedParticle& e : ck.excludedFirst) ++rc.report.excludedByReason[e.reason];
  rc.report.restartedFromStep = ck.driver.globalSteps;
  rc.report.fluidMassStart = ck.fluidMassStart;
  rc.log.info("restarted from " + path + " at t=" + std::to_string(ck.driver.time) + " (global step " +
              std::to_string(ck.driver.globalSteps) + ")");
}

void logCase(RunContext& rc) {
  const SimParams& p = rc.g.root().params;
  std::ostringstream m;
  m << "case " << rc.c.name << ": " << rc.c.dim << "D, dp " << rc.c.dp << ", h " << p.h << ", particles "
    << rc.g.particleCount() << " (" << rc.g.boundCount() << " bound, " << rc.g.fluidCount() << " fluid), c0 "
    << p.c0 << ", B " << p.B << ", TimeMax " << rc.c.params.timeMax << ", threads " << omp_get_max_threads()
    << ", backend " << (rc.opt.gpu ? "GPU (CUDA)" : "CPU");
  rc.log.info(m.str());
  for (const std::string& w : rc.report.warnings) rc.log.warn(w);
}

std::size_t fluidNow(const std::vector<Subdomain*>& sds) {
  std::size_t n = 0;
  for (Subdomain* s : sds) n += s->fluidCount();
  return n;
}

/// A blow-up shows as fluid leaving in bulk: stop when the excluded fraction passes PartsOutMax
/// (DualSPHysics' key, default 1), or when one global step loses more than 5% of the fluid.
void checkExclusions(const RunContext& rc, std::size_t fluid0, std::uint64_t thisStep,
                     std::size_t fluidLeft) {
  const double limit = rc.c.params.partsOutMax * static_cast<double>(fluid0);
  if (fluidLeft == 0 || static_cast<double>(rc.report.excludedTotal) > limit)
    throw InstabilityError(std::to_string(rc.report.excludedTotal) + " of " + std::to_string(fluid0) +
                           " fluid particles excluded, more than PartsOutMax = " +
                           std::to_string(rc.c.params.partsOutMax) + " (see excluded in run.json)");
  if (thisStep > 10 && static_cast<double>(thisStep) > 0.05 * static_cast<double>(fluidLeft + thisStep))
    throw InstabilityError(std::to_string(thisStep) +
                           " fluid particles excluded in one step (more than 5% of " +
                           std::to_string(fluidLeft + thisStep) +
                           "): the run has blown up; reduce CFLnumber or DtFixed, or check the case");
}

int loop(RunContext& rc) {
  const auto wall0 = Clock::now();
  Driver& drv = *rc.solver.driver;
  FrameOutput frames(rc.opt.outDir, rc.c.params.timeOut);
  ProbeOutput probes(rc.opt.outDir, rc.c, rc.g, rc.sds);
  ForceOutput forces(rc.opt.outDir, rc.c);
  InterfaceOutput ifaces(rc.opt.outDir, dynamic_cast<const VresCoupler*>(rc.solver.coupler.get()));
  if (rc.solver.coupler) rc.interfaces = &ifaces;
  // Each local step of the subdomain holding a body gives a row (under LTS a global step holds
  // several); ForceOutput skips subdomains whose loads did not change.
  // Probes likewise: each point at the step ends of the subdomain that holds it.
  if (forces.active() || probes.active())
    drv.onLocalStep([&](int k, double t) {
      forces.record(rc.sds);
      probes.sampleSubdomainIfDue(rc.sds, k, t, drv.globalSteps());
    });
  // A global step that starts again (local time stepping's guard) takes back the rows of its
  // abandoned attempt; the first few are logged, run.json counts them all.
  drv.onRepeat([&](const StepRepeat& r) {
    forces.discard();
    probes.discard();
    if (rc.report.repeatsFirst.size() < RunReport::kRepeatsKept) rc.report.repeatsFirst.push_back(r);
    if (drv.state().repeats > 10) return;
    char line[300];
    std::snprintf(
        line, sizeof line,
        "global step %lld at t=%.6g repeated: subdomain %d (level %d) stepped dt=%.4g at t=%.6g, over "
        "%.3g x its stable step %.4g%s",
        static_cast<long long>(r.globalStep), r.time, r.subdomain, r.level, r.dtInUse, r.reachedTime,
        rc.c.lts.repeatMargin, r.dtStable, drv.state().repeats == 10 ? " (further repeats not logged)" : "");
    rc.log.info(line);
  });
  const auto timings = [&] {
    rc.report.wallSeconds = std::chrono::duration<double>(Clock::now() - wall0).count();
    rc.report.phaseSeconds = drv.phaseSeconds();
    rc.report.subdomainSeconds = drv.subdomainSeconds();
    rc.report.keepSeconds = drv.keepSeconds();
    rc.report.repeatSeconds = drv.repeatSeconds();
    rc.report.guardPeak = drv.guardPeak();
    rc.report.particleSteps = drv.particleSteps();
    rc.report.framesWritten = frames.framesWritten();
  };
  if (!rc.opt.restartDir.empty()) {
    restore(rc, frames);
    probes.resume(drv.time());
    forces.resume(drv.time());
    ifaces.resume(drv.time());
  }
  // A restart keeps the run's start mass from its checkpoint (0 there: one written before it was kept).
  if (rc.interfaces && rc.report.fluidMassStart <= 0) rc.report.fluidMassStart = rc.fluidMass();
  const auto flushSeries = [&] {
    probes.flush();
    forces.flush();
    ifaces.flush();
  };
  const double timeMax = rc.c.params.timeMax;
  const std::size_t fluid0 = rc.g.fluidCount();
  auto lastProgress = Clock::now(), lastCheckpoint = Clock::now(), stepStart = Clock::now();
  const StopRequest stopRequest;
  std::string stopReason;
  int stopCode = 0;
  double tLast = drv.time();
  std::int64_t stepLast = drv.globalSteps();
  auto output = [&]() {
    const auto t0 = Clock::now();
    frames.write(rc.sds, drv.time(), drv.globalSteps());
    ifaces.write(drv.time());
    flushSeries();
    rc.report.outputSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  try {
    probes.sampleIfDue(rc.sds, drv.time(), drv.globalSteps());
    probes.commit();
    if (frames.due(drv.time()) && drv.time() < timeMax) output();
    while (drv.time() < timeMax) {
      stepStart = Clock::now();
      const std::uint64_t excludedBefore = rc.report.excludedTotal;
      drv.advance();
      forces.commit();
      probes.commit();
      rc.collectExcluded();
      checkExclusions(rc, fluid0, rc.report.excludedTotal - excludedBefore, fluidNow(rc.sds));
      if (frames.due(drv.time())) output();
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - lastProgress).count() >= rc.opt.progressEvery) {
        const double dw = std::chrono::duration<double>(now - lastProgress).count();
        const double rate = (drv.time() - tLast) / dw;
        char line[200];
        std::snprintf(line, sizeof line, "t = %.5g / %.5g s (%.1f%%)  step %lld  %.1f steps/s  left %s",
                      drv.time(), timeMax, 100 * drv.time() / timeMax,
                      static_cast<long long>(drv.globalSteps()), (drv.globalSteps() - stepLast) / dw,
                      rate > 0 ? formatDuration((timeMax - drv.time()) / rate).c_str() : "?");
        rc.log.progress(line);
        lastProgress = now;
        tLast = drv.time();
        stepLast = drv.globalSteps();
      }
      if (std::chrono::duration<double>(now - lastCheckpoint).count() >= rc.opt.checkpointEvery) {
        flushSeries();  // the rows up to the checkpoint are on disk before a restart may need them
        rc.checkpoint(frames.nextIndex());
        lastCheckpoint = now;
      }
      if (drv.time() >= timeMax) break;  // done: a stop request now changes nothing
      if (const int sig = StopRequest::signal()) {
        stopReason = std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") + " received";
        stopCode = 128 + sig;
        break;
      }
      // Stop when one more step like the last would end past the wall limit.
      const double wall = std::chrono::duration<double>(now - rc.start).count();
      if (rc.opt.wallLimit > 0 &&
          wall + std::chrono::duration<double>(now - stepStart).count() >= rc.opt.wallLimit) {
        std::ostringstream m;
        m << "wall limit of " << rc.opt.wallLimit << " s reached";
        stopReason = m.str();
        stopCode = 5;
        break;
      }
    }
  } catch (const InstabilityError& e) {
    flushSeries();
    rc.report.status = "unstable";
    rc.report.diagnosis = std::string(e.what()) + " at t=" + std::to_string(drv.time()) + ", global step " +
                          std::to_string(drv.globalSteps());
    timings();
    rc.log.error("run stopped, unstable: " + rc.report.diagnosis);
    rc.log.error("the output written so far is kept in " + rc.opt.outDir);
    rc.writeSummary();
    return 3;
  }
  flushSeries();
  rc.checkpoint(frames.nextIndex());
  rc.report.status = stopCode ? "stopped" : "done";
  if (stopCode)
    rc.report.diagnosis = stopReason + " at t=" + std::to_string(drv.time()) + ", global step " +
                          std::to_string(drv.globalSteps()) + "; continue with --restart " + rc.opt.outDir;
  timings();
  rc.writeSummary();
  char line[200];
  std::snprintf(line, sizeof line,
                "done: t = %.6g s, %lld steps, %.2f s wall, %llu excluded; see %s/run.json", drv.time(),
                static_cast<long long>(drv.globalSteps()), rc.report.wallSeconds,
                static_cast<unsigned long long>(rc.report.excludedTotal), rc.opt.outDir.c_str());
  if (stopCode) {
    rc.log.warn("run stopped before TimeMax: " + rc.report.diagnosis);
    return stopCode;
  }
  rc.log.info(line);
  return 0;
}

}  // namespace

int runCommand(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  RunContext rc(opt);
  rc.log.setQuiet(opt.quiet);
  bool folderMade = false;  // the output folder existed and took run.log
  try {
    // An output folder that cannot be written is found before the case is generated, and named.
    std::error_code ec;
    std::filesystem::create_directories(opt.outDir, ec);
    if (ec) throw std::runtime_error(opt.outDir + ": cannot create the output folder: " + ec.message());
    if (!rc.log.open(opt.outDir + "/run.log", !opt.restartDir.empty()))
      throw std::runtime_error(opt.outDir +
                               ": cannot write in the output folder (run.log: " + std::strerror(errno) + ")");
    folderMade = true;
    // A run killed mid-write (SIGKILL, power loss) leaves its temporaries; the files they were
    // to replace are whole (io/AtomicFile.h).
    std::size_t stale = 0;
    for (const std::string& d : {opt.outDir, opt.outDir + "/particles", opt.restartDir})
      if (!d.empty()) stale += removeStaleTemps(d);
    if (stale > 0)
      rc.log.info("removed " + std::to_string(stale) + " temporary file(s) left by an interrupted run");
    rc.c = readCaseXml(opt.caseFile);
    if (opt.timeMax) rc.c.params.timeMax = *opt.timeMax;
    if (opt.lts) rc.c.lts.active = *opt.lts;
    if (opt.midStepRefill) rc.c.vres.midStepRefill = *opt.midStepRefill;
    if (rc.c.lts.active && rc.c.params.stepAlgorithm == StepAlgorithm::Verlet)
      throw CaseError(rc.c.lts.loc.file.empty() ? SourceLoc{rc.c.file, 0, ""} : rc.c.lts.loc,
                      "local time stepping needs the symplectic integrator (StepAlgorithm 2); this case uses "
                      "Verlet (StepAlgorithm 1)");
    rc.g = generateCase(rc.c);
    if (opt.jitter > 0 && opt.restartDir.empty()) {
      jitterFluid(rc.g, opt.jitter, opt.jitterSeed);
      rc.report.jitter = opt.jitter;
      rc.report.jitterSeed = opt.jitterSeed;
      rc.log.info("fluid lattice jittered by up to " + std::to_string(opt.jitter) + " dp per axis (seed " +
                  std::to_string(opt.jitterSeed) + ")");
    }
    for (const auto* list : {&rc.c.warnings, &rc.g.warnings})
      for (const std::string& w : *list)
        if (std::find(rc.report.warnings.begin(), rc.report.warnings.end(), w) == rc.report.warnings.end())
          rc.report.warnings.push_back(w);
    logCase(rc);
    rc.solver = makeSolver(rc.c, rc.g, opt.gpu);
    rc.solver.driver->setSynchronousTiming(opt.syncTiming);
    if (opt.gpu) rc.log.info("GPU backend: " + gpuBackendStatus());
    for (auto& s : rc.solver.subdomains) rc.sds.push_back(s.get());
    return loop(rc);
  } catch (const CaseError& e) {
    for (const std::string& w : e.warnings()) rc.log.warn(w);  // the reader's, when it refused the case
    rc.log.error(e.what());
    return 2;
  } catch (const std::exception& e) {
    // A folder removed during the run fails the next write with "No such file or directory" for
    // a file in it; say why.
    std::error_code ec;
    const bool gone = folderMade && !std::filesystem::is_directory(opt.outDir, ec);
    rc.log.error(std::string(e.what()) + (gone ? " (the output folder " + opt.outDir + " is gone)" : ""));
    return 4;
  }
}

}  // namespace vrsph
