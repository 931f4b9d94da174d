// vrsph-post forces: statistics and Strouhal frequency recovered from synthetic force series.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "ForceSeries.h"
#include "Spectrum.h"

namespace vrsph::post {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kF = 0.165;  // shedding frequency [Hz] with L = 1, U = 1 -> St = 0.165
constexpr double kClAmp = 0.33;
constexpr double kCdMean = 1.35;
constexpr double kT0 = 50.0;

// Uneven sample times (spacing 0.05 +- 40%), a transient for t < kT0 that must be excluded, then
// cl = 0.33 sin(2 pi f t), cd = 1.35 + 0.01 sin(4 pi f t). Columns in a non-standard order with a
// body column holding two bodies.
std::string syntheticCsv() {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(0.6, 1.4);
  std::ostringstream out;
  out.precision(12);
  out << "# forces\nbody,cl,time,fz,fx,cd,fy\n";
  double t = 0.0;
  while (t < 1000.0) {
    double cl = kClAmp * std::sin(2.0 * kPi * kF * t);
    double cd = kCdMean + 0.01 * std::sin(4.0 * kPi * kF * t);
    if (t < kT0) {  // start-up transient: large drag overshoot, faster lift oscillation
      cl = 1.5 * std::sin(2.0 * kPi * 0.4 * t);
      cd = 3.0 - 0.02 * t;
    }
    out << "1," << cl << "," << t << ",0," << 10.0 * cd << "," << cd << "," << 10.0 * cl << "\n";
    out << "2," << 0.5 * std::sin(2.0 * kPi * 0.3 * t) << "," << t << ",0,0,0.5,0\n";
    t += 0.05 * jitter(rng);
  }
  return out.str();
}

// 60 s of Cl = 0.33 sin(2 pi f t) with white noise of rms 0.05, sampled every 2 ms.
ForceSeries noisyShedding() {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  ForceSeries s;
  for (double t = 0; t < 60; t += 0.002) {
    s.time.push_back(t);
    s.cl.push_back(kClAmp * std::sin(2.0 * kPi * kF * t) + noise(rng));
    s.cd.push_back(kCdMean);
    s.fx.push_back(0), s.fy.push_back(0), s.fz.push_back(0);
  }
  return s;
}

TEST(PostForces, RecoversMeanAmplitudeAndStrouhal) {
  std::istringstream in(syntheticCsv());
  const ForceSeries all = readForcesCsv(in, "synthetic.csv", std::string("1"));
  const ForceSeries kept = trimBefore(all, kT0);
  ASSERT_GT(kept.size(), 10000u);
  EXPECT_GE(kept.time.front(), kT0);
  const ForceStats st = computeStats(kept, 1.0, 1.0);

  const double cdErr = std::abs(st.cdMean - kCdMean);
  const double ampErr = std::abs(st.clAmplitude - kClAmp) / kClAmp;
  const double fErr = std::abs(st.stFrequency - kF) / kF;
  std::printf("cd_mean err %.3e, cl_amplitude rel err %.3e, frequency rel err %.3e (nseg %zu, %zu segs)\n",
              cdErr, ampErr, fErr, st.segmentLength, st.segmentCount);
  EXPECT_LT(cdErr, 1e-3);
  EXPECT_LT(ampErr, 0.01);
  EXPECT_LT(fErr, 0.005);
  ASSERT_TRUE(st.st.has_value());
  EXPECT_NEAR(*st.st, kF, 0.005 * kF);
  EXPECT_NEAR(st.cdRms, 0.01 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(st.clRms, kClAmp / std::sqrt(2.0), 0.01 * kClAmp);
  EXPECT_NEAR(st.clMean, 0.0, 1e-2);
}

// SPH forces carry high-frequency noise far larger than the step-to-step change of the shedding
// signal: the amplitude must come from Cl's shedding content, not from every noisy extremum.
TEST(PostForces, AmplitudeOfANoisySignal) {
  const ForceSeries s = noisyShedding();
  const ForceStats st = computeStats(s, 1.0, 1.0, s.size() * 99 / 100);
  std::printf(
      "noisy Cl (noise rms %.2f of amplitude %.2f): cl_amplitude %.4f, raw half peak-to-peak %.4f, St %.4f\n",
      0.05, kClAmp, st.clAmplitude, halfPeakToPeak(s.time, s.cl), *st.st);
  EXPECT_NEAR(st.clAmplitude, kClAmp, 0.03 * kClAmp);  // 3%: the noise left below 3 f
  EXPECT_NEAR(*st.st, kF, 0.01 * kF);
}

// A window of 4.3 cycles that starts and ends mid-cycle, as any --from does on a real run: the cut
// half-cycles at the ends must not count as extrema (nor may the low-pass ring where the window's end
// meets its start).
TEST(PostForces, AmplitudeOfAWindowCutMidCycle) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.03);
  for (double phase : {0.4, 2.0, 4.5}) {
    ForceSeries s;
    for (double t = 0; t < 4.3 / kF; t += 0.005) {
      s.time.push_back(t);
      s.cl.push_back(kClAmp * std::sin(2.0 * kPi * kF * t + phase) + noise(rng));
      s.cd.push_back(kCdMean);
      s.fx.push_back(0), s.fy.push_back(0), s.fz.push_back(0);
    }
    const ForceStats st = computeStats(s, 1.0, 1.0, s.size() * 99 / 100);
    std::printf("phase %.1f: cl_amplitude %.4f of %.4f\n", phase, st.clAmplitude, kClAmp);
    EXPECT_NEAR(st.clAmplitude, kClAmp, 0.02 * kClAmp) << "phase " << phase;
  }
}

TEST(PostForces, LobesCountEachHalfCycleOnceAndDropTheCutEnds) {
  // A square-ish wave with a ripple on each plateau: local extrema everywhere, one lobe per half-cycle.
  std::vector<double> t, v;
  for (double x = 0.25; x < 5.25; x += 0.001) {  // starts inside a +1 lobe, ends inside a -1 lobe
    const double base = std::sin(2.0 * kPi * x) > 0 ? 1.0 : -1.0;
    t.push_back(x);
    v.push_back(base + 0.05 * std::sin(2.0 * kPi * 40.0 * x) +
                (x < 0.5 ? 1.0 : 0.0));  // a cut first lobe, taller
  }
  EXPECT_NEAR(lobeHalfPeakToPeak(t, v), 1.05, 1e-3);
  EXPECT_LT(halfPeakToPeak(t, v), 0.5);                      // every ripple counted: far from the amplitude
  EXPECT_EQ(lobeHalfPeakToPeak({0, 1, 2}, {0, 1, 0}), 0.0);  // no whole lobe of either sign
}

TEST(PostForces, AFirstLobeThatBeginsInsideTheWindowCounts) {
  // The window opens at a zero crossing: the first lobe, twice as tall, is whole and counts.
  // Maxima 2, 1, 1, 1 and minima -1 x4 (the lobe begun at x = 4 is cut): (1.25 + 1) / 2.
  std::vector<double> t, v;
  for (double x = 0.0; x < 4.1; x += 0.001) {
    t.push_back(x);
    v.push_back(std::sin(2.0 * kPi * x) * (x < 0.5 ? 2.0 : 1.0));
  }
  EXPECT_NEAR(lobeHalfPeakToPeak(t, v), 1.125, 1e-3);
}

// The frequency from the upward mean crossings of Cl, the second measure of St beside the PSD peak:
// hysteresis keeps a ripple near the mean from adding crossings, and the window's cut ends add none.
TEST(PostForces, UpwardCrossingsCountOnePerPeriod) {
  std::vector<double> t, v;
  const double f = 0.7;
  for (double x = 0.3; x < 20.3 / f; x += 0.001) {  // opens above the mean: no crossing counted there
    t.push_back(x);
    v.push_back(std::sin(2.0 * kPi * f * x) + 0.1 * std::sin(2.0 * kPi * 37.0 * x) + 0.5);
  }
  const CrossingFrequency c = upwardCrossingFrequency(t, v);
  std::printf("rippled sine: %zu periods, frequency %.5f of %.5f\n", c.periods, c.frequency, f);
  EXPECT_EQ(c.periods, 19u);  // crossings at k / f, k = 1 .. 20
  EXPECT_NEAR(c.frequency, f, 0.002 * f);
  EXPECT_EQ(upwardCrossingFrequency({0, 1, 2, 3}, {-1, 1, -1, 1}).periods, 1u);
  EXPECT_EQ(upwardCrossingFrequency({0, 1, 2}, {1, -1, 1}).frequency, 0.0);  // one crossing: no period
}

TEST(PostForces, CrossingFrequencyOfANoisySignal) {
  const ForceSeries s = noisyShedding();
  const ForceStats st = computeStats(s, 1.0, 1.0);
  std::printf("noisy Cl: zero-crossing St %.5f over %zu periods, PSD St %.5f (exact %.3f)\n",
              st.stCrossings.value_or(0.0), st.crossings.periods, *st.st, kF);
  EXPECT_EQ(st.crossings.periods, 8u);  // up-crossings at k / f, k = 1 .. 9 (t = 0 opens the window)
  ASSERT_TRUE(st.stCrossings.has_value());
  EXPECT_NEAR(*st.stCrossings, kF, 0.002 * kF);
}

TEST(PostForces, TransientIsExcluded) {
  std::istringstream in(syntheticCsv());
  const ForceSeries all = readForcesCsv(in, "synthetic.csv", std::string("1"));
  // Including the transient visibly biases the mean drag, so trimming matters.
  EXPECT_GT(mean(all.cd) - kCdMean, 2e-3);
}

TEST(PostForces, WelchPeakOfPureSineOnUniformGrid) {
  UniformSeries s;
  s.dt = 0.01;
  const double f = 3.37;
  for (int i = 0; i < 20000; ++i) s.values.push_back(std::sin(2.0 * kPi * f * i * s.dt) + 0.2);
  const Psd psd = welchPsd(s);
  EXPECT_EQ(psd.segmentLength, 4096u);
  EXPECT_EQ(psd.segmentCount, 8u);
  EXPECT_NEAR(peakFrequency(psd), f, 0.005 * f);
  EXPECT_EQ(defaultSegmentLength(100), 64u);
  EXPECT_EQ(defaultSegmentLength(1024), 256u);
}

// The default example's situation (issue "Local time stepping", section 4): a cylinder's lift at
// St 0.187 sampled every 2.1 ms over a 20 s window, with SPH-like noise. Welch's default
// segments (a quarter of the window) put bins 0.195 Hz apart and miss the peak by a sixth; the
// default, the whole window as one zero-padded segment, finds it within 0.5% and reports its
// resolution (1 / 20 s) beside it.
TEST(PostForces, StrouhalOfAShortWindowWithTheDefaults) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  ForceSeries s;
  const double f = 0.187;
  for (double t = 30; t < 50; t += 0.0021) {
    s.time.push_back(t);
    s.cl.push_back(0.33 * std::sin(2.0 * kPi * f * t + 0.4) + noise(rng));
    s.cd.push_back(1.56);
    s.fx.push_back(0), s.fy.push_back(0), s.fz.push_back(0);
  }
  const ForceStats st = computeStats(s, 1.0, 1.0);
  std::printf("short window: St %.4f (resolution %.4f Hz, %.2f periods), Welch default %.4f\n",
              st.stFrequency, st.frequencyResolution, st.periods, peakFrequency(welchPsd(s.time, s.cl)));
  EXPECT_NEAR(st.stFrequency, f, 0.005 * f);
  EXPECT_EQ(st.segmentCount, 1u);
  EXPECT_NEAR(st.frequencyResolution, 1.0 / 20.0, 1e-3);
  EXPECT_NEAR(st.periods, f * 20.0, 0.02);
  EXPECT_GT(std::abs(peakFrequency(welchPsd(s.time, s.cl)) - f), 0.05 * f);  // what the old default gave
  // --nseg keeps Welch's method.
  EXPECT_GT(computeStats(s, 1.0, 1.0, 2048).segmentCount, 1u);
}

TEST(PostForces, MultipleBodiesNeedSelection) {
  std::istringstream in(syntheticCsv());
  EXPECT_THROW(readForcesCsv(in, "synthetic.csv"), InputError);
}

TEST(PostForces, MissingColumnNamesFileAndColumn) {
  std::istringstream in("time,fx,fy,fz,cd\n0,1,2,3,4\n");
  try {
    readForcesCsv(in, "forces_missing.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("forces_missing.csv"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'cl'"), std::string::npos) << msg;
  }
}

TEST(PostForces, MalformedRowNamesLine) {
  std::istringstream in("time,fx,fy,fz,cd,cl\n0,1,2,3,4,5\n0.1,1,2,abc,4,5\n");
  try {
    readForcesCsv(in, "forces_bad.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("forces_bad.csv:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'fz'"), std::string::npos) << msg;
  }
  std::istringstream shortRow("time,fx,fy,fz,cd,cl\n0,1,2,3,4,5\n0.1,1,2\n");
  try {
    readForcesCsv(shortRow, "forces_short.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forces_short.csv:3"), std::string::npos) << e.what();
  }
}

TEST(PostForces, ReadsFileAndReportsMissingFile) {
  const auto path = std::filesystem::temp_directory_path() / "vrsph_test_post_forces.csv";
  {
    std::ofstream out(path);
    out << "time,fx,fy,fz,cd,cl\n0,1,2,3,4,5\n1,1,2,3,6,7\n";
  }
  const ForceSeries s = readForcesFile(path.string());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(mean(s.cd), 5.0);
  std::filesystem::remove(path);
  EXPECT_THROW(readForcesFile(path.string()), InputError);
}

// A sphere's lift: the transverse force |(fy, fz)| / q, whose direction drifts (the wake plane has
// no fixed orientation) while its magnitude 0.069 + 0.01 sin(2 pi f t) carries the shedding; q
// from fx / cd, with the start-up's rows of zero drag left out of it.
TEST(PostForces, TransverseLiftIsTheMagnitudeAcrossTheDrag) {
  const double q = 0.5 * 3.14159265358979 / 4, f = 0.137;
  ForceSeries s;
  for (double t = 0; t < 200; t += 0.01) {
    const double cd = t < 1 ? 0.0 : 0.656, mag = 0.069 + 0.01 * std::sin(2 * kPi * f * t), phi = 0.003 * t;
    s.time.push_back(t);
    s.cd.push_back(cd), s.fx.push_back(q * cd);
    s.fy.push_back(q * mag * std::cos(phi)), s.fz.push_back(q * mag * std::sin(phi));
    s.cl.push_back(q * mag * std::sin(phi) / q);  // the solver's cl: along z only
  }
  const ForceSeries t = withTransverseLift(s);
  for (std::size_t i = 0; i < t.size(); i += 997)
    EXPECT_NEAR(t.cl[i], 0.069 + 0.01 * std::sin(2 * kPi * f * t.time[i]), 1e-12);
  const ForceStats st = computeStats(trimBefore(t, 50), 1.0, 1.0);
  EXPECT_NEAR(st.clMean, 0.069, 2e-4);  // 20.55 periods: a part period biases the mean by up to 1.6e-4
  ASSERT_TRUE(st.st.has_value());
  EXPECT_NEAR(*st.st, f, 0.01 * f);
  ForceSeries still = s;
  for (double& c : still.cd) c = 0;
  EXPECT_THROW(withTransverseLift(still), InputError);
}

}  // namespace
}  // namespace vrsph::post
