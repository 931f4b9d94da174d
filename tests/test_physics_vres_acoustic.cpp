// An acoustic pulse crossing a variable-resolution interface (docs/results/vres.md, validation 5).
// A periodic channel 2 m x 0.5 m (x-z) of still water-like fluid (rho0 1, c0 10), dp 0.01, with a
// refined box (dpratio 2) at x 0.8 .. 1.2, z 0.1 .. 0.4; a right-going plane pulse
// rho' = A exp(-(x - x0)^2 / (2 s^2)), u = c0 rho' / rho0, starts at x0 = 0.4. Both sides have the
// same c0 and rho0, so the physical reflection is zero: whatever comes back to a probe upstream
// of the box (x = 0.55, the root's fluid facing the box) after the incident pulse has passed, and
// before the pulse comes round the period, is the interface's. It is measured as the largest
// |rho'_vres - rho'_uniform| there, the uniform coarse run being the same case without the box (so
// the numerical dispersion and damping of the pulse cancel), against the incident amplitude at
// the probe. Target: below 5%.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "SimHarness.h"

using namespace vrsph;

namespace {

constexpr real kDp = real(0.01), kLength = 2, kHeight = real(0.5);
constexpr double kAmp = 1e-3, kX0 = 0.4, kSigma = 0.06, kC0 = 10, kRho0 = 1;
constexpr double kProbeX = 0.55, kProbeZ0 = 0.15, kProbeZ1 = 0.35;
// The incident pulse is past the probe (3 sigma) by (kProbeX - kX0 + 3 kSigma) / c0 = 0.033 s; it
// reaches the box at 0.04 - 0.018 s; it comes round the period to the probe at 0.21 - 0.018 s.
constexpr double kIncidentEnd = 0.034, kWindowEnd = 0.19;

struct Signal {
  std::vector<double> t, rho;  // mean rho - rho0 of the root's fluid in the probe strip
};

Signal runPulse(bool refined) {
  CaseDef c = readCaseXml(test::sourcePath("examples/vres2d/vres_periodic2d.xml"));
  c.dp = kDp;
  c.pointMax = make3(kLength, 0, kHeight);
  for (GeoCommand& g : c.commands)
    if (g.kind == GeoCommandKind::DrawBox) g.size = make3(kLength - kDp, 0, kHeight - kDp);
  c.initials.velocities.clear();
  c.params.visco = real(1e-5);  // laminar: nearly inviscid over the run
  c.vres.boxes[0].point = make3(0.8, 0, 0.1);
  c.vres.boxes[0].size = make3(0.4, 0, 0.3);
  if (!refined) c.vres = VresDef{};
  GeneratedCase g = generateCase(c);
  for (SubdomainDef& sd : g.subdomains) {
    ParticleSet& p = sd.particles;
    for (std::size_t i = p.nBound; i < p.size(); ++i) {
      const double d = p.pos[i].x - kX0;
      const double r = kAmp * std::exp(-d * d / (2 * kSigma * kSigma));
      p.rho[i] = real(kRho0 + r);
      p.vel[i] = make3(kC0 * r / kRho0, 0, 0);
    }
  }
  Solver s = test::testOnGpu() ? makeGpuSolver(c, g) : makeCpuSolver(c, g);
  Signal sig;
  double nextSample = 0;
  while (s.driver->time() < kWindowEnd) {
    s.driver->advance();
    if (s.driver->time() < nextSample) continue;
    nextSample += 0.001;
    const SnapshotData d = s.subdomains.front()->snapshot(s.driver->time(), 0);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (d.type[i] != 1 || std::abs(d.pos[i].x - kProbeX) > 0.6 * kDp) continue;
      if (d.pos[i].z < kProbeZ0 || d.pos[i].z > kProbeZ1) continue;
      sum += d.rho[i] - kRho0, ++n;
    }
    sig.t.push_back(s.driver->time());
    sig.rho.push_back(n > 0 ? sum / n : 0);
  }
  return sig;
}

}  // namespace

TEST(VresAcoustic, PulseCrossingTheInterfaceReflectsLessThanFivePercent) {
  const Signal u = runPulse(false), v = runPulse(true);
  ASSERT_EQ(u.t.size(), v.t.size());
  double incident = 0, reflected = 0, reflectedAt = 0, baseline = 0;
  for (std::size_t k = 0; k < u.t.size(); ++k) {
    if (u.t[k] <= kIncidentEnd) {
      incident = std::max(incident, std::abs(u.rho[k]));
      continue;
    }
    baseline = std::max(baseline, std::abs(u.rho[k]));  // what the uniform run leaves at the probe
    const double r = std::abs(v.rho[k] - u.rho[k]);
    if (r > reflected) reflected = r, reflectedAt = u.t[k];
  }
  std::printf(
      "acoustic pulse: incident amplitude at the probe %.4g (of %.4g), reflected %.4g at t=%.3f s: %.2f%% "
      "(uniform run's residual there %.2f%%)\n",
      incident, kAmp, reflected, reflectedAt, 100 * reflected / incident, 100 * baseline / incident);
  EXPECT_GT(incident, 0.8 * kAmp);  // the pulse did reach the probe intact
  EXPECT_LT(reflected / incident, 0.05);
}
