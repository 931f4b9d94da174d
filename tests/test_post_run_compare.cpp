// vrsph-post compare RUN_A RUN_B: two synthetic run folders (run.json, forces.csv, probes.csv) with
// known statistics, step counts and timings; the rows, the three speed-ups and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "InputError.h"
#include "RunComparison.h"

namespace vrsph::post {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Run {
  double cdMean, p;                     // forces and probe level
  double steps0, wall0, steps1, wall1;  // two subdomains: local steps, wall seconds
  double ip, pre, ic, cor, vr, drift;   // phase seconds, fluid mass drift
};
// A: uniform stepping; B: the coarse subdomain 0 at half the steps.
constexpr Run kA{1.35, 100, 100, 1.0, 100, 4.0, 2.0, 0.5, 2.0, 0.5, 0.5, 1e-4};
constexpr Run kB{1.40, 101, 50, 0.55, 100, 4.1, 1.8, 0.4, 1.8, 0.4, 0.52, 2e-4};

void writeRun(const std::filesystem::path& dir, const Run& r, bool probes = true) {
  std::filesystem::create_directories(dir);
  std::ofstream j(dir / "run.json");
  j << R"({"status": "done", "particles": {"final_total": 5000, "per_subdomain": [1000, 4000]},
  "subdomains": [{"index": 0, "parent": -1, "particles": 1000, "local_steps": )"
    << r.steps0 << R"(, "wall_seconds": )" << r.wall0 << R"(},
                 {"index": 1, "parent": 0, "particles": 4000, "local_steps": )"
    << r.steps1 << R"(, "wall_seconds": )" << r.wall1 << R"(}],
  "steps": {"global": 50}, "fluid_mass": {"relative_drift": )"
    << r.drift << R"(}, "lts": {"repeated_global_steps": 0},
  "wall_seconds": {"total": 9, "per_phase": {"IP": )"
    << r.ip << R"(, "PRE": )" << r.pre << R"(, "IC": )" << r.ic << R"(, "COR": )" << r.cor << R"(, "VR": )"
    << r.vr << R"(, "output": 2.0}}})";
  std::ofstream f(dir / "forces.csv");
  f.precision(12);
  f << "time,body,fx,fy,fz,cd,cl\n";
  for (int i = 0; i <= 4000; ++i) {
    const double t = 0.01 * i;
    f << t << ",10,0,0,0," << r.cdMean + 0.01 * std::sin(2 * kPi * 0.4 * t) << ","
      << 0.3 * std::sin(2 * kPi * 0.2 * t) << "\n";
  }
  if (!probes) return;
  std::ofstream p(dir / "probes.csv");
  p.precision(12);
  p << "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard\n";
  for (int i = 0; i <= 400; ++i)
    for (int k = 0; k < 2; ++k)
      p << 0.1 * i << ",line," << k << "," << k << ",0,0,1,0,0," << r.p + std::sin(0.3 * i) << ",1000,1\n";
}

class PostRunCompare : public ::testing::Test {
 protected:
  void SetUp() override {
    // Named after the test: ctest -j runs the tests of this fixture at the same time.
    root_ = std::filesystem::temp_directory_path() /
            ("vrsph_test_run_compare_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::array<std::string, 2> dirs() const { return {(root_ / "off").string(), (root_ / "on").string()}; }
  ForceOptions opt() const {
    ForceOptions o;
    o.from = 10;
    o.length = 1;
    o.velocity = 1;
    return o;
  }
  std::filesystem::path root_;
};

TEST_F(PostRunCompare, ForcesProbesStepsAndTheThreeSpeedups) {
  writeRun(root_ / "off", kA);
  writeRun(root_ / "on", kB);
  const RunComparison c(dirs(), {"off", "on"}, opt());
  EXPECT_NEAR(c.row("cd_mean").a, 1.35, 1e-3);
  EXPECT_NEAR(*c.row("cd_mean").relDiffPercent, 100 * (1.40 - 1.35) / 1.35, 0.1);
  EXPECT_NEAR(c.row("st").a, 0.2, 0.002);
  EXPECT_NEAR(c.row("probe line p mean").a, 100, 0.1);
  EXPECT_NEAR(c.row("probe line p mean").b, 101, 0.1);
  EXPECT_NEAR(c.row("probe line p rms").a, std::sqrt(0.5), 0.02);
  EXPECT_THROW(c.row("probe line vy mean"), std::out_of_range);  // zero in both: left out
  EXPECT_EQ(c.row("local_steps_0").b, 50);
  EXPECT_FALSE(c.row("fluid_mass_drift").relDiffPercent);
  // N_step: A (1000 x 100 + 4000 x 100) / 5000 = 100, B (1000 x 50 + 4000 x 100) / 5000 = 90.
  EXPECT_DOUBLE_EQ(c.row("n_step").a, 100);
  EXPECT_DOUBLE_EQ(c.row("n_step").b, 90);
  EXPECT_NEAR(c.speedup().theoretical, 100.0 / 90, 1e-12);
  // Solver seconds without output: 5.5 and 4.92.
  EXPECT_NEAR(c.speedup().measured, 5.5 / 4.92, 1e-12);
  // Achievable: per-step costs of A (0.01 s, 0.04 s) on B's steps, VR as A's per step of the
  // interface's child (subdomain 1, 100 steps in both): (100 x 0.01 + 100 x 0.04 + 0.5) / (50 x 0.01
  // + 100 x 0.04 + 0.5) = 5.5 / 5.0.
  EXPECT_NEAR(c.speedup().achievable, 1.1, 1e-12);
  EXPECT_TRUE(c.notes().empty());
  const std::string md = c.markdown();
  EXPECT_NE(md.find("| n_step | 100 | 90 | -10.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("achievable 1.100"), std::string::npos) << md;
  EXPECT_EQ(c.json()["sections"]["run"].size(),
            9u);  // particles, global, 2 local, n_step, drift, repeats, 2 walls
}

TEST_F(PostRunCompare, AFileOnlyOneRunHasIsLeftOutWithANote) {
  writeRun(root_ / "off", kA);
  writeRun(root_ / "on", kB, false);
  const RunComparison c(dirs(), {"off", "on"}, opt());
  ASSERT_EQ(c.notes().size(), 1u);
  EXPECT_NE(c.notes()[0].find("probes.csv"), std::string::npos);
  EXPECT_THROW(c.row("probe line p mean"), std::out_of_range);
}

TEST_F(PostRunCompare, AFolderWithoutRunJsonIsAnInputErrorNamingIt) {
  writeRun(root_ / "off", kA);
  std::filesystem::create_directories(root_ / "on");
  try {
    RunComparison(dirs(), {"off", "on"}, opt());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((root_ / "on" / "run.json").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vrsph::post
