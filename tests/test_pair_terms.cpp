// Two-particle checks of the WCSPH pair terms (PairTerms.h): signs, symmetries, vanishing cases.
// Rounding tolerances are written for double and scale to freal (tests/FieldPrecision.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "FieldPrecision.h"
#include "physics/Eos.h"
#include "physics/Features.h"
#include "physics/Kernels.h"
#include "physics/PairTerms.h"
#include "physics/SimParams.h"

namespace vrsph {
namespace {

using FNone = Features<KernelType::Wendland, ViscoType::None, DensityDiffusionType::None, false>;
using FArt = Features<KernelType::Wendland, ViscoType::Artificial, DensityDiffusionType::None, false>;
using FLam = Features<KernelType::Wendland, ViscoType::Laminar, DensityDiffusionType::None, false>;
using FMol = Features<KernelType::Wendland, ViscoType::None, DensityDiffusionType::Molteni, false>;
using FFou = Features<KernelType::Wendland, ViscoType::None, DensityDiffusionType::Fourtakas, false>;
using FCubic = Features<KernelType::Cubic, ViscoType::None, DensityDiffusionType::None, false>;

SimParams makeParams() {
  SimParams p;
  p.dim = 3;
  p.dp = 0.01;
  p.h = 1.2 * std::sqrt(3.0) * p.dp;
  p.support = 2 * p.h;
  p.kernelNorm = Kernel<KernelType::Wendland>::norm(3, p.h);
  p.rho0 = 1000;
  p.gamma = 7;
  p.c0 = 20;
  p.B = p.c0 * p.c0 * p.rho0 / p.gamma;
  p.gravity = makeF3(0, 0, -9.81);
  p.massFluid = p.rho0 * p.dp * p.dp * p.dp;
  p.alpha = 0.01;
  p.nu = 1e-6;
  p.eta2 = 0.01 * p.h * p.h;
  p.ddtCoef = 2 * 0.1 * p.h * p.c0;
  return withReciprocals(p);
}

PairSide side(const SimParams& p, Freal3 vel, freal rho) {
  return PairSide{vel, rho, taitPressure(rho, p.rho0, p.B, p.gamma), p.massFluid,
                  vel};  // fluid: viscVel = vel
}

/// Sums of a from b and of b from a.
template <class F>
void both(const SimParams& p, Freal3 ra, Freal3 rb, const PairSide& a, const PairSide& b, FluidSums& sa,
          FluidSums& sb) {
  const Freal3 rab = ra - rb;
  fluidPair<F, false>(p, rab, norm2(rab), a, b, sa);
  fluidPair<F, false>(p, -rab, norm2(rab), b, a, sb);
}

TEST(PairTerms, PressureAntisymmetricAndRepulsive) {
  const SimParams p = makeParams();
  const Freal3 ra = makeF3(0.003, -0.004, 0.011), rb = makeF3(0.0, 0.001, 0.0);  // r ~ 0.013 < 2h
  // Equal masses, different pressures: the symmetric form still gives equal and opposite forces.
  for (double rhoB : {1000.0, 1003.0, 1010.0}) {
    const PairSide a = side(p, Freal3{}, 1005), b = side(p, Freal3{}, rhoB);
    FluidSums sa, sb;
    both<FNone>(p, ra, rb, a, b, sa, sb);
    // m_a a_a = -m_b a_b with equal masses and the (p_a + p_b)/(rho_a rho_b) form; the two sides
    // evaluate the same products in the same order up to the sign of rab: 1e-14 relative.
    const double mag = norm(sa.ace);
    ASSERT_GT(mag, 0.0);
    EXPECT_NEAR(sa.ace.x, -sb.ace.x, test::roundTol(1e-14) * mag);
    EXPECT_NEAR(sa.ace.y, -sb.ace.y, test::roundTol(1e-14) * mag);
    EXPECT_NEAR(sa.ace.z, -sb.ace.z, test::roundTol(1e-14) * mag);
    // Positive pressures push a away from b: along +rab, and parallel to it (cosine 1 to 1e-14).
    const Freal3 rab = ra - rb;
    EXPECT_NEAR(dot(sa.ace, rab) / (mag * norm(rab)), 1.0, test::roundTol(1e-14)) << "rhoB " << rhoB;
  }
  // Negative pressure (tension) attracts.
  FluidSums sa, sb;
  both<FNone>(p, ra, rb, side(p, Freal3{}, 995), side(p, Freal3{}, 996), sa, sb);
  EXPECT_LT(dot(sa.ace, ra - rb), 0.0);
}

TEST(PairTerms, PressureMagnitude) {
  // The Wendland gradient by hand: grad W = -5 aD/h^2 (1 - q/2)^3 r_ab, acc = -m (pa+pb)/(ra rb) grad W.
  // Same formula evaluated independently: 1e-13 relative.
  const SimParams p = makeParams();
  const Freal3 rab = makeF3(0.012, 0, 0);
  const PairSide a = side(p, Freal3{}, 1004), b = side(p, Freal3{}, 1002);
  FluidSums s;
  fluidPair<FNone, false>(p, rab, norm2(rab), a, b, s);
  const double q = 0.012 / p.h;
  const double t = 1 - 0.5 * q;
  const double fac = -5 * p.kernelNorm / (p.h * p.h) * t * t * t;
  const double want = -p.massFluid * (a.press + b.press) / (a.rho * b.rho) * fac * 0.012;
  EXPECT_NEAR(s.ace.x, want, test::roundTol(1e-13) * std::fabs(want));
  // The cubic kernel goes through the same code with its own gradient.
  SimParams pc = p;
  pc.kernelNorm = Kernel<KernelType::Cubic>::norm(3, p.h);
  pc = withReciprocals(pc);
  FluidSums sc;
  fluidPair<FCubic, false>(pc, rab, norm2(rab), a, b, sc);
  const double facC = Kernel<KernelType::Cubic>::gradFactor(q, p.h, pc.kernelNorm);
  const double wantC = -p.massFluid * (a.press + b.press) / (a.rho * b.rho) * facC * 0.012;
  EXPECT_NEAR(sc.ace.x, wantC, test::roundTol(1e-13) * std::fabs(wantC));
}

TEST(PairTerms, ArtificialViscosity) {
  const SimParams p = makeParams();
  const Freal3 ra = makeF3(0.01, 0.002, -0.003), rb = makeF3(0, 0, 0);
  const Freal3 rab = ra - rb;
  const freal rho = 1002;
  for (double sgn : {1.0, -1.0}) {
    // sgn > 0: separating (v_ab . r_ab > 0); sgn < 0: approaching.
    const Freal3 va = (sgn * 0.5) * rab * (1 / norm(rab)) + makeF3(0, 0.1, 0), vb = makeF3(0, 0.1, 0);
    const PairSide a = side(p, va, rho), b = side(p, vb, rho);
    FluidSums sNone, sArt;
    fluidPair<FNone, false>(p, rab, norm2(rab), a, b, sNone);
    fluidPair<FArt, false>(p, rab, norm2(rab), a, b, sArt);
    const Freal3 visc = sArt.ace - sNone.ace;
    if (sgn > 0) {
      // Separating: the term is switched off, so the sums are bit-identical.
      EXPECT_EQ(visc.x, 0.0);
      EXPECT_EQ(visc.y, 0.0);
      EXPECT_EQ(visc.z, 0.0);
    } else {
      // Approaching: it decelerates the approach (opposes v_ab) and acts along r_ab.
      EXPECT_LT(dot(visc, va - vb), 0.0);
      EXPECT_GT(dot(visc, rab), 0.0);
      EXPECT_GT(norm(visc), 1e-6 * norm(sNone.ace));  // not negligible: the test can see it
    }
    // The time-step criterion sees |h v.r/(r^2 + eta^2)| in both cases (1e-14 relative).
    const double mu = std::fabs(p.h * dot(va - vb, rab) / (norm2(rab) + p.eta2));
    EXPECT_NEAR(sArt.viscDt, mu, test::roundTol(1e-14) * mu);
  }
}

TEST(PairTerms, LaminarViscosityOpposesRelativeVelocity) {
  const SimParams p = makeParams();
  const Freal3 rab = makeF3(0.004, 0.009, -0.002);
  const freal rho = 1000;  // p = 0: the sum is the viscous term alone
  for (const Freal3 vab : {makeF3(0.1, 0, 0), makeF3(0, -0.3, 0.2), makeF3(0.05, 0.05, 0.05)}) {
    const PairSide a = side(p, vab, rho), b = side(p, Freal3{}, rho);
    FluidSums s;
    fluidPair<FLam, false>(p, rab, norm2(rab), a, b, s);
    // Exactly antiparallel to v_ab (Morris form acts along v_ab): cosine -1 to 1e-14.
    EXPECT_NEAR(dot(s.ace, vab) / (norm(s.ace) * norm(vab)), -1.0, test::roundTol(1e-14));
    // Magnitude 4 nu m |fac| r^2 / ((rho_a + rho_b)(r^2 + eta^2)) |v_ab|, 1e-13 relative.
    const double r2 = norm2(rab);
    const double fac = Kernel<KernelType::Wendland>::gradFactor(std::sqrt(r2) / p.h, p.h, p.kernelNorm);
    const double want = 4 * p.nu * p.massFluid * std::fabs(fac) * r2 / (2 * rho * (r2 + p.eta2)) * norm(vab);
    EXPECT_NEAR(norm(s.ace), want, test::roundTol(1e-13) * want);
  }
}

TEST(PairTerms, ContinuityPositiveWhenApproaching) {
  const SimParams p = makeParams();
  const Freal3 rab = makeF3(0.008, 0.0, 0.006);
  const PairSide b = side(p, Freal3{}, 1000);
  FluidSums sIn, sOut, sSide;
  fluidPair<FNone, false>(p, rab, norm2(rab), side(p, -0.2 * rab, 1000), b, sIn);         // approaching
  fluidPair<FNone, false>(p, rab, norm2(rab), side(p, 0.2 * rab, 1000), b, sOut);         // separating
  fluidPair<FNone, false>(p, rab, norm2(rab), side(p, makeF3(0, 1, 0), 1000), b, sSide);  // v_ab _|_ r_ab
  EXPECT_GT(sIn.drho, 0.0);
  EXPECT_LT(sOut.drho, 0.0);
  // Symmetric speeds give opposite rates (same products, sign of v only): 1e-14 relative.
  EXPECT_NEAR(sIn.drho, -sOut.drho, test::roundTol(1e-14) * std::fabs(sIn.drho));
  // Perpendicular relative velocity: v_ab . r_ab = 0 exactly here, so no density change.
  EXPECT_EQ(sSide.drho, 0.0);
}

TEST(PairTerms, MolteniDiffusionFromDenserToLighter) {
  const SimParams p = makeParams();
  const Freal3 ra = makeF3(0, 0, 0.01), rb = makeF3(0.003, 0, 0);
  // At rest, so continuity is zero and drho is the diffusion alone.
  FluidSums sa, sb;
  both<FMol>(p, ra, rb, side(p, Freal3{}, 1006), side(p, Freal3{}, 1001), sa, sb);
  EXPECT_LT(sa.drho, 0.0) << "the denser particle loses density";
  EXPECT_GT(sb.drho, 0.0) << "the lighter particle gains density";
  // Each side carries the partner's volume m/rho: drho_a rho_b = -drho_b rho_a (equal masses),
  // same products in another order: 1e-14 relative.
  EXPECT_NEAR(sa.drho * 1001, -sb.drho * 1006, test::roundTol(1e-14) * std::fabs(sa.drho * 1001));
  // Equal densities: no diffusion (jump exactly 0).
  FluidSums ea, eb;
  both<FMol>(p, ra, rb, side(p, Freal3{}, 1003), side(p, Freal3{}, 1003), ea, eb);
  EXPECT_EQ(ea.drho, 0.0);
  EXPECT_EQ(eb.drho, 0.0);
  // Without diffusion the same unequal pair at rest has no density change at all.
  FluidSums na, nb;
  both<FNone>(p, ra, rb, side(p, Freal3{}, 1006), side(p, Freal3{}, 1001), na, nb);
  EXPECT_EQ(na.drho, 0.0);
}

/// Hydrostatic density at height z below a free surface at H: rho0 (1 + rho0 g (H - z)/B)^(1/gamma).
double hydrostaticRho(const SimParams& p, double H, double z) {
  return p.rho0 * std::pow(1 + p.rho0 * std::fabs(p.gravity.z) * (H - z) / p.B, 1 / p.gamma);
}

TEST(PairTerms, FourtakasVanishesInHydrostaticBalanceAtTheSurface) {
  const SimParams p = makeParams();
  const double H = 0.5;
  // a on the free surface, b below it: the Fourtakas jump rho0 ((1 + rho0 g z_ab / B)^(1/gamma) - 1)
  // is then exactly rho^H_b - rho^H_a.
  const Freal3 ra = makeF3(0.001, 0, H), rb = makeF3(-0.002, 0.003, H - 0.012);
  const PairSide a = side(p, Freal3{}, hydrostaticRho(p, H, ra.z));
  const PairSide b = side(p, Freal3{}, hydrostaticRho(p, H, rb.z));
  FluidSums sm, sf;
  fluidPair<FMol, false>(p, ra - rb, norm2(ra - rb), a, b, sm);
  fluidPair<FFou, false>(p, ra - rb, norm2(ra - rb), a, b, sf);
  std::printf("hydrostatic pair at the surface: Molteni %.4e, Fourtakas %.4e (ratio %.2e)\n", sm.drho,
              sf.drho, std::fabs(sf.drho / sm.drho));
  ASSERT_NE(sm.drho, 0.0);
  // Only rounding of rho ~ 1e3 in a difference ~ 0.1: ~1e-12 relative to Molteni; 1e-10 as asked.
  EXPECT_LT(std::fabs(sf.drho), test::roundTol(1e-10) * std::fabs(sm.drho));
}

TEST(PairTerms, FourtakasRemovesHydrostaticPartAtDepth) {
  const SimParams p = makeParams();
  const double H = 0.5;
  // Both below the surface. Fourtakas et al. (2019) and DualSPHysics use the pair's relative
  // jump rho0((1 + rho0 g z_ab/B)^(1/gamma) - 1), which equals rho^H_b - rho^H_a only to first order
  // in p_a/B: the residual relative to the Molteni term is ~(1 - 1/gamma) rho0 g (H - z_a)/B.
  for (double depth : {0.05, 0.2, 0.45}) {
    const Freal3 ra = makeF3(0, 0, H - depth), rb = makeF3(0.004, 0, H - depth - 0.01);
    const PairSide a = side(p, Freal3{}, hydrostaticRho(p, H, ra.z));
    const PairSide b = side(p, Freal3{}, hydrostaticRho(p, H, rb.z));
    FluidSums sm, sf;
    fluidPair<FMol, false>(p, ra - rb, norm2(ra - rb), a, b, sm);
    fluidPair<FFou, false>(p, ra - rb, norm2(ra - rb), a, b, sf);
    const double ratio = std::fabs(sf.drho / sm.drho);
    const double expect = (1 - 1 / p.gamma) * p.rho0 * 9.81 * depth / p.B;
    std::printf("hydrostatic pair at depth %.2f: Fourtakas/Molteni %.3e (first-order estimate %.3e)\n", depth,
                ratio, expect);
    // The hydrostatic part is removed to first order: the ratio follows the estimate within 5%
    // (second-order terms in p_a/B ~ 0.08 give < 1%), far below 1 (pure Molteni). An absent or
    // sign-flipped hydrostatic jump gives ratio 1 or 2.
    EXPECT_NEAR(ratio, expect, 0.05 * expect) << "depth " << depth;
  }
}

TEST(PairTerms, HydrostaticJumpPolynomialMatchesPow) {
  // The Taylor polynomial of rho0 ((1 + x)^(1/gamma) - 1) against expm1(log1p(x) / gamma) in long double,
  // on both sides of the switch to expm1(log1p), for the gamma of water, air and the trivial gamma = 1.
  for (double gamma : {7.0, 7.15, 1.4, 1.0}) {
    SimParams p = makeParams();
    p.gamma = gamma;
    p.B = p.c0 * p.c0 * p.rho0 / p.gamma;
    p = withReciprocals(p);
    ASSERT_GT(p.hydroSeriesMax, 1e-3) << "gamma " << gamma;  // the polynomial covers the usual |x|
    double worst = 0;
    for (double x : {1e-6, -3e-5, 2e-4, -1e-3, 4e-3, -9e-3, 0.0155, -0.0156, 0.02, -0.05, 0.2}) {
      const Freal3 rab = makeF3(0.0, 0.0, x * p.B / (p.rho0 * 9.81));  // x = -rho0 g.r_ab / B, g = -9.81 z
      const long double xs = dot(p.hydroX, rab);  // x as the pair sees it (within an ulp of x)
      const long double exact = p.rho0 * std::expm1(std::log1p(xs) / gamma);  // no cancellation
      const double got = hydrostaticDensityJump(p, rab);
      const double err = double(std::fabs((got - exact) / exact));
      worst = std::max(worst, err);
      EXPECT_LT(err, test::roundTol(1e-14))
          << "gamma " << gamma << ", x " << x;  // truncation 1e-15, plus rounding
    }
    std::printf("hydrostatic jump, gamma %.2f: polynomial up to |x| = %.4f, worst relative error %.1e\n",
                gamma, double(p.hydroSeriesMax), worst);
  }
  SimParams still = makeParams();
  still.gravity = Freal3{};
  still = withReciprocals(still);
  EXPECT_EQ(hydrostaticDensityJump(still, makeF3(0.01, 0.02, 0.03)), 0.0);  // no gravity: no jump
}

TEST(PairTerms, SelfPairAndShiftingSums) {
  const SimParams p = makeParams();
  using FShift = Features<KernelType::Wendland, ViscoType::Laminar, DensityDiffusionType::Molteni, true>;
  // r = 0 (a particle meeting itself in the neighbour loop): every term vanishes because r_ab = 0.
  FluidSums s;
  fluidPair<FShift, false>(p, Freal3{}, 0, side(p, makeF3(1, 0, 0), 1003), side(p, makeF3(1, 0, 0), 1003), s);
  EXPECT_EQ(norm(s.ace), 0.0);
  EXPECT_EQ(s.drho, 0.0);
  EXPECT_EQ(norm(s.gradC), 0.0);
  EXPECT_EQ(s.divR, 0.0);
  // Shifting: grad_a W = fac r_ab with fac < 0, so grad C points toward b (against r_ab); div r
  // gets a positive contribution.
  const Freal3 rab = makeF3(0.01, 0, 0);
  FluidSums t;
  fluidPair<FShift, false>(p, rab, norm2(rab), side(p, Freal3{}, 1000), side(p, Freal3{}, 1000), t);
  EXPECT_LT(dot(t.gradC, rab), 0.0);
  EXPECT_GT(t.divR, 0.0);
}

}  // namespace
}  // namespace vrsph
