// The pair terms of the WCSPH equations (docs/design.md), for one particle a and one
// neighbour b, accumulated into a's sums. r_ab = r_a - r_b, v_ab = v_a - v_b,
// grad_a W_ab = fac * r_ab.
#pragma once
#include <cmath>

#include "physics/Features.h"
#include "physics/Kernels.h"
#include "physics/SimParams.h"

namespace vrsph {

/// What a pair reads of one side.
struct PairSide {
  Freal3 vel;
  freal rho, press, mass;
  Freal3 viscVel;  // velocity seen by the viscous terms: vel, or a wall's no-slip velocity
};

/// Sums over a fluid particle's neighbours.
struct FluidSums {
  Freal3 ace;        // pressure + viscous acceleration (gravity added by the caller)
  freal drho = 0;    // d rho / dt
  freal viscDt = 0;  // max_b |h v_ab.r_ab / (r^2 + eta^2)|
  Freal3 gradC;      // concentration gradient (shifting)
  freal divR = 0;    // divergence of position (free-surface detection)
};

/// max(m, x) for a running maximum m that is never NaN. The GPU has an instruction for fmax; on
/// the CPU fmax is a libm call per pair (its NaN rules keep the compiler from inlining it).
VRSPH_HD freal largerOf(freal m, freal x) {
#if defined(__CUDA_ARCH__)
  return fmax(m, x);
#else
  return x > m ? x : m;  // a NaN x keeps m, as fmax does
#endif
}

/// Hydrostatic density difference rho^H_b - rho^H_a under gravity (Fourtakas et al. 2019):
/// rho0 ((1 + x)^(1/gamma) - 1) with x = (p^H_b - p^H_a) / B. A Taylor polynomial (eight FMAs, within
/// 1e-15 of the exact value where it is used) for |x| ~ 1e-3: pow was a third of a hydrostatic
/// tank's CPU time, a libm call per pair (some hundred FP64 instructions on a GPU), and pow(1 + x)
/// - 1 cancels digits. Beyond the polynomial's range, expm1 of log1p, which does not cancel.
VRSPH_HD freal hydrostaticDensityJump(const SimParams& p, Freal3 rab) {
  const freal x = dot(p.hydroX, rab);
  if (fabs(x) > p.hydroSeriesMax) return p.rho0 * std::expm1(std::log1p(x) / p.gamma);
  freal s = p.hydroSeries[SimParams::kHydroSeriesTerms - 1];
  for (int n = SimParams::kHydroSeriesTerms - 2; n >= 0; --n) s = s * x + p.hydroSeries[n];
  return s * x;
}

/// The shifting sums of a pair (concentration gradient, divergence of position): volB = m_b / rho_b,
/// fac the kernel's gradient factor at r.
template <class F, bool kBound>
VRSPH_HD void shiftPair(const SimParams& p, freal r, Freal3 rab, freal r2, freal volB, freal fac,
                        FluidSums& s) {
  freal weight = kBound ? p.shiftBoundFactor : freal(1);
  if (p.shiftR > 0) {  // PST: pairs closer than dp repel harder (anti-clumping); uniform per launch
    const freal x = Kernel<F::kernel>::w(r * p.invH, p.kernelNorm) / p.shiftW0;
    weight *= 1 + p.shiftR * x * x * x * x;
  }
  s.gradC += (weight * volB * fac) * rab;
  s.divR -= volB * fac * r2;
}

/// The shifting sums alone, of a particle whose rates are not integrated (a variable-resolution
/// buffer particle: shifting is all it takes from the interaction).
template <class F, bool kBound>
VRSPH_HD void shiftOnlyPair(const SimParams& p, Freal3 rab, freal r2, freal massB, freal rhoB, FluidSums& s) {
  const freal r = std::sqrt(r2);
  shiftPair<F, kBound>(p, r, rab, r2, massB / rhoB, Kernel<F::kernel>::gradFactor(r * p.invH, p.gradNorm), s);
}

/// a fluid, b fluid (kBound false) or a boundary particle (kBound true).
template <class F, bool kBound>
VRSPH_HD void fluidPair(const SimParams& p, Freal3 rab, freal r2, const PairSide& a, const PairSide& b,
                        FluidSums& s) {
  const freal r = std::sqrt(r2);
  const freal fac = Kernel<F::kernel>::gradFactor(r * p.invH, p.gradNorm);
  const Freal3 vab = a.vel - b.vel;
  const freal vr = dot(vab, rab);
  // Two divisions per pair, each worth ten FP64 instructions on a GPU: the other quotients
  // (1 / rho_b, 1 / (r^2 + eta^2), 1 / (rho_a + rho_b)) are products of these.
  const freal rhoSum = a.rho + b.rho;
  const freal invRhoAB = 1 / (a.rho * b.rho);
  const freal invE = 1 / ((r2 + p.eta2) * rhoSum);  // 1 / ((r^2 + eta^2)(rho_a + rho_b))
  const freal volB = b.mass * (a.rho * invRhoAB);   // m_b / rho_b
  const freal invR2Eta = rhoSum * invE;             // 1 / (r^2 + eta^2)

  // Momentum: symmetric pressure gradient.
  freal acc = -b.mass * (a.press + b.press) * invRhoAB * fac;

  s.viscDt = largerOf(s.viscDt, fabs(p.hPair * vr * invR2Eta));
  const freal viscFactor = kBound ? p.viscoBoundFactor : freal(1);
  const Freal3 vabVisc = kBound ? a.vel - b.viscVel : vab;
  if constexpr (F::visco == ViscoType::Artificial) {
    // Monaghan: m_b alpha c0 mu / rho_ab grad W, mu = h v.r / (r^2 + eta^2), rho_ab = (rho_a + rho_b) / 2.
    const freal vrVisc = dot(vabVisc, rab);
    if (vrVisc < 0) acc += b.mass * viscFactor * p.alpha * p.c0Pair * (2 * p.hPair * vrVisc * invE) * fac;
  }
  s.ace += acc * rab;
  // Morris: 4 nu m_b r.grad W / ((rho_a + rho_b)(r^2 + eta^2)).
  if constexpr (F::visco == ViscoType::Laminar) {
    const freal lam = b.mass * viscFactor * 4 * p.nuPair * fac * r2 * invE;
    s.ace += lam * vabVisc;
  }

  // Continuity, plus delta-SPH density diffusion between fluid particles (and walls when full).
  freal drho = a.rho * volB * vr * fac;
  constexpr bool ddtHere =
      F::ddt != DensityDiffusionType::None && (!kBound || F::ddt == DensityDiffusionType::FourtakasFull);
  if constexpr (ddtHere) {
    freal jump = a.rho - b.rho;
    if constexpr (F::ddt != DensityDiffusionType::Molteni) jump += hydrostaticDensityJump(p, rab);
    drho += p.ddtCoef * jump * fac * r2 * invR2Eta * volB;
  }
  s.drho += drho;

  if constexpr (F::shifting) shiftPair<F, kBound>(p, r, rab, r2, volB, fac, s);
}

/// Continuity of a boundary particle a (DBC) from a fluid neighbour b.
template <class F>
VRSPH_HD freal boundPairDrho(const SimParams& p, Freal3 rab, freal r2, const PairSide& a, const PairSide& b) {
  const freal fac = Kernel<F::kernel>::gradFactor(std::sqrt(r2) * p.invH, p.gradNorm);
  freal drho = a.rho * (b.mass / b.rho) * dot(a.vel - b.vel, rab) * fac;
  if constexpr (F::ddt == DensityDiffusionType::FourtakasFull) {
    const freal jump = a.rho - b.rho + hydrostaticDensityJump(p, rab);
    drho += p.ddtCoef * jump * fac * r2 / (r2 + p.eta2) * (b.mass / b.rho);
  }
  return drho;
}

}  // namespace vrsph
