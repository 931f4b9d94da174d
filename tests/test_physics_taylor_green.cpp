// Taylor-Green vortex at Re = 100 (examples/taylorgreen2d): the velocity amplitude decays as
// exp(-8 pi^2 t / Re). The amplitude is the least-squares projection of the particle velocities on
// the analytic mode, sampled each 0.05 s; the decay rate is the slope of its logarithm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "SimHarness.h"

using namespace vrsph;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct TgResult {
  double decayRate = 0;  // fitted b (positive)
  double l1Error = 0;    // L1 of |u - u_exact| over mean |u_exact| at the end
};

double modeAmplitude(const SnapshotData& p) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.pos[i].x, z = p.pos[i].z;
    const double mu = -std::cos(2 * kPi * x) * std::sin(2 * kPi * z);
    const double mw = std::sin(2 * kPi * x) * std::cos(2 * kPi * z);
    num += p.vel[i].x * mu + p.vel[i].z * mw;
    den += mu * mu + mw * mw;
  }
  return num / den;
}

TgResult runTaylorGreen(int nx, double tEnd) {
  test::Sim s = test::makeSim("examples/taylorgreen2d/taylorgreen2d.xml", [nx](CaseDef& c) {
    c.dp = 1.0 / nx;
    for (GeoCommand& g : c.commands)
      if (g.kind == GeoCommandKind::DrawBox) g.size = make3(1 - c.dp, 0, 1 - c.dp);
  });
  std::vector<double> t{0}, logA{std::log(modeAmplitude(s.snap()))};
  for (int k = 1; k * 0.05 <= tEnd + 1e-9; ++k) {
    s.runTo(k * 0.05);
    t.push_back(s.time());
    logA.push_back(std::log(modeAmplitude(s.snap())));
  }
  // Least-squares slope of log A(t).
  const double n = static_cast<double>(t.size());
  double st = 0, sa = 0, stt = 0, sta = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    st += t[i], sa += logA[i], stt += t[i] * t[i], sta += t[i] * logA[i];
  TgResult r;
  r.decayRate = -(n * sta - st * sa) / (n * stt - st * st);
  const SnapshotData p = s.snap();
  const double amp = std::exp(-8 * kPi * kPi / 100 * s.time());
  double err = 0, ref = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.pos[i].x, z = p.pos[i].z;
    const double ue = -amp * std::cos(2 * kPi * x) * std::sin(2 * kPi * z);
    const double we = amp * std::sin(2 * kPi * x) * std::cos(2 * kPi * z);
    err += std::hypot(p.vel[i].x - ue, p.vel[i].z - we);
    ref += std::hypot(ue, we);
  }
  r.l1Error = err / ref;
  return r;
}

}  // namespace

TEST(TaylorGreen, DecayRateWithin5PercentAtNx50) {
  const double exact = 8 * kPi * kPi / 100;  // 0.7896
  const TgResult r = runTaylorGreen(50, 1.0);
  const double rel = std::fabs(r.decayRate - exact) / exact;
  std::printf("taylor-green nx=50: decay rate %.4f vs %.4f (error %.2f%%), L1 velocity error at t=1 %.2f%%\n",
              r.decayRate, exact, 100 * rel, 100 * r.l1Error);
  EXPECT_LT(rel, 0.05);        // the tolerance: 5% on the decay rate at nx = 50 up to t = 1
  EXPECT_LT(r.l1Error, 0.05);  // and the whole field within 5% (L1) at t = 1
}

// Prints the resolution study of the README (not run by default: ~2 minutes on 2 cores).
TEST(TaylorGreen, DISABLED_ResolutionStudy) {
  const double exact = 8 * kPi * kPi / 100;
  for (int nx : {25, 50, 100}) {
    const TgResult r = runTaylorGreen(nx, 1.0);
    std::printf("taylor-green nx=%d: decay rate %.4f (error %.2f%%), L1 velocity error at t=1 %.2f%%\n", nx,
                r.decayRate, 100 * std::fabs(r.decayRate - exact) / exact, 100 * r.l1Error);
  }
}
