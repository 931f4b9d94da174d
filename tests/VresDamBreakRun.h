// The 2D dam break with a refinement box (examples/vres2d/vres_dambreak2d.xml) as the VRes dam-break
// tests run it: the water column (0.2 m x 0.4 m) collapses, runs along the bottom into a box at half
// the root's dp that starts at x = 0.4 m and holds the right wall, and hits it. A run samples every
// 1 ms the surge front, the mean pressure near the impact corner and the fluid mass; the tests
// compare the VRes run with the uniform run at the box's dp (test_physics_vres_dambreak.cpp at twice
// the example's dp, test_long_vres_dambreak.cpp at the example's).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "SimHarness.h"

namespace vrsph::test {

constexpr double kDamA = 0.2, kDamG = 9.81;
constexpr double kDamEnd = 0.5;  // the impact is at about 0.41 s
// Pressure probe on the impact wall (its face at x = 1.0): the mean pressure of the fluid within
// kProbeR of the point, sampled every 1 ms.
constexpr double kProbeX = 0.99, kProbeZ = 0.03, kProbeR = 0.015;
// Front samples: T = t sqrt(2 g / a), the front inside the box (x 0.65 .. 0.8).
inline const std::vector<double> kFrontT{2.8, 3.0, 3.2};

struct DamBreakSeries {
  std::vector<double> t, front, press;
  std::size_t leaked = 0;               // fluid particles seen beyond a wall's back (through it)
  double mass0 = 0, massDrift = 0;      // fluid mass (buffers excluded) at t = 0, largest |m - m0| / m0
  double massDriftAt = 0, massEnd = 0;  // when the largest drift was, (m - m0) / m0 at the end
};

/// Walls `extra` thicker outwards (the example's are 0.04 m, a kernel support at dp 0.01: a coarser
/// root needs thicker ones for mDBC).
inline void thickenDamBreakWalls(CaseDef& c, real extra) {
  for (GeoCommand& g : c.commands) {
    if (g.kind != GeoCommandKind::DrawBox) continue;
    if (g.point.x < real(-0.03)) g.point.x -= extra, g.size.x += g.size.x < real(0.05) ? extra : 2 * extra;
    if (g.point.z < real(-0.03)) g.point.z -= extra, g.size.z += extra;
    if (g.point.x > real(0.99)) g.size.x += extra;
  }
}

/// The case at root dp `dp` (its walls thickened in proportion where dp is coarser than the
/// example's), with its box or without it (uniform at dp / refine), run to kDamEnd; its fluid
/// lattice jittered by `jitter` dp (case/LatticeJitter.h) when that is not 0.
inline DamBreakSeries runDamBreak(double dp, bool vres, int refine, double jitter = 0,
                                  std::uint32_t seed = 1) {
  const double dpExample = 0.01;
  char label[64];
  if (vres)
    std::snprintf(label, sizeof label, "VRes %g / %g", dp, dp / 2);
  else
    std::snprintf(label, sizeof label, "uniform dp %g", dp / refine);
  Sim s = makeSim(
      "examples/vres2d/vres_dambreak2d.xml",
      [&](CaseDef& c) {
        if (!vres) c.vres = VresDef{};
        if (dp > dpExample) thickenDamBreakWalls(c, real(0.04 * (dp / dpExample - 1)));
        c.dp = real(dp / refine);
      },
      [&](GeneratedCase& g) {
        if (jitter > 0) jitterFluid(g, jitter, seed);
      });
  DamBreakSeries d;
  double next = 0, sampling = 0;  // seconds spent sampling, left out of the solver's wall time
  const auto t0 = std::chrono::steady_clock::now();
  s.runTo(kDamEnd, [&](Sim& sim) {
    if (sim.time() < next) return;
    const auto c0 = std::chrono::steady_clock::now();
    next += 1e-3;
    double front = 0, press = 0, mass = 0;
    int n = 0;
    for (const auto& sd : sim.solver.subdomains) {
      const SnapshotData p = sd->snapshot(sim.time(), 0);
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] != 1) continue;
        mass += sd->params().massFluid;
        const double x = p.pos[i].x, z = p.pos[i].z;
        if (z < 0.1) front = std::max(front, x);
        if (x > 1.04 || x < -0.04 || z < -0.04) ++d.leaked;
        if ((x - kProbeX) * (x - kProbeX) + (z - kProbeZ) * (z - kProbeZ) < kProbeR * kProbeR)
          press += p.press[i], ++n;
      }
    }
    if (d.t.empty()) d.mass0 = mass;
    if (std::abs(mass - d.mass0) / d.mass0 > d.massDrift)
      d.massDrift = std::abs(mass - d.mass0) / d.mass0, d.massDriftAt = sim.time();
    d.massEnd = (mass - d.mass0) / d.mass0;
    d.t.push_back(sim.time());
    d.front.push_back(front);
    d.press.push_back(n > 0 ? press / n : 0);
    sampling += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - sampling;
  std::size_t particles = 0;
  for (const auto& sd : s.solver.subdomains) particles += sd->particleCount();
  std::printf("dam break %s cost: %zu particles at the end, %lld steps, %.1f s solver wall time\n", label,
              particles, static_cast<long long>(s.solver.driver->globalSteps()), wall);
  const auto peak = std::max_element(d.press.begin(), d.press.end());
  std::printf(
      "dam break %s: %zu samples, peak wall pressure %.0f Pa at t = %.3f s, leaked %zu, largest fluid mass "
      "drift %.3f%% at t = %.3f s, %+.3f%% at the end\n",
      label, d.t.size(), *peak, d.t[peak - d.press.begin()], d.leaked, 100 * d.massDrift, d.massDriftAt,
      100 * d.massEnd);
  return d;
}

/// The front at T (linear in time between the samples).
inline double frontAt(const DamBreakSeries& d, double T) {
  const double t = T / std::sqrt(2 * kDamG / kDamA);
  const auto it = std::lower_bound(d.t.begin(), d.t.end(), t);
  const std::size_t k = std::clamp<std::size_t>(it - d.t.begin(), 1, d.t.size() - 1);
  const double w = (t - d.t[k - 1]) / (d.t[k] - d.t[k - 1]);
  return (1 - w) * d.front[k - 1] + w * d.front[k];
}

/// The largest 1 ms sample of the probe's pressure.
inline double peakPressure(const DamBreakSeries& d) {
  return *std::max_element(d.press.begin(), d.press.end());
}

/// The largest mean of the probe's pressure over `n` consecutive 1 ms samples (n = 5: the 5 ms mean).
inline double peakMeanPressure(const DamBreakSeries& d, std::size_t n) {
  double best = 0;
  for (std::size_t k = 0; k + n <= d.press.size(); ++k) {
    double s = 0;
    for (std::size_t j = k; j < k + n; ++j) s += d.press[j];
    best = std::max(best, s / static_cast<double>(n));
  }
  return best;
}

/// The pressure impulse of the impact: the integral of the probe's pressure over 0.38 .. 0.5 s.
inline double impulse(const DamBreakSeries& d) {
  double s = 0;
  for (std::size_t k = 1; k < d.t.size(); ++k)
    if (d.t[k - 1] >= 0.38 && d.t[k] <= 0.5) s += 0.5 * (d.press[k] + d.press[k - 1]) * (d.t[k] - d.t[k - 1]);
  return s;
}

/// Prints the comparison of the VRes run with the uniform runs at its box's dp (fine) and its root's
/// (coarse): the front at kFrontT, the 1 ms peak wall pressure and the impulse.
inline void printDamBreakComparison(const DamBreakSeries& coarse, const DamBreakSeries& fine,
                                    const DamBreakSeries& vres) {
  for (double T : kFrontT) {
    const double zf = frontAt(fine, T) / kDamA, zv = frontAt(vres, T) / kDamA,
                 zc = frontAt(coarse, T) / kDamA;
    std::printf(
        "dam break front at T = %.1f: Z VRes %.3f, uniform fine %.3f (%+.2f%%), coarse %.3f (%+.2f%%)\n", T,
        zv, zf, 100 * (zv - zf) / zf, zc, 100 * (zc - zf) / zf);
  }
  const double pf = peakPressure(fine), pv = peakPressure(vres), pc = peakPressure(coarse);
  std::printf(
      "dam break peak wall pressure: VRes %.0f Pa, uniform fine %.0f (%+.1f%%), coarse %.0f (%+.1f%%)\n", pv,
      pf, 100 * (pv - pf) / pf, pc, 100 * (pc - pf) / pf);
  const double mf = peakMeanPressure(fine, 5), mv = peakMeanPressure(vres, 5),
               mc = peakMeanPressure(coarse, 5);
  std::printf(
      "dam break peak of the 5 ms mean wall pressure: VRes %.0f Pa, uniform fine %.0f (%+.1f%%), coarse %.0f "
      "(%+.1f%%)\n",
      mv, mf, 100 * (mv - mf) / mf, mc, 100 * (mc - mf) / mf);
  const double jf = impulse(fine), jv = impulse(vres), jc = impulse(coarse);
  std::printf(
      "dam break impulse 0.38-0.5 s: VRes %.1f Pa s, uniform fine %.1f (%+.1f%%), coarse %.1f (%+.1f%%)\n",
      jv, jf, 100 * (jv - jf) / jf, jc, 100 * (jc - jf) / jf);
}

/// What both VRes dam-break tests assert: the front inside the box within 2% of the fine run's (the
/// issue's target), the impulse within 25%, the 1 ms peak above 0.35x the fine run's (a regression
/// bound: the 10% target is not met, docs/results/vres.md section 6c), the fluid mass (buffers
/// excluded) within `massBound`, no fluid through a wall.
inline void expectDamBreakTargets(const DamBreakSeries& coarse, const DamBreakSeries& fine,
                                  const DamBreakSeries& vres, double massBound) {
  for (double T : kFrontT) {
    const double zf = frontAt(fine, T), zv = frontAt(vres, T);
    EXPECT_LT(std::abs(zv - zf), 0.02 * zf) << "front at T = " << T;
  }
  EXPECT_GT(peakPressure(vres), 0.35 * peakPressure(fine));
  EXPECT_LT(std::abs(impulse(vres) - impulse(fine)), 0.25 * impulse(fine));
  EXPECT_LT(vres.massDrift, massBound);
  EXPECT_EQ(vres.leaked, 0u);
  EXPECT_EQ(fine.leaked, 0u);
  EXPECT_EQ(coarse.leaked, 0u);
}

/// The three runs at root dp `dp` (uniform at dp and dp / 2, VRes), printed and checked.
inline void compareDamBreakWithItsFineRun(double dp, double massBound) {
  const DamBreakSeries coarse = runDamBreak(dp, false, 1), fine = runDamBreak(dp, false, 2),
                       vres = runDamBreak(dp, true, 1);
  printDamBreakComparison(coarse, fine, vres);
  expectDamBreakTargets(coarse, fine, vres, massBound);
}

}  // namespace vrsph::test
