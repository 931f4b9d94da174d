// Tait equation of state: inverse consistency, the gamma = 7 fast path, zero pressure at rho0.
// Rounding tolerances are written for double and scale to freal (tests/FieldPrecision.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "FieldPrecision.h"
#include "physics/Eos.h"

namespace vrsph {
namespace {

constexpr double kRho0 = 1000;

double taitB(double c0, double gamma) {
  return c0 * c0 * kRho0 / gamma;
}

TEST(Eos, DensityInvertsPressure) {
  for (double gamma : {7.0, 1.4}) {
    for (double c0 : {10.0, 60.0}) {
      const double B = taitB(c0, gamma);
      double worst = 0;
      for (int i = 0; i <= 2000; ++i) {
        const double rho = 900 + 0.1 * i;
        const double back = taitDensity(taitPressure(rho, kRho0, B, gamma), kRho0, B, gamma);
        worst = std::fmax(worst, std::fabs(back - rho) / rho);
        // p/B + 1 recovers (rho/rho0)^gamma to ~1e-16 absolute and the root keeps it: 1e-12
        // relative is ~1e4 ulps of margin; a wrong exponent or rho0 is off by far more.
        EXPECT_NEAR(back, rho, test::roundTol(1e-12) * rho) << "gamma " << gamma << " rho " << rho;
      }
      std::printf("gamma %.1f c0 %.0f: max relative round-trip error %.2e\n", gamma, c0, worst);
    }
  }
}

TEST(Eos, FastPathMatchesPow) {
  const double gamma = 7;
  const double B = taitB(30, gamma);
  double worst = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double rho = 900 + 0.1 * i;
    const double fast = taitPressure(rho, kRho0, B, gamma);
    const double slow = B * (std::pow(rho / kRho0, 7.0) - 1);
    // x^7 by multiplications and by pow agree to a few ulps of x^7 ~ 1; near rho0 the
    // subtraction x^7 - 1 cancels, so the bound is 1e-12 relative plus 1e-14 B absolute (~50 ulps
    // of the un-cancelled term B x^7). At rho = 900 or 1100 |p| ~ B, so the relative term rules.
    EXPECT_NEAR(fast, slow, test::roundTol(1e-12) * std::fabs(slow) + test::roundTol(1e-14) * B)
        << "rho " << rho;
    if (std::fabs(slow) > 1e-3 * B) worst = std::fmax(worst, std::fabs(fast - slow) / std::fabs(slow));
  }
  std::printf("gamma 7 fast path vs pow: max relative difference (|p| > 1e-3 B) %.2e\n", worst);
}

TEST(Eos, ZeroPressureAtRestDensity) {
  for (double gamma : {7.0, 1.4}) {
    const double B = taitB(20, gamma);
    // (rho0/rho0)^gamma - 1 is exactly 0 in floating point: no tolerance.
    EXPECT_EQ(taitPressure(kRho0, kRho0, B, gamma), 0.0) << "gamma " << gamma;
    EXPECT_EQ(taitDensity(0.0, kRho0, B, gamma), kRho0) << "gamma " << gamma;
  }
}

TEST(Eos, PressureMonotoneAndSigned) {
  for (double gamma : {7.0, 1.4}) {
    const double B = taitB(20, gamma);
    // Compression gives positive pressure, expansion negative (tension); strictly increasing.
    EXPECT_GT(taitPressure(1001, kRho0, B, gamma), 0.0);
    EXPECT_LT(taitPressure(999, kRho0, B, gamma), 0.0);
    double prev = taitPressure(900, kRho0, B, gamma);
    for (int i = 1; i <= 200; ++i) {
      const double p = taitPressure(900 + i, kRho0, B, gamma);
      EXPECT_GT(p, prev) << "rho " << 900 + i;
      prev = p;
    }
    // Sound speed from the linearisation: dp/drho at rho0 = gamma B / rho0 = c0^2 = 400; central
    // difference with drho = 1e-3 has relative truncation ~1e-8, tolerance 1e-6 relative. A float
    // density resolves 6e-5 at rho0: there the step is 1 (truncation 1e-6) and the rounding of p
    // (an ulp of B over the 2 of the difference, 2e-5 relative) sets 1e-4.
    const bool floatFields = test::kUlpScale > 1;
    const double d = floatFields ? 1.0 : 1e-3;
    const double dpdrho =
        (taitPressure(kRho0 + d, kRho0, B, gamma) - taitPressure(kRho0 - d, kRho0, B, gamma)) / (2 * d);
    EXPECT_NEAR(dpdrho, 400.0, 400.0 * (floatFields ? 1e-4 : 1e-6)) << "gamma " << gamma;
  }
}

}  // namespace
}  // namespace vrsph
