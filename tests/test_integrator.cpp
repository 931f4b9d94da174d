// Time integrators of Integrator.h driven as the CPU solver drives them (CpuSubdomain::predict and
// ::correct): order of accuracy, symplectic energy behaviour, the density closure, Verlet, shifting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "FieldPrecision.h"
#include "physics/Integrator.h"

namespace vrsph {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// One particle of a 1D harmonic oscillator a = -omega^2 x (x component only).
struct Oscillator {
  double omega;
  Freal3 ace(Real3 x) const { return makeF3(freal(-omega * omega * x.x), 0, 0); }
};

/// One symplectic step exactly as the solver takes it: IP (a at x^n), PRE, IC (a at the predicted
/// position), COR. Density is carried along with zero drho.
void symplecticStep(const Oscillator& osc, double dt, Real3& pos, Freal3& vel) {
  const Real3 pos0 = pos;
  const Freal3 vel0 = vel;
  const freal rho0 = 1000;
  freal rho = rho0;
  symplecticPredict(dt, pos0, vel0, rho0, osc.ace(pos0), 0, pos, vel, rho);
  symplecticCorrect(dt, pos0, vel0, rho0, osc.ace(pos), 0, Freal3{}, pos, vel, rho);
}

/// Phase-space error |(x, v/omega) - exact| after n steps of dt from x = 1, v = 0.
double symplecticError(const Oscillator& osc, int n, double dt) {
  Real3 pos = make3(1, 0, 0);
  Freal3 vel;
  for (int i = 0; i < n; ++i) symplecticStep(osc, dt, pos, vel);
  const double t = n * dt;
  const double ex = pos.x - std::cos(osc.omega * t);
  const double ev = vel.x / osc.omega + std::sin(osc.omega * t);
  return std::hypot(ex, ev);
}

TEST(Symplectic, SecondOrderOnHarmonicOscillator) {
  const Oscillator osc{2.0};
  const double T = 10 * 2 * kPi / osc.omega;  // 10 periods
  const int n = 1280;                         // omega dt ~ 0.049
  const double e1 = symplecticError(osc, n, T / n);
  const double e2 = symplecticError(osc, 2 * n, T / (2 * n));
  const double e4 = symplecticError(osc, 4 * n, T / (4 * n));
  std::printf(
      "symplectic oscillator, 10 periods: err(dt) %.4e err(dt/2) %.4e err(dt/4) %.4e ratios %.4f %.4f\n", e1,
      e2, e4, e1 / e2, e2 / e4);
  // Second order: the error (a phase error ~ T omega^3 dt^2 / 24, still small) quarters when dt
  // halves; 4 +- 0.4 as asked; a first-order scheme gives 2, a third-order one 8.
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);
  EXPECT_NEAR(e2 / e4, 4.0, 0.4);
  // And the error is actually small (omega dt ~ 0.05 over 10 periods: phase error ~ 6e-3).
  EXPECT_LT(e1, 2e-2);
}

TEST(Symplectic, EnergyBoundedOverHundredPeriods) {
  const Oscillator osc{3.0};
  const double dt = 0.05 / osc.omega;
  const double period = 2 * kPi / osc.omega;
  const int n = static_cast<int>(std::ceil(100 * period / dt));
  const int window = static_cast<int>(std::ceil(10 * period / dt));
  Real3 pos = make3(1, 0, 0);
  Freal3 vel;
  const double e0 = 0.5 * osc.omega * osc.omega;
  double maxAll = 0, maxFirst = 0, maxLast = 0;
  for (int i = 1; i <= n; ++i) {
    symplecticStep(osc, dt, pos, vel);
    const double e = 0.5 * vel.x * vel.x + 0.5 * osc.omega * osc.omega * pos.x * pos.x;
    const double rel = std::fabs(e - e0) / e0;
    maxAll = std::fmax(maxAll, rel);
    if (i <= window) maxFirst = std::fmax(maxFirst, rel);
    if (i > n - window) maxLast = std::fmax(maxLast, rel);
  }
  std::printf(
      "symplectic energy, omega dt 0.05, 100 periods: max rel error %.3e (first 10 periods %.3e, last "
      "%.3e)\n",
      maxAll, maxFirst, maxLast);
  // Position Verlet conserves a modified energy: the error oscillates with amplitude
  // ~(omega dt)^2 / 4 = 6.3e-4 and does not grow. 1e-3 as asked.
  EXPECT_LT(maxAll, 1e-3);
  // No secular growth: the envelope over the last 10 periods equals the first one's; 10% slack
  // for sampling of the oscillation's peaks. A non-symplectic second-order scheme (e.g. RK2)
  // drifts by ~(omega dt)^4 / 4 per step, ~10x the first window's error after 100 periods.
  EXPECT_LT(maxLast, 1.1 * maxFirst);
}

/// d rho/dt = k rho with constant k, through the predictor and the corrector's closure.
double densityError(double k, double T, int n) {
  const double dt = T / n;
  Real3 pos;
  Freal3 vel;
  freal rho = 1000;
  for (int i = 0; i < n; ++i) {
    const Real3 pos0 = pos;
    const Freal3 vel0 = vel;
    const freal rho0 = rho;
    symplecticPredict(dt, pos0, vel0, rho0, Freal3{}, freal(k * rho0), pos, vel, rho);
    symplecticCorrect(dt, pos0, vel0, rho0, Freal3{}, freal(k * rho), Freal3{}, pos, vel, rho);
  }
  return std::fabs(rho / (1000 * std::exp(k * T)) - 1);
}

TEST(Symplectic, DensityClosureSecondOrder) {
  for (double k : {0.8, -1.5}) {
    const double T = 2.0;
    const double e1 = densityError(k, T, 20);
    const double e2 = densityError(k, T, 40);
    const double e4 = densityError(k, T, 80);
    std::printf("density closure k %.1f: rel err %.4e %.4e %.4e ratios %.4f %.4f\n", k, e1, e2, e4, e1 / e2,
                e2 / e4);
    // (2 + k dt)/(2 - k dt) is the (1,1) Pade approximant of exp(k dt): local error (k dt)^3/12,
    // global ~ T k^3 dt^2 / 12, so the ratio is 4 (+- 0.4, higher-order terms at k dt <= 0.15).
    EXPECT_NEAR(e1 / e2, 4.0, 0.4) << "k " << k;
    EXPECT_NEAR(e2 / e4, 4.0, 0.4) << "k " << k;
    EXPECT_LT(e1, 2 * T * std::fabs(k * k * k) * (T / 20) * (T / 20) / 12) << "k " << k;
  }
}

TEST(Symplectic, DensityClosureFormula) {
  // rho0 (2 - eps)/(2 + eps), eps = -(drho/rho) dt: evaluated by hand, equal to rounding (1e-14 rel).
  const double rho0 = 1010, rhoHalf = 1005, drhoHalf = 30, dt = 1e-3;
  const double eps = -drhoHalf / rhoHalf * dt;
  const double want = rho0 * (2 - eps) / (2 + eps);
  EXPECT_NEAR(symplecticDensity(dt, rho0, rhoHalf, drhoHalf), want, test::roundTol(1e-14) * want);
  // Zero drho leaves the density untouched (exact).
  EXPECT_EQ(symplecticDensity(dt, rho0, rhoHalf, 0), rho0);
  // Time-reversible: a step forward then one backward returns (1e-13 relative, rounding only).
  const double fwd = symplecticDensity(dt, rho0, rhoHalf, drhoHalf);
  EXPECT_NEAR(symplecticDensity(-dt, fwd, rhoHalf, drhoHalf), rho0, test::roundTol(1e-13) * rho0);
}

TEST(Symplectic, CorrectorAddsShiftToPositionOnly) {
  const Real3 pos0 = make3(1, 2, 3);
  const Freal3 vel0 = makeF3(0.5, -1, 2), ace = makeF3(-3, 4, 1), shift = makeF3(1e-3, -2e-3, 0);
  const real dt = 0.01;
  Real3 pos, posS;
  Freal3 vel, velS;
  freal rho = 1000, rhoS = 1000;
  symplecticCorrect(dt, pos0, vel0, 1000, ace, 0, Freal3{}, pos, vel, rho);
  symplecticCorrect(dt, pos0, vel0, 1000, ace, 0, shift, posS, velS, rhoS);
  // The shift is added to the new position and to nothing else: equal to rounding of O(1) values.
  EXPECT_NEAR(posS.x - pos.x, shift.x, 1e-15);  // positions are real in both precisions
  EXPECT_NEAR(posS.y - pos.y, shift.y, 1e-15);
  EXPECT_NEAR(posS.z - pos.z, shift.z, 1e-15);
  EXPECT_EQ(velS.x, vel.x);
  EXPECT_EQ(velS.y, vel.y);
  EXPECT_EQ(velS.z, vel.z);
  // Trapezoidal position update x0 + dt/2 (v0 + v1), v1 = v0 + dt a.
  EXPECT_NEAR(pos.x, 1 + 0.5 * dt * (0.5 + 0.5 + dt * -3),
              test::roundTol(1e-15) * 0.01);  // a freal increment
  EXPECT_NEAR(vel.z, 2 + dt * 1, test::roundTol(1e-15));
}

/// Verlet as CpuSubdomain::predict drives it: velM1 = vel at the start, an Euler step whenever
/// (stepCount + 1) % verletSteps == 0.
double verletError(const Oscillator& osc, int n, double T, int verletSteps, bool eulerFirst = false) {
  const double dt = T / n;
  Real3 pos = make3(1, 0, 0);
  Freal3 vel, velM1 = vel;
  freal rho = 1000, rhoM1 = rho;
  for (int step = 0; step < n; ++step) {
    const bool euler = (step + 1) % verletSteps == 0 || (eulerFirst && step == 0);
    verletUpdate(dt, euler, osc.ace(pos), 0, pos, vel, rho, velM1, rhoM1);
  }
  const double ex = pos.x - std::cos(osc.omega * T);
  const double ev = vel.x / osc.omega + std::sin(osc.omega * T);
  return std::hypot(ex, ev);
}

TEST(Verlet, ConvergesWithEulerEvery40Steps) {
  const Oscillator osc{1.0};
  const double T = 10 * 2 * kPi;
  const int n = 1280;
  const double e1 = verletError(osc, n, T, 40);
  const double e2 = verletError(osc, 2 * n, T, 40);
  const double e4 = verletError(osc, 4 * n, T, 40);
  std::printf(
      "Verlet (Euler every 40), 10 periods: err %.4e %.4e %.4e ratios %.4f %.4f (observed order %.2f)\n", e1,
      e2, e4, e1 / e2, e2 / e4, std::log2(e2 / e4));
  // Leapfrog is second order but the periodic Euler steps (and the first step, which uses
  // velM1 = v0 over 2 dt) add O(dt) errors: the observed order lies between 1 and 2. Ratio > 1.8
  // as asked: convergent, at least about first order.
  EXPECT_GT(e1 / e2, 1.8);
  EXPECT_GT(e2 / e4, 1.8);
  EXPECT_LT(e1, 0.1);  // and accurate in absolute terms at omega dt ~ 0.05 (measured ~1e-2)
}

TEST(Verlet, SecondOrderWhenTheFirstStepIsEuler) {
  // With velM1 = v0 the solver's first step is v1 = v0 + 2 dt a0, an O(dt) velocity error that alone
  // makes the scheme first order above. Taking the first step as an Euler step (v1 = v0 + dt a0)
  // restores second order for verletUpdate with Euler steps every 40: ratios measured 3.47, 3.85.
  const Oscillator osc{1.0};
  const double T = 10 * 2 * kPi;
  const int n = 1280;
  const double e1 = verletError(osc, n, T, 40, true);
  const double e2 = verletError(osc, 2 * n, T, 40, true);
  const double e4 = verletError(osc, 4 * n, T, 40, true);
  std::printf("Verlet (Euler first and every 40): err %.4e %.4e %.4e ratios %.4f %.4f\n", e1, e2, e4, e1 / e2,
              e2 / e4);
  // Approaching 4 from below (the Euler steps' error constant); > 3.2 separates it from first order.
  EXPECT_GT(e1 / e2, 3.2);
  EXPECT_GT(e2 / e4, 3.2);
}

TEST(Verlet, StepFormulas) {
  const real dt = 0.02;
  const Freal3 ace = makeF3(1, -2, 0.5);
  Real3 pos = make3(0, 0, 0);
  Freal3 vel = makeF3(1, 1, 1), velM1 = makeF3(0.9, 1.1, 1.0);
  freal rho = 1000, rhoM1 = 999;
  // Leapfrog step: v^{n+1} = v^{n-1} + 2 dt a, rho likewise; x += dt v + dt^2/2 a. Values O(1),
  // rounding 1e-15.
  verletUpdate(dt, false, ace, 5.0, pos, vel, rho, velM1, rhoM1);
  EXPECT_NEAR(vel.x, 0.9 + 2 * dt * 1, test::roundTol(1e-15));
  EXPECT_NEAR(rho, 999 + 2 * dt * 5, test::roundTol(1e-12));
  EXPECT_NEAR(pos.y, dt * 1 + 0.5 * dt * dt * -2, test::roundTol(1e-15) * 0.02);
  EXPECT_EQ(velM1.x, freal(1.0));  // old v^n kept
  EXPECT_EQ(rhoM1, 1000);
  // Euler step: v^{n+1} = v^n + dt a.
  const Freal3 vN = vel;
  const freal rhoN = rho;
  verletUpdate(dt, true, ace, 5.0, pos, vel, rho, velM1, rhoM1);
  EXPECT_NEAR(vel.x, vN.x + dt * 1, test::roundTol(1e-15));
  EXPECT_NEAR(rho, rhoN + dt * 5, test::roundTol(1e-12));
  EXPECT_EQ(velM1.x, vN.x);
}

// The Fickian displacement as the solver composes it: coefficient A h |v| dt, then -D grad C.
Freal3 fickian(freal A, freal h, real dt, freal cap, freal tfs, Freal3 vel, Freal3 gradC, freal divR) {
  return shiftingDisplacement(shiftingCoefficient(0, A, h, dt, 1, vel, 0, 0, 1), cap, tfs, gradC, divR);
}

TEST(Shifting, PstCoefficientUsesTheGlobalVelocityScale) {
  // D = CFL Ma (2h)^2 with Ma = velMax / c0, independent of the particle's own velocity
  // (exact to rounding: relative 1e-14).
  const freal h = 0.02, cfl = 0.2, vmax = 1.5, c0 = 15;
  const freal expect = cfl * (vmax / c0) * 4 * h * h;
  EXPECT_NEAR(shiftingCoefficient(1, 2, h, 1e-3, 1, Freal3{}, cfl, vmax, c0), expect,
              test::roundTol(1e-14) * expect);
  EXPECT_NEAR(shiftingCoefficient(1, 2, h, 1e-3, 1, makeF3(3, 0, 0), cfl, vmax, c0), expect,
              test::roundTol(1e-14) * expect);
}

TEST(Shifting, PstRatePerUnitTimeDoesNotDependOnTheStepCount) {
  // A step of half the reference length shifts half as far (the PST is written per reference
  // step), so two such steps shift as one full one; a share of exactly 1 changes no bit. The
  // Fickian coefficient carries dt itself and takes no share.
  const freal h = 0.02, cfl = 0.2, vmax = 1.5, c0 = 15;
  const freal full = shiftingCoefficient(1, 2, h, 2e-3, 1, Freal3{}, cfl, vmax, c0);
  EXPECT_NEAR(2 * shiftingCoefficient(1, 2, h, 1e-3, 0.5, Freal3{}, cfl, vmax, c0), full,
              test::roundTol(1e-15) * full);
  EXPECT_EQ(shiftingCoefficient(1, 2, h, 1e-3, 1, Freal3{}, cfl, vmax, c0),
            cfl * freal(vmax / c0) * 4 * h * h);
  EXPECT_EQ(shiftingCoefficient(0, 2, h, 1e-3, 0.5, makeF3(3, 0, 0), cfl, vmax, c0),
            shiftingCoefficient(0, 2, h, 1e-3, 1, makeF3(3, 0, 0), cfl, vmax, c0));
}

TEST(Shifting, ZeroAtFreeSurface) {
  const Freal3 vel = makeF3(1, 0, 0), gradC = makeF3(2, 3, -1);
  // divR below the threshold: exactly zero (a branch, no arithmetic).
  const Freal3 d = fickian(2, 0.01, 1e-3, 1e-3, 1.5, vel, gradC, 1.4999);
  EXPECT_EQ(d.x, 0.0);
  EXPECT_EQ(d.y, 0.0);
  EXPECT_EQ(d.z, 0.0);
  // At and above the threshold it is active.
  EXPECT_GT(norm(fickian(2, 0.01, 1e-3, 1e-3, 1.5, vel, gradC, 1.5)), 0.0);
  EXPECT_GT(norm(fickian(2, 0.01, 1e-3, 1e-3, 1.5, vel, gradC, 2.0)), 0.0);
}

TEST(Shifting, MagnitudeDirectionAndCap) {
  const freal A = 2, h = 0.012, tfs = 1.5;
  const real dt = 2e-4;
  const Freal3 vel = makeF3(0.3, -0.4, 0);  // |v| = 0.5
  const Freal3 gradC = makeF3(3, 0, -4);    // |gradC| = 5
  // Uncapped: -A h |v| dt gradC (relative 1e-14: a handful of multiplications).
  const freal big = 1.0;
  const Freal3 d = fickian(A, h, dt, big, tfs, vel, gradC, 2.5);
  const double s = -A * h * 0.5 * dt;
  const double tol = test::roundTol(1e-14);
  EXPECT_NEAR(d.x, s * 3, tol * std::fabs(s * 3));
  EXPECT_NEAR(d.y, 0.0, 1e-20);
  EXPECT_NEAR(d.z, s * -4, tol * std::fabs(s * 4));
  // Opposite to grad C: cosine of the angle is -1 (to rounding, 1e-14).
  EXPECT_NEAR(dot(d, gradC) / (norm(d) * norm(gradC)), -1.0, tol);

  // Capped: uncapped magnitude is A h |v| dt |gradC| = 1.2e-5; cap at 1e-6.
  const freal cap = 1e-6;
  const Freal3 c = fickian(A, h, dt, cap, tfs, vel, gradC, 2.5);
  EXPECT_NEAR(norm(c), cap, tol * cap);
  EXPECT_NEAR(dot(c, gradC) / (norm(c) * norm(gradC)), -1.0, tol);
  // Cap just below the uncapped magnitude (1.2e-5): still capped.
  const Freal3 c2 = fickian(A, h, dt, 1.1e-5, tfs, vel, gradC, 2.5);
  EXPECT_NEAR(norm(c2), 1.1e-5, tol * 1.1e-5);
  // Below the cap the value is untouched.
  const Freal3 u = fickian(A, h, dt, 2e-5, tfs, vel, gradC, 2.5);
  EXPECT_NEAR(norm(u), A * h * 0.5 * dt * 5, tol * A * h * 0.5 * dt * 5);
  // No velocity, no shift (exact).
  EXPECT_EQ(norm(fickian(A, h, dt, cap, tfs, Freal3{}, gradC, 2.5)), 0.0);
}

}  // namespace
}  // namespace vrsph
