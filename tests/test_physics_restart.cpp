// A run stopped at T1 and restarted from its checkpoint to T2 ends bit for bit where a run
// straight to T2 ends (same particles in the same order, same time and step count); so does a run
// stopped by its wall limit, and one killed (SIGKILL) again and again and restarted each time;
// Ctrl-C (SIGINT) stops a run with a checkpoint and run.json.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>

#include "ChildProcess.h"
#include "SimHarness.h"
#include "app/Checkpoint.h"
#include "app/RunCommand.h"

using namespace vrsph;

namespace {

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

RunOptions options(const std::string& out, double tmax) {
  RunOptions o;
  o.caseFile = test::sourcePath("examples/dambreak2d/dambreak2d.xml");
  o.outDir = out;
  o.timeMax = tmax;
  o.quiet = true;
  o.gpu = test::testOnGpu();
  return o;
}

void expectSameState(const CheckpointData& a, const CheckpointData& b) {
  EXPECT_EQ(a.driver.globalSteps, b.driver.globalSteps);
  EXPECT_EQ(std::memcmp(&a.driver.time, &b.driver.time, sizeof(double)), 0);
  ASSERT_EQ(a.subdomains.size(), b.subdomains.size());
  for (std::size_t k = 0; k < a.subdomains.size(); ++k) {
    const SnapshotData& pa = a.subdomains[k].particles;
    const SnapshotData& pb = b.subdomains[k].particles;
    EXPECT_TRUE(sameBytes(pa.pos, pb.pos)) << "subdomain " << k;
    EXPECT_TRUE(sameBytes(pa.vel, pb.vel)) << "subdomain " << k;
    EXPECT_TRUE(sameBytes(pa.rho, pb.rho)) << "subdomain " << k;
    EXPECT_TRUE(sameBytes(pa.id, pb.id)) << "subdomain " << k;
    EXPECT_TRUE(sameBytes(a.subdomains[k].zone, b.subdomains[k].zone)) << "subdomain " << k;
  }
  EXPECT_TRUE(sameBytes(a.coupler, b.coupler));
}

nlohmann::json summaryOf(const std::string& out) {
  std::ifstream in(out + "/run.json");
  return nlohmann::json::parse(in);
}

std::filesystem::path scratch(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("vrsph_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace

TEST(Restart, BitIdenticalToUninterruptedRun) {
  const auto tmp = std::filesystem::temp_directory_path() / ("vrsph_restart_" + std::to_string(::getpid()));
  std::filesystem::remove_all(tmp);
  const std::string straight = (tmp / "straight").string(), split = (tmp / "split").string();
  const double t1 = 0.04, t2 = 0.08;

  ASSERT_EQ(runCommand(options(straight, t2)), 0);
  ASSERT_EQ(runCommand(options(split, t1)), 0);
  const CheckpointData mid = readCheckpoint(split + "/checkpoint.vrc");
  RunOptions again = options(split, t2);
  again.restartDir = split;
  ASSERT_EQ(runCommand(again), 0);

  const CheckpointData a = readCheckpoint(straight + "/checkpoint.vrc");
  const CheckpointData b = readCheckpoint(split + "/checkpoint.vrc");
  EXPECT_GT(mid.driver.globalSteps, 0);
  EXPECT_LT(mid.driver.globalSteps, a.driver.globalSteps);  // the split really stopped half way
  expectSameState(a, b);
  // The restarted run continued the frame numbering and the ParaView collection.
  EXPECT_EQ(a.nextFrame, b.nextFrame);
  // run.json's throughput counts only the steps this run did, not those before the checkpoint.
  const auto summary = summaryOf(split);
  const double stepsHere =
      summary["steps"]["global"].get<double>() - summary["restarted_from_step"].get<double>();
  EXPECT_EQ(summary["restarted_from_step"].get<std::int64_t>(), mid.driver.globalSteps);
  EXPECT_EQ(summary["throughput"]["particle_steps"].get<double>(),
            summary["particles"]["final_total"].get<double>() * stepsHere);  // no inflow or outflow here
  EXPECT_NEAR(summary["throughput"]["particle_steps_per_second"].get<double>() *
                  summary["wall_seconds"]["total"].get<double>(),
              summary["particles"]["final_total"].get<double>() * stepsHere,
              1e-9 * summary["particles"]["final_total"].get<double>() * stepsHere);
  std::filesystem::remove_all(tmp);
}

// Variable resolution (either backend): buffers, interface masses and the coupler's counters come back from
// the checkpoint, so a restarted run with particles created and removed at the interfaces ends
// where the uninterrupted one does.
void variableResolutionRestart(const char* name, bool lts, bool midStepRefill = false) {
  const auto tmp = scratch(name);
  const std::string straight = (tmp / "straight").string(), split = (tmp / "split").string();
  const auto vres = [lts, midStepRefill](const std::string& out, double tmax) {
    RunOptions o = options(out, tmax);
    o.caseFile = test::sourcePath("examples/vres2d/vres_periodic2d.xml");
    o.lts = lts;
    if (midStepRefill) o.midStepRefill = true;
    return o;
  };
  ASSERT_EQ(runCommand(vres(straight, 0.1)), 0);
  ASSERT_EQ(runCommand(vres(split, 0.05)), 0);
  RunOptions again = vres(split, 0.1);
  again.restartDir = split;
  ASSERT_EQ(runCommand(again), 0);
  const CheckpointData a = readCheckpoint(straight + "/checkpoint.vrc");
  const CheckpointData b = readCheckpoint(split + "/checkpoint.vrc");
  ASSERT_EQ(a.subdomains.size(), 2u);
  ASSERT_FALSE(a.coupler.empty());
  expectSameState(a, b);
  EXPECT_EQ(a.driver.levelMax, b.driver.levelMax);
  EXPECT_EQ(a.driver.levelSum, b.driver.levelSum);
  // With LTS the root (coarse) subdomain steps at level 1 throughout: half the box's local steps.
  EXPECT_EQ(a.driver.levelMax, (std::vector<int>{lts ? 1 : 0, 0}));
  if (lts) {
    EXPECT_EQ(2 * a.driver.localSteps[0], a.driver.localSteps[1]);
  }
  EXPECT_EQ(summaryOf(split)["vres"]["midstep_refill"], midStepRefill);
  // The restarted run's mass drift is over the whole run: its start mass comes from the checkpoint.
  EXPECT_EQ(summaryOf(split)["fluid_mass"]["start"], summaryOf(straight)["fluid_mass"]["start"]);
  EXPECT_EQ(summaryOf(split)["fluid_mass"]["end"], summaryOf(straight)["fluid_mass"]["end"]);
  std::filesystem::remove_all(tmp);
}

TEST(Restart, VariableResolutionBitIdentical) {
  variableResolutionRestart("restart_vres", false);
}

// The same with local time stepping: checkpoints are at global step ends, where every level is
// synchronised, and the levels come from the stability data the checkpoint keeps.
TEST(Restart, VariableResolutionWithLocalTimeSteppingBitIdentical) {
  variableResolutionRestart("restart_vres_lts", true);
}

// And with the buffers refilled at every half step (VResMidStepRefill): every buffer is refilled
// at a global step end, so the checkpoint needs nothing more.
TEST(Restart, VariableResolutionWithMidStepRefillBitIdentical) {
  variableResolutionRestart("restart_vres_midstep", true, true);
}

// --lts on with the Verlet integrator is a case error (exit code 2) that names the file, before
// anything is written.
TEST(RunCommandLts, VerletWithLocalTimeSteppingIsACaseError) {
  const auto tmp = scratch("lts_verlet");
  std::filesystem::create_directories(tmp);
  std::ifstream in(test::sourcePath("examples/dambreak2d/dambreak2d.xml"));
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = R"(key="StepAlgorithm" value="2")";
  ASSERT_NE(xml.find(key), std::string::npos);
  xml.replace(xml.find(key), key.size(), R"(key="StepAlgorithm" value="1")");
  const std::string file = (tmp / "verlet.xml").string();
  std::ofstream(file) << xml;
  RunOptions o = options((tmp / "out").string(), 0.01);
  o.caseFile = file;
  o.lts = true;
  EXPECT_EQ(runCommand(o), 2);
  std::ifstream log(tmp / "out" / "run.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(file + ": local time stepping needs the symplectic integrator"), std::string::npos)
      << text;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out" / "checkpoint.vrc"));
  o.lts = false;
  EXPECT_EQ(runCommand(o), 0);
  std::filesystem::remove_all(tmp);
}

TEST(Restart, WallLimitStopsWithACheckpointThatContinuesBitIdentically) {
  const auto tmp = scratch("wall_limit");
  const std::string straight = (tmp / "straight").string(), split = (tmp / "split").string();
  const double t2 = 0.03;
  ASSERT_EQ(runCommand(options(straight, t2)), 0);
  RunOptions limited = options(split, t2);
  limited.wallLimit = 1e-6;  // passed by the first step: the run stops after it
  ASSERT_EQ(runCommand(limited), 5);
  const auto summary = summaryOf(split);
  EXPECT_EQ(summary["status"], "stopped");
  EXPECT_NE(summary["diagnosis"].get<std::string>().find("wall limit"), std::string::npos);
  const CheckpointData mid = readCheckpoint(split + "/checkpoint.vrc");
  EXPECT_EQ(mid.driver.globalSteps, 1);
  RunOptions again = options(split, t2);
  again.restartDir = split;
  ASSERT_EQ(runCommand(again), 0);
  EXPECT_EQ(summaryOf(split)["status"], "done");
  expectSameState(readCheckpoint(straight + "/checkpoint.vrc"), readCheckpoint(split + "/checkpoint.vrc"));
  std::filesystem::remove_all(tmp);
}

TEST(Restart, SigintStopsAfterTheStepWithACheckpoint) {
  const auto tmp = scratch("sigint");
  const std::string out = (tmp / "run").string();
  const double tmax = 5;  // minutes of work: the signal comes long before the end
  // Raise SIGINT once the run has put its handler in place (never against the default action,
  // which would end the test binary). It gives up once the run has returned, e.g. when it failed
  // before setting the handler.
  std::atomic<bool> returned{false};
  std::thread sender([&returned] {
    for (int i = 0; i < 60000 && !returned; ++i) {
      struct sigaction now {};
      sigaction(SIGINT, nullptr, &now);
      if (now.sa_handler != SIG_DFL && now.sa_handler != SIG_IGN) {
        raise(SIGINT);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const int rc = runCommand(options(out, tmax));
  returned = true;
  sender.join();
  ASSERT_EQ(rc, 128 + SIGINT);
  const auto summary = summaryOf(out);
  EXPECT_EQ(summary["status"], "stopped");
  EXPECT_NE(summary["diagnosis"].get<std::string>().find("SIGINT"), std::string::npos);
  const CheckpointData ck = readCheckpoint(out + "/checkpoint.vrc");
  EXPECT_GT(ck.driver.globalSteps, 0);
  EXPECT_LT(ck.driver.time, tmax);
  // The handler is gone again: SIGINT has its default action after the run.
  struct sigaction after {};
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(after.sa_handler, SIG_DFL);
  std::filesystem::remove_all(tmp);
}

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// SIGKILL at seeded moments (the checkpoint, a frame or a CSV may be half written), then --restart
// from the latest checkpoint each time (a fresh start if none was written yet), until the run is
// done: it ends bit for bit where the uninterrupted run ends, with the same frames, collection and
// series. Variable resolution with local time stepping, so that the coupler's state and the levels
// come back too.
TEST(Restart, SigkillAtRandomMomentsThenRestartIsBitIdentical) {
  const std::string vrsph = test::vrsphBinary();
  if (vrsph.empty()) GTEST_SKIP() << "the vrsph program is not at " << VRSPH_BINARY;
  const auto tmp = scratch("sigkill");
  std::filesystem::create_directories(tmp);
  const std::string straight = (tmp / "straight").string(), killed = (tmp / "killed").string();
  const std::string err = (tmp / "stderr.txt").string();
  const auto args = [](const std::string& out, bool restart) {
    std::vector<std::string> a{"run",       test::sourcePath("examples/vres2d/vres_periodic2d.xml"),
                               "-o",        out,
                               "--timemax", "0.2",
                               "--lts",     "on",
                               "-q",        "--checkpoint-every",
                               "0.1"};
    if (restart) a.insert(a.end(), {"--restart", out});
    if (test::testOnGpu()) a.push_back("--gpu");
    return a;
  };
  {
    test::ChildProcess run(vrsph, args(straight, false), err);
    ASSERT_EQ(run.wait(120), 0) << fileBytes(err);
  }
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> delay(0.15, 0.8);  // wall seconds; the run takes about 4
  int kills = 0, exitCode = -1;
  for (int attempt = 0; attempt < 12 && exitCode != 0; ++attempt) {
    const bool restart = std::filesystem::exists(killed + "/checkpoint.vrc");
    test::ChildProcess run(vrsph, args(killed, restart), err);
    if (attempt < 5) {
      const double wait = delay(rng);
      exitCode = run.wait(wait);
      if (exitCode == -1) {
        ++kills;  // wait() killed it with SIGKILL
        continue;
      }
    } else {
      exitCode = run.wait(120);
    }
    ASSERT_EQ(exitCode, 0) << fileBytes(err);
  }
  ASSERT_EQ(exitCode, 0);
  EXPECT_GE(kills, 3) << "the run ended before most kills: make it longer";
  const CheckpointData a = readCheckpoint(straight + "/checkpoint.vrc");
  const CheckpointData b = readCheckpoint(killed + "/checkpoint.vrc");
  expectSameState(a, b);
  EXPECT_EQ(a.driver.levelSum, b.driver.levelSum);
  EXPECT_EQ(a.nextFrame, b.nextFrame);
  for (const char* f : {"diagnostics.csv", "interfaces.csv", "parts.pvd"})
    EXPECT_EQ(fileBytes(straight + "/" + f), fileBytes(killed + "/" + f)) << f;
  int frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(straight + "/particles")) {
    EXPECT_EQ(fileBytes(e.path()), fileBytes(killed + "/particles/" + e.path().filename().string()))
        << e.path().filename();
    ++frames;
  }
  EXPECT_GT(frames, 4);
  std::filesystem::remove_all(tmp);
}
