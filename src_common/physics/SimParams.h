// Constants of one subdomain that the physics functions read. Plain data, copied to the device
// as a kernel argument.
#pragma once
#include <cmath>

#include "physics/Real3.h"

namespace vrsph {

struct SimParams {
  int dim = 3;
  real dp = 0;
  real h = 0;
  real support = 0;     // kernel support radius (2h)
  real kernelNorm = 0;  // aD of the kernel (dimension dependent)
  // Set by withReciprocals: the pair loop multiplies by these where it would divide (a double
  // division costs about ten FP64 instructions on a GPU).
  real invH = 0;      // 1 / h
  real gradNorm = 0;  // aD / h^2
  real rho0 = 1000;
  real gamma = 7;
  real B = 0;            // Tait coefficient rho0 c0^2 / gamma
  real pBackground = 0;  // added to the EOS pressure in the momentum equation (internal flows)
  real c0 = 0;
  real cfl = 0.2;
  Real3 gravity;
  real massFluid = 0;
  real massBound = 0;
  real alpha = 0;  // artificial viscosity
  real nu = 0;     // laminar kinematic viscosity
  real viscoBoundFactor = 1;
  int wallNoSlip = 0;         // walls take the no-slip velocity 2 v_wall - v_fluid in viscous terms
  real eta2 = 0;              // 0.01 h^2
  real ddtCoef = 0;           // 2 delta h c0 of the density diffusion term
  real shiftA = 2;            // Fickian shifting coefficient (positive)
  real shiftTFS = 1.5;        // free-surface threshold on div r
  real shiftCap = 0;          // max shift per step (0.1 dp)
  int shiftModel = 0;         // 0: Fickian (Skillen et al. 2013), 1: PST of delta+-SPH (Sun et al. 2017)
  real shiftR = 0;            // PST anti-clumping weight R (0.2); 0 for Fickian
  real shiftW0 = 0;           // W at r = dp (PST)
  real shiftBoundFactor = 0;  // 1: boundary particles enter grad C (Shifting=3, full)
  int periodic[3] = {0, 0, 0};
  Real3 domainMin, domainMax;  // the case domain: outside, excluded (periodic axes wrap instead)
  // The cell grid's box: the subdomain's region with its buffer and margin (the case domain for
  // a single resolution). Leaving it inside the domain is a transfer, not an exclusion. Left
  // empty (gridMin == gridMax), it is the case domain.
  Real3 gridMin, gridMax;
  real rhopOutMin = 0, rhopOutMax = 0;
  // Set by withReciprocals, for the hydrostatic term of Fourtakas' density diffusion (PairTerms.h):
  // x = dot(hydroX, r_ab) = (p^H_b - p^H_a) / B, and rho0 ((1 + x)^(1/gamma) - 1) as the Taylor
  // polynomial sum_n hydroSeries[n] x^(n+1) where |x| <= hydroSeriesMax, expm1(log1p) beyond.
  static constexpr int kHydroSeriesTerms = 8;
  Real3 hydroX;
  real hydroSeries[kHydroSeriesTerms] = {};
  real hydroSeriesMax = 0;
};

/// p with the reciprocals derived from h and kernelNorm (the solvers apply it to what they get).
inline SimParams withReciprocals(SimParams p) {
  p.invH = 1 / p.h;
  p.gradNorm = p.kernelNorm / (p.h * p.h);
  p.hydroX = p.B > 0 ? (-p.rho0 / p.B) * p.gravity : Real3{};
  // (1 + x)^k - 1 = sum_n binom(k, n) x^n. Over one kernel support |x| = gamma g dz / c0^2 is
  // about 1e-3 (at most a few 1e-2 for c0 = 10 sqrt(g H) and h = H / 10). The polynomial is used
  // where the first term left out, binom(k, 9) x^9, is below 1e-15 of the first, binom(k, 1) x.
  const double k = 1 / double(p.gamma);
  double c = 1, next = 0;
  for (int n = 0; n <= SimParams::kHydroSeriesTerms; ++n) {
    c *= (k - n) / (n + 1);  // binom(k, n + 1)
    if (n < SimParams::kHydroSeriesTerms)
      p.hydroSeries[n] = real(p.rho0 * c);
    else
      next = c;
  }
  const double xMax =
      next == 0 ? 1.0 : std::pow(1e-15 * std::fabs(k / next), 1.0 / SimParams::kHydroSeriesTerms);
  p.hydroSeriesMax = real(xMax < 1.0 / 64 ? xMax : 1.0 / 64);
  return p;
}

}  // namespace vrsph
