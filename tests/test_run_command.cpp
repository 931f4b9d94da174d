// The run command's contract with the user: a bad case fails with exit code 2 and a message that
// names file and line; an unstable run stops with exit code 3, a diagnosis in run.json, and keeps
// the frames it had written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "SimHarness.h"
#include "app/RunCommand.h"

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

}  // namespace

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
  o.caseFile = variant(dir, "<parameters>",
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
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                          &v[5], &v[6], &v[7], &v[8], &v[9]),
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
