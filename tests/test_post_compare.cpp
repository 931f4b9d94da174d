// vrsph-post compare: two synthetic runs with known mean, amplitude and frequency, side by side.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ForceComparison.h"
#include "ForceOptions.h"

namespace vrsph::post {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kT0 = 40.0;

struct Run {
  double cdMean, clAmp, f;
};
constexpr Run kA{1.35, 0.33, 0.165};  // e.g. uniform time step
constexpr Run kB{1.40, 0.30, 0.170};  // e.g. local time stepping

// A forces CSV (with a second body that must be filtered out) holding a transient before kT0.
std::filesystem::path writeRun(const Run& r, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out.precision(12);
  out << "time,mk,fx,fy,fz,cd,cl\n";
  for (int i = 0; i <= 20000; ++i) {
    const double t = 0.05 * i;
    double cd = r.cdMean + 0.01 * std::sin(4.0 * kPi * r.f * t), cl = r.clAmp * std::sin(2.0 * kPi * r.f * t);
    if (t < kT0) {
      cd = 3.0;
      cl = std::sin(2.0 * kPi * 0.5 * t);
    }
    out << t << ",11,0,0,0," << cd << "," << cl << "\n";
    out << t << ",12,0,0,0,9,9\n";
  }
  return path;
}

double relDiff(double a, double b) {
  return 100.0 * (b - a) / a;
}

class PostCompare : public ::testing::Test {
 protected:
  void SetUp() override {
    // Named after the test: ctest -j runs the tests of this fixture at the same time.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    pathA_ = writeRun(kA, "vrsph_test_compare_a_" + test + ".csv");
    pathB_ = writeRun(kB, "vrsph_test_compare_b_" + test + ".csv");
  }
  void TearDown() override {
    std::filesystem::remove(pathA_);
    std::filesystem::remove(pathB_);
  }
  ForceComparison compare() const {
    ForceOptions opt;
    opt.from = kT0;
    opt.body = "11";
    opt.length = 2.0;
    opt.velocity = 1.0;
    const ForceAnalysis a = analyseForcesFile(pathA_.string(), opt);
    const ForceAnalysis b = analyseForcesFile(pathB_.string(), opt);
    return ForceComparison({"uniform", "lts"}, {pathA_.string(), pathB_.string()}, {a.stats, b.stats});
  }
  std::filesystem::path pathA_, pathB_;
};

TEST_F(PostCompare, ValuesAndRelativeDifferences) {
  const ForceComparison cmp = compare();
  EXPECT_NEAR(cmp.row("cd_mean").a, kA.cdMean, 1e-3);
  EXPECT_NEAR(cmp.row("cd_mean").b, kB.cdMean, 1e-3);
  EXPECT_NEAR(*cmp.row("cd_mean").relDiffPercent, relDiff(kA.cdMean, kB.cdMean), 0.1);
  EXPECT_NEAR(cmp.row("cl_amplitude").a, kA.clAmp, 0.01 * kA.clAmp);
  EXPECT_NEAR(*cmp.row("cl_amplitude").relDiffPercent, relDiff(kA.clAmp, kB.clAmp), 0.5);
  EXPECT_NEAR(cmp.row("cl_rms").b, kB.clAmp / std::sqrt(2.0), 0.01 * kB.clAmp);
  // St = f L / U with L = 2, U = 1; each within 0.5%.
  EXPECT_NEAR(cmp.row("st").a, 2.0 * kA.f, 0.005 * 2.0 * kA.f);
  EXPECT_NEAR(cmp.row("st").b, 2.0 * kB.f, 0.005 * 2.0 * kB.f);
  EXPECT_NEAR(cmp.row("st_frequency").b, kB.f, 0.005 * kB.f);
  EXPECT_NEAR(*cmp.row("st").relDiffPercent, relDiff(kA.f, kB.f), 0.5);
  EXPECT_NEAR(cmp.row("st_crossings").a, 2.0 * kA.f, 0.005 * 2.0 * kA.f);  // the zero-crossing St
  EXPECT_NEAR(cmp.row("st_crossings").b, 2.0 * kB.f, 0.005 * 2.0 * kB.f);
  std::printf("%s", cmp.table().c_str());
}

TEST_F(PostCompare, TableJsonAndCsvHoldTheSameRows) {
  const ForceComparison cmp = compare();
  const std::string quantities[] = {"cd_mean",      "cd_rms",       "cl_mean", "cl_rms",
                                    "cl_amplitude", "st_frequency", "st",      "st_crossings"};
  ASSERT_EQ(cmp.rows().size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(cmp.rows()[i].quantity, quantities[i]);

  const std::string table = cmp.table();
  EXPECT_NE(table.find("uniform"), std::string::npos);
  EXPECT_NE(table.find("(B-A)/A %"), std::string::npos);
  EXPECT_NE(table.find("cl_amplitude"), std::string::npos);

  const auto j = cmp.json();
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][1]["label"], "lts");
  EXPECT_NEAR(j["runs"][0]["cd_mean"].get<double>(), kA.cdMean, 1e-3);
  EXPECT_EQ(j["rows"][0]["quantity"], "cd_mean");
  EXPECT_DOUBLE_EQ(j["rows"][0]["rel_diff_percent"].get<double>(), *cmp.rows()[0].relDiffPercent);

  std::ostringstream csv;
  cmp.writeCsv(csv);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "quantity,uniform,lts,rel_diff_percent");
  std::size_t rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 8u);
}

TEST(PostCompareRows, NoRelativeDifferenceAgainstZeroAndNoStWithoutScales) {
  ForceStats a, b;
  a.cdMean = 1.0;
  b.cdMean = 1.1;
  a.clMean = 0.0;
  b.clMean = 0.01;
  const ForceComparison cmp({"A", "B"}, {"a.csv", "b.csv"}, {a, b});
  EXPECT_EQ(cmp.rows().size(), 6u);  // no st row: neither run has L and U
  EXPECT_FALSE(cmp.row("cl_mean").relDiffPercent.has_value());
  EXPECT_NEAR(*cmp.row("cd_mean").relDiffPercent, 10.0, 1e-12);
  EXPECT_TRUE(cmp.json()["rows"][2]["rel_diff_percent"].is_null());
  EXPECT_NE(cmp.table().find("n/a"), std::string::npos);
  EXPECT_THROW(cmp.row("st"), std::out_of_range);
}

TEST(PostForceOptions, SharedOptionsParse) {
  CLI::App app;
  ForceOptions opt;
  addForceOptions(app, opt);
  app.parse("--from 0.25 --body 3 --length 1.5 --velocity 2 --nseg 512", false);
  EXPECT_DOUBLE_EQ(opt.from, 0.25);
  EXPECT_EQ(opt.body, std::optional<std::string>("3"));
  ASSERT_TRUE(opt.length && opt.velocity);
  EXPECT_DOUBLE_EQ(*opt.length, 1.5);
  EXPECT_DOUBLE_EQ(*opt.velocity, 2.0);
  EXPECT_EQ(opt.nseg, 512u);

  CLI::App app2;
  ForceOptions opt2;
  addForceOptions(app2, opt2);
  EXPECT_THROW(app2.parse("--from 1 --length 5", false), CLI::ParseError);  // --length needs --velocity
  CLI::App app3;
  ForceOptions opt3;
  addForceOptions(app3, opt3);
  EXPECT_THROW(app3.parse("--body 1", false), CLI::ParseError);  // --from is required
}

}  // namespace
}  // namespace vrsph::post
