// Taylor-Green vortex (examples/taylorgreen2d, Re = 100) with a refined central box, dpratio 2:
// inside the box the velocity error against the analytic decaying field and the error of the
// fitted decay rate must be those of the uniform fine run (within 1.5x), the velocity error below
// the uniform coarse run's (docs/results/vres.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "SimHarness.h"

using namespace vrsph;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLo = 0.3, kHi = 0.7;  // the box, as given (it snaps to 0.29 .. 0.71)

void resolution(CaseDef& c, int nx) {
  c.dp = 1.0 / nx;
  for (GeoCommand& g : c.commands)
    if (g.kind == GeoCommandKind::DrawBox) g.size = make3(1 - c.dp, 0, 1 - c.dp);
}

struct BoxErrors {
  double l1 = 0;          // L1 of |u - u_exact| over the mean |u_exact| at the end
  double decayError = 0;  // |b - b_exact| / b_exact of the fitted decay rate
};

/// Amplitude of the analytic mode in the velocities of the fluid particles inside the box.
double boxAmplitude(test::Sim& s) {
  double num = 0, den = 0;
  for (const auto& sd : s.solver.subdomains) {
    const SnapshotData p = sd->snapshot(s.time(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = p.pos[i].x, z = p.pos[i].z;
      if (p.type[i] != 1 || x < kLo || x > kHi || z < kLo || z > kHi) continue;
      const double mu = -std::cos(2 * kPi * x) * std::sin(2 * kPi * z);
      const double mw = std::sin(2 * kPi * x) * std::cos(2 * kPi * z);
      num += p.vel[i].x * mu + p.vel[i].z * mw;
      den += mu * mu + mw * mw;
    }
  }
  return num / den;
}

/// Errors inside the box: L1 at the end, and the decay rate fitted to the box's mode amplitude
/// sampled every 0.05 s.
BoxErrors boxErrors(int nx, bool refined, double tEnd) {
  test::Sim s = test::makeSim("examples/taylorgreen2d/taylorgreen2d.xml", [&](CaseDef& c) {
    resolution(c, nx);
    if (!refined) return;
    VresBoxDef b;
    b.dpRatio = 2;
    b.point = make3(kLo, 0, kLo);
    b.size = make3(kHi - kLo, 0, kHi - kLo);
    c.vres.present = true;
    c.vres.boxes.push_back(b);
  });
  std::vector<double> t{0}, logA{std::log(boxAmplitude(s))};
  double wall = 0;  // the solver's, sampling left out
  for (int k = 1; k * 0.05 <= tEnd + 1e-9; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    s.runTo(k * 0.05);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.push_back(s.time());
    logA.push_back(std::log(boxAmplitude(s)));
  }
  const double nt = static_cast<double>(t.size());
  double st = 0, sa = 0, stt = 0, sta = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    st += t[i], sa += logA[i], stt += t[i] * t[i], sta += t[i] * logA[i];
  const double rate = -(nt * sta - st * sa) / (nt * stt - st * st), exact = 8 * kPi * kPi / 100;
  const double amp = std::exp(-8 * kPi * kPi / 100 * s.time());
  double err = 0, ref = 0;
  std::size_t n = 0;
  for (const auto& sd : s.solver.subdomains) {
    const SnapshotData p = sd->snapshot(s.time(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = p.pos[i].x, z = p.pos[i].z;
      if (p.type[i] != 1 || x < kLo || x > kHi || z < kLo || z > kHi) continue;
      const double ue = -amp * std::cos(2 * kPi * x) * std::sin(2 * kPi * z);
      const double we = amp * std::sin(2 * kPi * x) * std::cos(2 * kPi * z);
      err += std::hypot(p.vel[i].x - ue, p.vel[i].z - we);
      ref += std::hypot(ue, we);
      ++n;
    }
  }
  BoxErrors e{err / ref, std::abs(rate - exact) / exact};
  std::printf(
      "Taylor-Green nx %d%s at t=%.3f: %zu particles in the box, L1 error %.4g, decay rate %.5f (exact %.5f, "
      "error %.3g)\n",
      nx, refined ? " with the refined box" : "", s.time(), n, e.l1, rate, exact, e.decayError);
  std::size_t particles = 0;
  for (const auto& sd : s.solver.subdomains) particles += sd->particleCount();
  std::printf("Taylor-Green nx %d%s cost: %zu particles, %lld steps, %.1f s wall\n", nx,
              refined ? " with the refined box" : "", particles,
              static_cast<long long>(s.solver.driver->globalSteps()), wall);
  return e;
}

}  // namespace

TEST(VresTaylorGreen, RefinedBoxErrorIsTheFineRunsError) {
  const double tEnd = 0.5;
  const BoxErrors coarse = boxErrors(50, false, tEnd);
  const BoxErrors fine = boxErrors(100, false, tEnd);
  const BoxErrors vres = boxErrors(50, true, tEnd);
  EXPECT_LT(vres.l1, coarse.l1);
  EXPECT_LE(vres.l1, 1.5 * fine.l1);
  // The decay rate inside the box, fitted over [0, 0.5]: within 1.5x of the fine run's error
  // (1.3% when measured; the coarse run's was 0.1%: over this window the fit sees the start-up).
  EXPECT_LE(vres.decayError, 1.5 * fine.decayError);
  EXPECT_LT(vres.decayError, 0.02);
}
