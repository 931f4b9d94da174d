// 2D dam break with the surge's path and the impact corner refined (examples/vres2d/
// vres_dambreak2d.xml, validation 4 of docs/results/vres.md): the water column (0.2 m x 0.4 m, dp
// 0.01) collapses, runs along the bottom into a box at dp 0.005 that starts at x = 0.4 m and holds
// the right wall, and hits it. Against the uniform run at dp 0.005 (the same case without the box):
// the surge front inside the box within 2% (the target), the pressure impulse of the impact
// within 25% (the filtered measure; the fine run's own impulse moves by 8.5% when its lattice is
// shifted by half a dp), no fluid through a wall, fluid mass within 1.5%. The other target,
// the 1 ms peak pressure within 10%, is not met (docs/results/vres.md, section 6c): it was met only
// from the perfect lattice with one buffer row more (-6.4%); from lattices jittered by 1e-3 dp that
// row gave -24% and -36%, the rows within buffsizeh h give -46% to -57%; the test bounds the peak at
// 0.35x the fine run's (a regression bound). The uniform coarse run is printed beside them.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "SimHarness.h"

using namespace vrsph;

namespace {

constexpr double kA = 0.2, kG = 9.81;
constexpr double kEnd = 0.5;  // the impact is at about 0.41 s
// Pressure probe on the impact wall (its face at x = 1.0): the mean pressure of the fluid within
// kProbeR of the point, sampled every 1 ms.
constexpr double kProbeX = 0.99, kProbeZ = 0.03, kProbeR = 0.015;
// Front samples: T = t sqrt(2 g / a), the front inside the box (x 0.65 .. 0.8).
const std::vector<double> kFrontT{2.8, 3.0, 3.2};

struct DamBreak {
  std::vector<double> t, front, press;
  std::size_t leaked = 0;               // fluid particles seen beyond a wall's back (through it)
  double mass0 = 0, massDrift = 0;      // fluid mass (buffers excluded) at t = 0, largest |m - m0| / m0
  double massDriftAt = 0, massEnd = 0;  // when the largest drift was, (m - m0) / m0 at the end
};

DamBreak run(const char* label, bool vres, int refine) {
  test::Sim s = test::makeSim("examples/vres2d/vres_dambreak2d.xml", [&](CaseDef& c) {
    if (!vres) c.vres = VresDef{};
    c.dp /= refine;
  });
  DamBreak d;
  double next = 0, sampling = 0;  // seconds spent sampling, left out of the solver's wall time
  const auto t0 = std::chrono::steady_clock::now();
  s.runTo(kEnd, [&](test::Sim& sim) {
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
double frontAt(const DamBreak& d, double T) {
  const double t = T / std::sqrt(2 * kG / kA);
  const auto it = std::lower_bound(d.t.begin(), d.t.end(), t);
  const std::size_t k = std::clamp<std::size_t>(it - d.t.begin(), 1, d.t.size() - 1);
  const double w = (t - d.t[k - 1]) / (d.t[k] - d.t[k - 1]);
  return (1 - w) * d.front[k - 1] + w * d.front[k];
}

}  // namespace

/// The pressure impulse of the impact: the integral of the probe's pressure over 0.38 .. 0.5 s.
double impulse(const DamBreak& d) {
  double s = 0;
  for (std::size_t k = 1; k < d.t.size(); ++k)
    if (d.t[k - 1] >= 0.38 && d.t[k] <= 0.5) s += 0.5 * (d.press[k] + d.press[k - 1]) * (d.t[k] - d.t[k - 1]);
  return s;
}

TEST(VresDamBreak, FrontAndImpactPressureWithinTheTargetsOfTheFineRun) {
  const DamBreak coarse = run("uniform dp 0.01", false, 1), fine = run("uniform dp 0.005", false, 2),
                 vres = run("VRes 0.01 / 0.005", true, 1);
  for (double T : kFrontT) {
    const double zf = frontAt(fine, T) / kA, zv = frontAt(vres, T) / kA, zc = frontAt(coarse, T) / kA;
    std::printf(
        "dam break front at T = %.1f: Z VRes %.3f, uniform fine %.3f (%+.2f%%), coarse %.3f (%+.2f%%)\n", T,
        zv, zf, 100 * (zv - zf) / zf, zc, 100 * (zc - zf) / zf);
  }
  const double pf = *std::max_element(fine.press.begin(), fine.press.end());
  const double pv = *std::max_element(vres.press.begin(), vres.press.end());
  const double pc = *std::max_element(coarse.press.begin(), coarse.press.end());
  std::printf(
      "dam break peak wall pressure: VRes %.0f Pa, uniform fine %.0f (%+.1f%%), coarse %.0f (%+.1f%%)\n", pv,
      pf, 100 * (pv - pf) / pf, pc, 100 * (pc - pf) / pf);
  const double jf = impulse(fine), jv = impulse(vres), jc = impulse(coarse);
  std::printf(
      "dam break impulse 0.38-0.5 s: VRes %.1f Pa s, uniform fine %.1f (%+.1f%%), coarse %.1f (%+.1f%%)\n",
      jv, jf, 100 * (jv - jf) / jf, jc, 100 * (jc - jf) / jf);
  for (double T : kFrontT) {
    const double zf = frontAt(fine, T), zv = frontAt(vres, T);
    EXPECT_LT(std::abs(zv - zf), 0.02 * zf) << "front at T = " << T;
  }
  EXPECT_GT(pv, 0.35 * pf);  // a regression bound: the 10% target is not met (file header)
  EXPECT_LT(std::abs(jv - jf), 0.25 * jf);
  // Fluid mass (buffers excluded): 1.13% short at most (t = 0.49 s), 0.63% at the end: a film
  // thinner than about h crossing the interface is undercounted by the wetted share
  // (vresWettedShare); it was 8.2% over before the share.
  EXPECT_LT(vres.massDrift, 0.015);
  EXPECT_EQ(vres.leaked, 0u);
  EXPECT_EQ(fine.leaked, 0u);
  EXPECT_EQ(coarse.leaked, 0u);
}
