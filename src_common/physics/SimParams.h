// Constants of one subdomain that the physics functions read. Plain data, copied to the device
// as a kernel argument. The pair terms' constants are freal, the geometry (dp, domain, grid box)
// real (physics/Real3.h).
#pragma once
#include <cmath>

#include "physics/Real3.h"

namespace vrsph {

struct SimParams {
  int dim = 3;
  real dp = 0;           // geometry (spacing of the lattice, interface points): real
  real h = 0;            // h, c0, cfl and nu are real: the stable step is worked out in real (TimeStep.h)
  freal support = 0;     // kernel support radius (2h)
  freal kernelNorm = 0;  // aD of the kernel (dimension dependent)
  // Set by withReciprocals: the pair loop multiplies by these where it would divide (a double
  // division costs about ten FP64 instructions on a GPU).
  freal invH = 0;                           // 1 / h
  freal gradNorm = 0;                       // aD / h^2
  freal hPair = 0, c0Pair = 0, nuPair = 0;  // h, c0 and nu as the pair terms read them
  freal rho0 = 1000;
  freal gamma = 7;
  real B = 0;             // Tait coefficient rho0 c0^2 / gamma (real: the generator's densities use it)
  freal pBackground = 0;  // added to the EOS pressure in the momentum equation (internal flows)
  real c0 = 0;
  real cfl = 0.2;
  Freal3 gravity;
  freal massFluid = 0;
  freal massBound = 0;
  freal alpha = 0;  // artificial viscosity
  real nu = 0;      // laminar kinematic viscosity
  freal viscoBoundFactor = 1;
  int wallNoSlip = 0;          // walls take the no-slip velocity 2 v_wall - v_fluid in viscous terms
  freal eta2 = 0;              // 0.01 h^2
  freal ddtCoef = 0;           // 2 delta h c0 of the density diffusion term
  freal shiftA = 2;            // Fickian shifting coefficient (positive)
  freal shiftTFS = 1.5;        // free-surface threshold on div r
  freal shiftCap = 0;          // max shift per step (0.1 dp)
  int shiftModel = 0;          // 0: Fickian (Skillen et al. 2013), 1: PST of delta+-SPH (Sun et al. 2017)
  freal shiftR = 0;            // PST anti-clumping weight R (0.2); 0 for Fickian
  freal shiftW0 = 0;           // W at r = dp (PST)
  freal shiftBoundFactor = 0;  // 1: boundary particles enter grad C (Shifting=3, full)
  int periodic[3] = {0, 0, 0};
  Real3 domainMin, domainMax;  // the case domain: outside, excluded (periodic axes wrap instead)
  // The cell grid's box: the subdomain's region with its buffer and margin (the case domain for
  // a single resolution). Leaving it inside the domain is a transfer, not an exclusion. Left
  // empty (gridMin == gridMax), it is the case domain.
  Real3 gridMin, gridMax;
  freal rhopOutMin = 0, rhopOutMax = 0;
  // Set by withReciprocals, for the hydrostatic term of Fourtakas' density diffusion (PairTerms.h):
  // x = dot(hydroX, r_ab) = (p^H_b - p^H_a) / B, and rho0 ((1 + x)^(1/gamma) - 1) as the Taylor
  // polynomial sum_n hydroSeries[n] x^(n+1) where |x| <= hydroSeriesMax, expm1(log1p) beyond.
  static constexpr int kHydroSeriesTerms = 8;
  Freal3 hydroX;
  freal hydroSeries[kHydroSeriesTerms] = {};
  freal hydroSeriesMax = 0;
};

/// p with the reciprocals derived from h and kernelNorm (the solvers apply it to what they get).
inline SimParams withReciprocals(SimParams p) {
  p.invH = freal(1 / p.h);
  p.gradNorm = freal(p.kernelNorm / (p.h * p.h));
  p.hPair = freal(p.h);
  p.c0Pair = freal(p.c0);
  p.nuPair = freal(p.nu);
  p.hydroX = p.B > 0 ? (-p.rho0 / p.B) * p.gravity : Freal3{};
  // (1 + x)^k - 1 = sum_n binom(k, n) x^n. Over one kernel support |x| = gamma g dz / c0^2 is
  // about 1e-3 (at most a few 1e-2 for c0 = 10 sqrt(g H) and h = H / 10). The polynomial is used
  // where the first term left out, binom(k, 9) x^9, is below 1e-15 of the first, binom(k, 1) x.
  const double k = 1 / double(p.gamma);
  double c = 1, next = 0;
  for (int n = 0; n <= SimParams::kHydroSeriesTerms; ++n) {
    c *= (k - n) / (n + 1);  // binom(k, n + 1)
    if (n < SimParams::kHydroSeriesTerms)
      p.hydroSeries[n] = freal(p.rho0 * c);
    else
      next = c;
  }
  const double xMax =
      next == 0 ? 1.0 : std::pow(1e-15 * std::fabs(k / next), 1.0 / SimParams::kHydroSeriesTerms);
  p.hydroSeriesMax = freal(xMax < 1.0 / 64 ? xMax : 1.0 / 64);
  return p;
}

}  // namespace vrsph
