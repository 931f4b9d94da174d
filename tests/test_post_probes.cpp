// vrsph-post probes: time mean and rms per probe point of a synthetic probes.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ProbeSeries.h"
#include "ProbeStats.h"

namespace vrsph::post {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kT0 = 2.0;
constexpr int kSamples = 1000;  // 10 whole periods of 1 s after kT0: exact discrete mean and rms

// Point i of line "centre": vx = 1 + 0.1 i + (0.2 + 0.05 i) sin(2 pi t), vy = 0.3 cos(2 pi t),
// p = 100 i; point 3 never in the fluid (nan); point 4 leaves it half way (nan from sample 500).
// Rows before kT0 carry a transient that must be ignored, and a restart overlap writes samples
// 100..109 twice, the stale copy first. Probe "wake" is a single point.
std::string syntheticCsv() {
  std::ostringstream out;
  out.precision(15);
  out << "# probes\ntime,probe,index,x,y,z,vx,vy,vz,p,rho,shepard\n";
  const auto row = [&](double t, const std::string& probe, int i, double vx, double vy, double p) {
    const bool outside = (probe == "centre" && i == 3);
    out << t << "," << probe << "," << i << "," << 0.1 * i << ",0.5,0,";
    if (outside) {
      out << "nan,nan,nan,nan,nan,0\n";
    } else {
      out << vx << "," << vy << ",0," << p << ",1000,0.98\n";
    }
  };
  for (int k = 0; k < 200; ++k) row(0.01 * k, "centre", 0, 50.0, 50.0, 1e6);           // transient
  for (int k = 100; k < 110; ++k) row(kT0 + 0.01 * k, "centre", 1, 77.0, 77.0, 77.0);  // stale
  for (int k = 0; k < kSamples; ++k) {
    const double t = kT0 + 0.01 * k;
    for (int i = 0; i < 5; ++i) {
      if (i == 4 && k >= 500) {
        out << t << ",centre,4,0.4,0.5,0,nan,nan,nan,nan,nan,0\n";
        continue;
      }
      row(t, "centre", i, 1.0 + 0.1 * i + (0.2 + 0.05 * i) * std::sin(2.0 * kPi * t),
          0.3 * std::cos(2.0 * kPi * t), 100.0 * i);
    }
    row(t, "wake", 0, -0.5, 0.0, 7.0);
  }
  return out.str();
}

TEST(PostProbes, MeanAndRmsPerPoint) {
  std::istringstream in(syntheticCsv());
  const ProbeSeries series = readProbesCsv(in, "probes.csv");
  ASSERT_EQ(series.names.size(), 2u);
  EXPECT_EQ(series.names[0], "centre");
  const std::vector<ProbePointStats> stats = computeProbeStats(series, kT0);
  ASSERT_EQ(stats.size(), 6u);
  for (int i = 0; i < 5; ++i) {
    const ProbePointStats& p = stats[static_cast<std::size_t>(i)];
    EXPECT_EQ(p.probe, "centre");
    EXPECT_EQ(p.index, static_cast<std::size_t>(i));
    EXPECT_DOUBLE_EQ(p.x, 0.1 * i);
    EXPECT_DOUBLE_EQ(p.y, 0.5);
    if (i == 3) {
      EXPECT_EQ(p.samples, 0u);
      EXPECT_TRUE(std::isnan(p.fields[0].mean));
      continue;
    }
    const std::size_t n = i == 4 ? 500u : static_cast<std::size_t>(kSamples);
    EXPECT_EQ(p.samples, n) << "point " << i;
    EXPECT_EQ(p.fields[0].samples, n);
    EXPECT_NEAR(p.fields[0].mean, 1.0 + 0.1 * i, 1e-10) << "point " << i;
    EXPECT_NEAR(p.fields[0].rms, (0.2 + 0.05 * i) / std::sqrt(2.0), 1e-10) << "point " << i;
    EXPECT_NEAR(p.fields[1].mean, 0.0, 1e-10);
    EXPECT_NEAR(p.fields[1].rms, 0.3 / std::sqrt(2.0), 1e-10);
    EXPECT_NEAR(p.fields[2].rms, 0.0, 1e-12);
    EXPECT_NEAR(p.fields[3].mean, 100.0 * i, 1e-9);
    EXPECT_NEAR(p.fields[4].mean, 1000.0, 1e-9);
  }
  EXPECT_EQ(stats[5].probe, "wake");
  EXPECT_NEAR(stats[5].fields[0].mean, -0.5, 1e-12);
}

TEST(PostProbes, ProbeSelectionAndUnknownProbe) {
  std::istringstream in(syntheticCsv());
  const ProbeSeries wake = readProbesCsv(in, "probes.csv", std::string("wake"));
  ASSERT_EQ(wake.names.size(), 1u);
  EXPECT_EQ(wake.size(), static_cast<std::size_t>(kSamples));
  std::istringstream again(syntheticCsv());
  try {
    readProbesCsv(again, "probes.csv", std::string("inlet"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'inlet'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("centre, wake"), std::string::npos) << msg;
  }
}

TEST(PostProbes, CsvTableAndSummary) {
  std::istringstream in(syntheticCsv());
  const std::vector<ProbePointStats> stats = computeProbeStats(readProbesCsv(in, "probes.csv"), kT0);
  std::ostringstream csv;
  writeProbeStatsCsv(csv, stats);
  std::istringstream lines(csv.str());
  std::string header, first, line;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "probe,index,x,y,z,samples,vx_mean,vx_rms,vy_mean,vy_rms,vz_mean,vz_rms,p_mean,p_rms,rho_mean,"
            "rho_rms");
  std::getline(lines, first);
  EXPECT_EQ(first.rfind("centre,0,0,0.5,0,1000,1,", 0), 0u) << first;
  std::size_t rows = 1;
  std::string nanRow;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.rfind("centre,3,", 0) == 0) nanRow = line;
  }
  EXPECT_EQ(rows, 6u);
  EXPECT_EQ(nanRow, "centre,3,0.3,0.5,0,0,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan");

  const std::string summary = probeSummary(stats);
  EXPECT_NE(summary.find("probe centre: 5 point(s)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("probe wake: 1 point(s)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("samples per point 0..1000 (1 never in the fluid)"), std::string::npos) << summary;
  // Mean vx along the line: min 1 at index 0, max 1.4 at index 4 (point 3 has no samples).
  EXPECT_NE(summary.find("1      0           1.4      4"), std::string::npos) << summary;

  const auto j = probeStatsJson(stats);
  EXPECT_EQ(j["probes"].size(), 2u);
  EXPECT_TRUE(j["probes"][0]["points"][3]["vx"]["mean"].is_null());
  EXPECT_NEAR(j["probes"][0]["points"][4]["vx"]["mean"].get<double>(), 1.4, 1e-10);
}

TEST(PostProbes, MissingColumnNamesFileLineAndColumn) {
  std::istringstream in(
      "# written by hand\ntime,probe,index,x,y,z,vx,vy,vz,p,shepard\n0,a,0,0,0,0,1,1,1,1,1\n");
  try {
    readProbesCsv(in, "probes_bad.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("probes_bad.csv:2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'rho'"), std::string::npos) << msg;
  }
}

TEST(PostProbes, MalformedValuesNameTheLine) {
  const std::string header = "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard\n";
  const std::string good = "0,a,0,0,0,0,1,1,1,1,1,1\n";
  for (const char* bad : {"0.1,a,0,0,0,0,abc,1,1,1,1,1\n",  // malformed field
                          "0.1,a,0,nan,0,0,1,1,1,1,1,1\n",  // nan is only for fields
                          "0.1,a,-1,0,0,0,1,1,1,1,1,1\n",   // negative index
                          "0.1,a,0,0,0\n"}) {               // short row
    std::istringstream in(header + good + bad);
    try {
      readProbesCsv(in, "probes_bad.csv");
      ADD_FAILURE() << "expected InputError for " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("probes_bad.csv:3"), std::string::npos) << e.what();
    }
  }
}

TEST(PostProbes, SubnormalValuesAreNumbersAndOverflowIsNot) {
  const std::string header = "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard\n";
  std::istringstream in(header + "0,a,0,0,0,0,1,1,-1.89378801e-309,1,1,1\n1,a,0,0,0,0,3,1,1e-320,1,1,1\n");
  const ProbeSeries series = readProbesCsv(in, "probes.csv");
  const std::vector<ProbePointStats> stats = computeProbeStats(series, 0);
  ASSERT_EQ(stats.size(), 1u);
  EXPECT_EQ(stats[0].samples, 2u);
  std::istringstream big(header + "0,a,0,0,0,0,1,1,1e999,1,1,1\n");
  EXPECT_THROW(readProbesCsv(big, "probes.csv"), InputError);
}

TEST(PostProbes, ReadsFileAndReportsMissingFile) {
  const auto path = std::filesystem::temp_directory_path() / "vrsph_test_post_probes.csv";
  {
    std::ofstream out(path);
    out << syntheticCsv();
  }
  EXPECT_EQ(readProbesFile(path.string()).names.size(), 2u);
  std::filesystem::remove(path);
  EXPECT_THROW(readProbesFile(path.string()), InputError);
}

}  // namespace
}  // namespace vrsph::post
