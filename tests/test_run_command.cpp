// The run command's contract with the user: a bad case fails with exit code 2 and a message that
// names file and line; an unstable run stops with exit code 3, a diagnosis in run.json, and keeps
// the frames it had written; faults of the files (a corrupt checkpoint, a full disk, a read-only
// or vanished output folder) end with exit code 4 and one line that names the file, and leave
// what was written before readable.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ChildProcess.h"
#include "SimHarness.h"
#include "TmpfsMount.h"
#include "app/Checkpoint.h"
#include "app/RunCommand.h"
#include "io/PvdCollection.h"
#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"

using namespace vrsph;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("vrsph_run_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The dam-break example with one line replaced.
std::string variant(const std::filesystem::path& dir, const std::string& from, const std::string& to) {
  std::string xml = readFile(test::sourcePath("examples/dambreak2d/dambreak2d.xml"));
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos);
  xml.replace(at, from.size(), to);
  const std::string path = (dir / "case.xml").string();
  std::ofstream(path) << xml;
  return path;
}

/// stderr's lines but the case's warnings (the dam break's ignored setshapemode).
std::vector<std::string> errorLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("warning: ", 0) != 0) lines.push_back(line);
  return lines;
}

/// The dam break with a force body, so that forces.csv (an appending CsvLog) is written too.
std::string caseWithForces(const std::filesystem::path& dir) {
  return variant(
      dir, "<parameters>",
      "<special><forces><body mkbound=\"0\" refvelocity=\"2\" refarea=\"0.5\" /></forces></special>"
      "<parameters>");
}

std::vector<std::string> runArgs(const std::string& caseFile, const std::string& out, double tmax,
                                 bool restart) {
  // One thread: the 2-core CI machine runs two tests at once.
  std::vector<std::string> a{"run", caseFile,    "-o", out, "--timemax", std::to_string(tmax),
                             "-q",  "--threads", "1"};
  if (restart) a.insert(a.end(), {"--restart", out});
  return a;
}

/// Runs the vrsph program to its end (at most a minute): its exit code.
int runVrsph(const std::vector<std::string>& args, const std::string& errFile, long fileSizeLimit = 0) {
  test::ChildProcess p(test::vrsphBinary(), args, errFile, fileSizeLimit);
  return p.wait(60);
}

/// What a fault must leave of a run's output: every frame whole (a .vtp ends with its closing
/// tag, a .vrs loads), parts.pvd (with VTK) and run.json readable, the collection naming existing
/// frames, the CSV files in whole rows, the checkpoint loadable, no temporaries.
void expectOutputReadable(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << e.path();
    if (e.path().extension() == ".vtp") {
      const std::string text = readFile(e.path().string());
      EXPECT_GT(text.size(), 100u) << e.path();
      EXPECT_EQ(text.substr(text.size() - std::min<std::size_t>(text.size(), 11)), "</VTKFile>\n")
          << e.path();
    }
    if (e.path().extension() == ".vrs") {
      EXPECT_NO_THROW(readSnapshot(e.path().string())) << e.path();
    }
    if (e.path().extension() == ".csv") {
      const std::string text = readFile(e.path().string());
      EXPECT_TRUE(text.empty() || text.back() == '\n') << "cut row in " << e.path();
    }
  }
  if (vtkAvailable()) {
    const PvdCollection pvd = PvdCollection::read((out / "parts.pvd").string());
    EXPECT_FALSE(pvd.entries().empty());
    for (const auto& e : pvd.entries()) EXPECT_TRUE(fs::exists(out / e.file)) << e.file;
  }
  EXPECT_NO_THROW(nlohmann::json::parse(readFile((out / "run.json").string())));
  EXPECT_NO_THROW(readCheckpoint((out / "checkpoint.vrc").string()));
}

/// Leaves about `bytes` free on the filesystem of dir (a file fills the rest).
void fillDisk(const std::filesystem::path& dir, std::uint64_t bytes) {
  struct statvfs st {};
  ASSERT_EQ(statvfs(dir.c_str(), &st), 0);
  const std::uint64_t avail = std::uint64_t(st.f_bavail) * st.f_frsize;
  ASSERT_GT(avail, bytes);
  std::ofstream f(dir / "filler", std::ios::binary);
  const std::string block(4096, 'x');
  for (std::uint64_t n = 0; n + bytes < avail; n += block.size()) f.write(block.data(), block.size());
}

}  // namespace

// gencase.json counts each subdomain's particles by role, what the interfaces cost. The periodic
// square at dp 0.02 with its box snapped to 0.29 .. 0.71 (21 x 21 root cells): the root keeps
// 50^2 - 21^2 = 2059 in its region, 3 buffer rows and 4 margin rows in the hole (21^2 - 15^2 = 216,
// 15^2 - 7^2 = 176); the box at dp 0.01, 42 x 42 inside, 3 buffer and 4 margin rows outside
// (48^2 - 42^2 = 540, 56^2 - 48^2 = 832).
TEST(RunCommand, GencaseCountsTheBufferAndMarginParticles) {
  const auto dir = scratch("gencase_roles");
  testing::internal::CaptureStdout();
  ASSERT_EQ(
      gencaseCommand(std::string(VRSPH_SOURCE_DIR) + "/examples/vres2d/vres_periodic2d.xml", dir.string()),
      0);
  testing::internal::GetCapturedStdout();
  std::ifstream f(dir / "gencase.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  ASSERT_EQ(j["subdomains"].size(), 2u);
  const nlohmann::json& root = j["subdomains"][0]["vres_roles"];
  const nlohmann::json& box = j["subdomains"][1]["vres_roles"];
  EXPECT_EQ(root["fluid"], 2059);
  EXPECT_EQ(root["buffer"], 216);
  EXPECT_EQ(root["margin"], 176);
  EXPECT_EQ(box["fluid"], 1764);
  EXPECT_EQ(box["buffer"], 540);
  EXPECT_EQ(box["margin"], 832);
  std::filesystem::remove_all(dir);
}

TEST(RunCommand, BadCaseExitsWithTwoAndWritesNoFrames) {
  const auto dir = scratch("bad");
  RunOptions o;
  o.caseFile = variant(dir, "<drawbox>", "<drawbx>");
  o.outDir = (dir / "out").string();
  o.quiet = true;
  testing::internal::CaptureStderr();
  EXPECT_EQ(runCommand(o), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("case.xml:"), std::string::npos) << err;
  EXPECT_NE(err.find("drawbx"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "particles"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "checkpoint.vrc"));
  std::filesystem::remove_all(dir);
}

TEST(RunCommand, UnstableRunStopsWithDiagnosisAndKeepsOutput) {
  const auto dir = scratch("unstable");
  RunOptions o;
  // A fixed step 40 times the stable one (h / c0 ~ 4e-4 s): the column explodes within steps.
  o.caseFile = variant(dir, "<parameter key=\"CFLnumber\" value=\"0.2\" />",
                       "<parameter key=\"DtFixed\" value=\"0.004\" />");
  o.outDir = (dir / "out").string();
  o.timeMax = 0.5;
  o.quiet = true;
  testing::internal::CaptureStderr();
  EXPECT_EQ(runCommand(o), 3);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("unstable"), std::string::npos) << err;
  const auto summary = nlohmann::json::parse(readFile(o.outDir + "/run.json"));
  EXPECT_EQ(summary["status"], "unstable");
  EXPECT_FALSE(summary["diagnosis"].get<std::string>().empty());
  // The frame at t = 0 was written before the run went wrong and is still there.
  EXPECT_TRUE(std::filesystem::exists(o.outDir + "/diagnostics.csv"));
  EXPECT_GE(summary["frames_written"].get<int>(), 1);
  std::filesystem::remove_all(dir);
}

// A case with a <forces> body writes forces.csv: the documented header, one row per step, and
// Cd/Cl as 2 F / (rho U^2 A) of the declared references; a restart continues the file.
TEST(RunCommand, WritesForcesCsvAndResumesIt) {
  const auto dir = scratch("forces");
  RunOptions o;
  o.caseFile =
      variant(dir, "<parameters>",
              "<special><forces><body mkbound=\"0\" refvelocity=\"2\" refarea=\"0.5\" refdensity=\"1000\" "
              "dragaxis=\"x\" liftaxis=\"z\" /></forces></special><parameters>");
  o.outDir = (dir / "out").string();
  o.quiet = true;
  o.timeMax = 0.01;
  ASSERT_EQ(runCommand(o), 0);
  std::istringstream in(readFile((dir / "out" / "forces.csv").string()));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,body,fx,fy,fz,mx,my,mz,cd,cl");
  int rows = 0;
  double lastTime = -1;
  while (std::getline(in, line)) {
    double v[10];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3],
                          &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]),
              10)
        << line;
    EXPECT_GT(v[0], lastTime);
    lastTime = v[0];
    EXPECT_EQ(v[1], 0);
    const double q = 0.5 * 1000 * 2 * 2 * 0.5;
    EXPECT_NEAR(v[8], v[2] / q, 1e-6 * std::max(1.0, std::abs(v[2] / q)));
    EXPECT_NEAR(v[9], v[4] / q, 1e-6 * std::max(1.0, std::abs(v[4] / q)));
    ++rows;
  }
  const auto summary = nlohmann::json::parse(readFile((dir / "out" / "run.json").string()));
  EXPECT_EQ(rows, summary["steps"]["global"].get<int>());
  EXPECT_GT(rows, 5);
  EXPECT_GT(lastTime, 0.0);

  RunOptions r = o;
  r.restartDir = o.outDir;
  r.timeMax = 0.02;
  ASSERT_EQ(runCommand(r), 0);
  std::istringstream in2(readFile((dir / "out" / "forces.csv").string()));
  std::getline(in2, line);
  int rows2 = 0;
  double t = -1;
  while (std::getline(in2, line)) {
    const double ti = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(ti, t) << "times must increase across the restart";
    t = ti;
    ++rows2;
  }
  EXPECT_GT(rows2, rows);
}

// A checkpoint with bytes overwritten inside a position array is refused on --restart: exit code 4
// and one line naming the file, the array and the corruption; the file is left as it was.
TEST(RunCommand, CorruptCheckpointIsRefusedOnRestart) {
  const auto dir = scratch("corrupt");
  RunOptions o;
  o.caseFile = test::sourcePath("examples/dambreak2d/dambreak2d.xml");
  o.outDir = (dir / "out").string();
  o.quiet = true;
  o.threads = 1;
  o.timeMax = 0.005;
  ASSERT_EQ(runCommand(o), 0);
  const std::string ck = o.outDir + "/checkpoint.vrc";
  const CheckpointData data = readCheckpoint(ck);
  std::string bytes = readFile(ck);
  const Real3 p = data.subdomains[0].particles.pos[600];
  const auto at = bytes.find(std::string(reinterpret_cast<const char*>(&p), sizeof p));
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + 5, 7, "CORRUPT");
  std::ofstream(ck, std::ios::binary | std::ios::trunc) << bytes;
  RunOptions r = o;
  r.restartDir = o.outDir;
  r.timeMax = 0.01;
  testing::internal::CaptureStderr();
  EXPECT_EQ(runCommand(r), 4);
  const auto lines = errorLines(testing::internal::GetCapturedStderr());
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("error: " + ck + ": subdomain 0 pos (bytes ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("checksum mismatch (file corrupt)"), std::string::npos) << lines[0];
  EXPECT_EQ(readFile(ck), bytes);
  std::filesystem::remove_all(dir);
}

// A read-only output folder (a read-only mount where the test runs as root, who writes through
// permission bits) is refused before the case is generated: exit code 4, one line naming it. So
// is a folder that cannot be created in one.
TEST(RunCommand, ReadOnlyOutputFolderIsRefusedNamingIt) {
  const auto dir = scratch("readonly");
  const std::string out = (dir / "ro").string();
  std::unique_ptr<test::TmpfsMount> mount;
  if (geteuid() == 0) {
    mount = std::make_unique<test::TmpfsMount>(out, "size=64k", true);
    if (!mount->ok()) {
      const std::string why = mount->why();
      mount.reset();
      std::filesystem::remove_all(dir);
      GTEST_SKIP() << why << " (as root, permission bits do not stop writes)";
    }
  } else {
    std::filesystem::create_directories(out);
    chmod(out.c_str(), 0555);
  }
  for (const std::string& target : {out, out + "/sub"}) {
    RunOptions o;
    o.caseFile = test::sourcePath("examples/dambreak2d/dambreak2d.xml");
    o.outDir = target;
    o.quiet = true;
    testing::internal::CaptureStderr();
    EXPECT_EQ(runCommand(o), 4);
    const auto lines = errorLines(testing::internal::GetCapturedStderr());
    ASSERT_EQ(lines.size(), 1u) << target;
    EXPECT_EQ(lines[0].rfind("error: " + target + ": cannot ", 0), 0u) << lines[0];
    EXPECT_TRUE(lines[0].find("Read-only file system") != std::string::npos ||
                lines[0].find("Permission denied") != std::string::npos)
        << lines[0];
  }
  mount.reset();
  chmod(out.c_str(), 0755);
  std::filesystem::remove_all(dir);
}

// The output folder removed while the run writes into it: the next write fails, the run ends with
// exit code 4 and one line that says the folder is gone; no crash, no hang.
TEST(RunCommand, OutputFolderRemovedMidRunEndsWithOneLine) {
  if (test::vrsphBinary().empty()) GTEST_SKIP() << "the vrsph program is not at " << VRSPH_BINARY;
  const auto dir = scratch("vanished");
  const auto out = dir / "out";
  const std::string err = (dir / "stderr.txt").string();
  test::ChildProcess run(
      test::vrsphBinary(),
      runArgs(test::sourcePath("examples/dambreak2d/dambreak2d.xml"), out.string(), 5, false), err);
  // Once two frames are out, remove the folder (again, should the run add a file meanwhile).
  const auto frame = out / "particles" / (std::string("parts_sd0_00002.") + (vtkAvailable() ? "vtp" : "vrs"));
  for (int i = 0; i < 6000 && !std::filesystem::exists(frame); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(std::filesystem::exists(frame));
  std::error_code ec;
  for (int i = 0; i < 100 && std::filesystem::exists(out); ++i) std::filesystem::remove_all(out, ec);
  EXPECT_EQ(run.wait(60), 4);
  const auto lines = errorLines(readFile(err));
  ASSERT_EQ(lines.size(), 1u) << readFile(err);
  EXPECT_EQ(lines[0].rfind("error: " + out.string(), 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("No such file or directory (the output folder " + out.string() + " is gone)"),
            std::string::npos)
      << lines[0];
  std::filesystem::remove_all(dir);
}

// A disk that fills during a restarted run (a small tmpfs; root only): exit code 4 and one line
// (VTK's own report silenced), every file written before it readable: frames, parts.pvd, the CSV
// files in whole rows, run.json and the checkpoint of the first run. With room again the run
// continues from that checkpoint.
TEST(RunCommand, FullDiskEndsWithOneLineAndKeepsTheOutput) {
  if (test::vrsphBinary().empty()) GTEST_SKIP() << "the vrsph program is not at " << VRSPH_BINARY;
  const auto dir = scratch("fulldisk");
  const std::string caseFile = caseWithForces(dir), err = (dir / "stderr.txt").string();
  auto disk = std::make_unique<test::TmpfsMount>((dir / "disk").string(), "size=2m");
  if (!disk->ok()) {
    const std::string why = disk->why();
    std::filesystem::remove_all(dir);
    GTEST_SKIP() << why;
  }
  const auto out = dir / "disk" / "out";
  ASSERT_EQ(runVrsph(runArgs(caseFile, out.string(), 0.02, false), err), 0) << readFile(err);
  const CheckpointData first = readCheckpoint((out / "checkpoint.vrc").string());
  fillDisk(dir / "disk", 120 << 10);  // about two frames of this case (50 kB each)
  EXPECT_EQ(runVrsph(runArgs(caseFile, out.string(), 0.2, true), err), 4);
  const auto lines = errorLines(readFile(err));
  ASSERT_EQ(lines.size(), 1u) << readFile(err);
  EXPECT_EQ(lines[0].rfind("error: " + out.string() + "/", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("No space left on device"), std::string::npos) << lines[0];
  expectOutputReadable(out);
  const std::string frame3 = std::string("parts_sd0_00003.") + (vtkAvailable() ? "vtp" : "vrs");
  EXPECT_TRUE(std::filesystem::exists(out / "particles" / frame3));  // it failed mid-run
  EXPECT_EQ(readCheckpoint((out / "checkpoint.vrc").string()).driver.globalSteps, first.driver.globalSteps);
  EXPECT_EQ(nlohmann::json::parse(readFile((out / "run.json").string()))["status"], "done");
  std::filesystem::remove(dir / "disk" / "filler");
  ASSERT_EQ(runVrsph(runArgs(caseFile, out.string(), 0.06, true), err), 0) << readFile(err);
  expectOutputReadable(out);
  EXPECT_GT(readCheckpoint((out / "checkpoint.vrc").string()).driver.time, 0.06);
  disk.reset();
  std::filesystem::remove_all(dir);
}

// The same fault without privileges: a file size limit (RLIMIT_FSIZE, SIGXFSZ ignored) between a
// frame's size and a checkpoint's fails the first periodic checkpoint of a restarted run with EFBIG.
// The checkpoint before it is kept whole (written atomically), and the run continues from it.
TEST(RunCommand, FailedCheckpointWriteKeepsThePreviousOne) {
  if (test::vrsphBinary().empty()) GTEST_SKIP() << "the vrsph program is not at " << VRSPH_BINARY;
  const auto dir = scratch("fsize");
  const std::string caseFile = caseWithForces(dir), err = (dir / "stderr.txt").string();
  const auto out = dir / "out";
  ASSERT_EQ(runVrsph(runArgs(caseFile, out.string(), 0.02, false), err), 0) << readFile(err);
  const std::string before = readFile((out / "checkpoint.vrc").string());
  std::uintmax_t frame = 0;
  for (const auto& e : std::filesystem::directory_iterator(out / "particles"))
    frame = std::max(frame, std::filesystem::file_size(e.path()));
  if (frame >= before.size()) GTEST_SKIP() << "frames (.vrs without VTK) as large as the checkpoint";
  auto args = runArgs(caseFile, out.string(), 0.2, true);
  args.insert(args.end(), {"--checkpoint-every", "0.01"});
  EXPECT_EQ(runVrsph(args, err, static_cast<long>(frame + before.size()) / 2), 4);
  const auto lines = errorLines(readFile(err));
  ASSERT_EQ(lines.size(), 1u) << readFile(err);
  EXPECT_EQ(lines[0].rfind("error: " + (out / "checkpoint.vrc").string() + ".tmp.", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("File too large"), std::string::npos) << lines[0];
  expectOutputReadable(out);
  EXPECT_EQ(readFile((out / "checkpoint.vrc").string()), before);
  ASSERT_EQ(runVrsph(runArgs(caseFile, out.string(), 0.04, true), err), 0) << readFile(err);
  std::filesystem::remove_all(dir);
}

// `--jitter` starts from a disordered lattice and says so in run.json; with --restart it is a
// command-line error (exit 1), since a restart continues the checkpoint's particles.
TEST(RunCommand, JitterIsRecordedAndRefusedWithRestart) {
  const auto dir = scratch("jitter");
  const std::string caseFile = variant(dir, "<parameters>", "<parameters>");
  const std::string out = (dir / "out").string(), err = (dir / "err.txt").string();
  std::vector<std::string> args = runArgs(caseFile, out, 0.005, false);
  args.insert(args.end(), {"--jitter", "0.25", "--jitter-seed", "3"});
  ASSERT_EQ(runVrsph(args, err), 0) << readFile(err);
  const auto j = nlohmann::json::parse(readFile(out + "/run.json"));
  EXPECT_EQ(j["start"]["jitter"].get<double>(), 0.25);
  EXPECT_EQ(j["start"]["jitter_seed"].get<int>(), 3);
  EXPECT_EQ(j["status"], "done");
  std::vector<std::string> again = runArgs(caseFile, out, 0.01, true);
  again.insert(again.end(), {"--jitter", "0.25"});
  EXPECT_EQ(runVrsph(again, err), 1);
  EXPECT_NE(readFile(err).find("excludes"), std::string::npos) << readFile(err);
}
