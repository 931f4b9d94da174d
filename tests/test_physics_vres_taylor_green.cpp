// Taylor-Green vortex (examples/taylorgreen2d, Re = 100) with a refined central box, dpratio 2,
// against the analytic decaying field (docs/results/vres.md, section 3): the box's L1 and decay
// errors within 1.5x of the uniform fine run's (the target). The L1 was 1.7-1.9x while the
// buffers held one lattice row more than the rows within buffsizeh h of the interface (rounded up,
// as DualSPHysics does); with the rows within it is 1.02-1.15x (three jittered starts). Every run
// starts from the lattice jittered by 1e-7 dp (case/LatticeJitter.h, one seed): from the perfect lattice
// the uniform coarse run keeps a symmetry that any rounding ends (its L1 0.0112 there, 0.0067-0.0079
// from four jittered starts in either precision), so the comparison would be with a lattice artefact.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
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
  double rate = 0;        // the fitted decay rate b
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
BoxErrors boxErrors(int nx, bool refined, double tEnd, bool lts = false) {
  test::Sim s = test::makeSim(
      "examples/taylorgreen2d/taylorgreen2d.xml",
      [&](CaseDef& c) {
        resolution(c, nx);
        c.lts.active = lts;
        if (!refined) return;
        VresBoxDef b;
        b.dpRatio = 2;
        b.point = make3(kLo, 0, kLo);
        b.size = make3(kHi - kLo, 0, kHi - kLo);
        c.vres.present = true;
        c.vres.boxes.push_back(b);
      },
      [](GeneratedCase& g) { jitterFluid(g, 1e-7, 1); });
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
  BoxErrors e{err / ref, std::abs(rate - exact) / exact, rate};
  std::printf(
      "Taylor-Green nx %d%s at t=%.3f: %zu particles in the box, L1 error %.4g, decay rate %.5f (exact %.5f, "
      "error %.3g)\n",
      nx, refined ? (lts ? " with the refined box, LTS" : " with the refined box") : "", s.time(), n, e.l1,
      rate, exact, e.decayError);
  std::size_t particles = 0;
  for (const auto& sd : s.solver.subdomains) particles += sd->particleCount();
  const std::vector<std::int64_t>& local = s.solver.driver->state().localSteps;
  std::printf("Taylor-Green nx %d%s cost: %zu particles, %lld global steps, local steps", nx,
              refined ? (lts ? " with the refined box, LTS" : " with the refined box") : "", particles,
              static_cast<long long>(s.solver.driver->globalSteps()));
  for (std::int64_t k : local) std::printf(" %lld", static_cast<long long>(k));
  std::printf(", %.1f s wall\n", wall);
  return e;
}

}  // namespace

// One test for both comparisons, so that the uniform-stepping VRes run serves both (each ctest
// test is its own process).
//
// Against the uniform runs: L1 within 1.5x of the fine run's (1.02-1.15x from three jittered
// starts), the decay rate inside the box, fitted over [0, 0.5], within 1.5x of the fine run's error.
//
// Local time stepping: the coarse region steps twice as long as the box (the viscous and sound
// limits both grow with h). Its L1 in the box is 1.13-1.36x uniform stepping's over three starts (the
// LTS issue's 5% is not met, docs/results/lts.md), 1.26-1.39x the fine run's: the test holds it to
// the fine run's 1.5x, the VRes target, and to uniform stepping's 1.5x (a regression bound). The fitted decay
// rates within 0.5% of the exact rate of each other (0.38%). The PST shifting's rate per unit time does not
// depend on the step count (Subdomain::setReferenceStep); written per step, it made the LTS run's L1 1.74x
// uniform stepping's.
TEST(VresTaylorGreen, RefinedBoxAgainstTheUniformRunsAndLocalTimeStepping) {
  const double tEnd = 0.5;
  const BoxErrors coarse = boxErrors(50, false, tEnd);
  const BoxErrors fine = boxErrors(100, false, tEnd);
  const BoxErrors vres = boxErrors(50, true, tEnd);
  const BoxErrors lts = boxErrors(50, true, tEnd, true);
  std::printf("Taylor-Green in the box: VRes L1 %.4g = %.2fx the fine run's, %.2fx the coarse run's\n",
              vres.l1, vres.l1 / fine.l1, vres.l1 / coarse.l1);
  EXPECT_LE(vres.l1, 1.5 * fine.l1);
  EXPECT_LE(vres.decayError, 1.5 * fine.decayError);
  EXPECT_LT(vres.decayError, 0.02);
  const double exact = 8 * kPi * kPi / 100;
  std::printf(
      "Taylor-Green LTS / uniform stepping: L1 %.4f (%.2fx the fine run's), decay rate %.5f / %.5f (%.3f%% "
      "of the "
      "exact rate)\n",
      lts.l1 / vres.l1, lts.l1 / fine.l1, lts.rate, vres.rate, 100 * std::abs(lts.rate - vres.rate) / exact);
  EXPECT_LE(lts.l1, 1.5 * fine.l1);
  EXPECT_LE(lts.l1, 1.5 * vres.l1);  // a regression bound: the 5% is not met
  EXPECT_NEAR(lts.rate, vres.rate, 0.005 * exact);
}
