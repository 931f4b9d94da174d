// Per-particle updates of the time integrators (docs/design.md), called by both backends.
#pragma once
#include "physics/Real3.h"

namespace vrsph {

/// Symplectic predictor: half step with the derivatives at t^n.
VRSPH_HD void symplecticPredict(real dt, Real3 pos0, Real3 vel0, real rho0, Real3 ace, real drho, Real3& pos,
                                Real3& vel, real& rho) {
  const real h = real(0.5) * dt;
  pos = pos0 + h * vel0;
  vel = vel0 + h * ace;
  rho = rho0 + h * drho;
}

/// Symplectic density closure rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -(drho/rho)^{n+1/2} dt.
VRSPH_HD real symplecticDensity(real dt, real rho0, real rhoHalf, real drhoHalf) {
  const real eps = -drhoHalf / rhoHalf * dt;
  return rho0 * (2 - eps) / (2 + eps);
}

/// Symplectic corrector with the derivatives at t^{n+1/2}; shift is the shifting displacement.
VRSPH_HD void symplecticCorrect(real dt, Real3 pos0, Real3 vel0, real rho0, Real3 ace, real drho, Real3 shift,
                                Real3& pos, Real3& vel, real& rho) {
  const Real3 velNew = vel0 + dt * ace;
  rho = symplecticDensity(dt, rho0, rho, drho);
  pos = pos0 + (real(0.5) * dt) * (vel0 + velNew) + shift;
  vel = velNew;
}

/// Wall particles (DBC) only integrate density, floored at rhoMin (rho0) so that walls never
/// pull fluid in. v < lo ? lo : v keeps a NaN visible.
VRSPH_HD real floorAt(real v, real lo) {
  return v < lo ? lo : v;
}

VRSPH_HD real wallDensityPredict(real dt, real rho0, real drho, real rhoMin) {
  return floorAt(rho0 + real(0.5) * dt * drho, rhoMin);
}

VRSPH_HD real wallDensityCorrect(real dt, real rho0, real rhoHalf, real drhoHalf, real rhoMin) {
  return floorAt(symplecticDensity(dt, rho0, rhoHalf, drhoHalf), rhoMin);
}

/// Verlet density of a wall particle; rhoM1 takes the value at t^n.
VRSPH_HD void wallDensityVerlet(real dt, bool eulerStep, real drho, real rhoMin, real& rho, real& rhoM1) {
  const real rhoN = rho;
  rho = floorAt((eulerStep ? rhoN : rhoM1) + (eulerStep ? dt : 2 * dt) * drho, rhoMin);
  rhoM1 = rhoN;
}

/// Verlet (DualSPHysics form): leapfrog over two steps, with a plain Euler step every
/// VerletSteps to damp the odd-even decoupling. velM1/rhoM1 hold the values at t^{n-1}.
VRSPH_HD void verletUpdate(real dt, bool eulerStep, Real3 ace, real drho, Real3& pos, Real3& vel, real& rho,
                           Real3& velM1, real& rhoM1) {
  const Real3 velN = vel;
  const real rhoN = rho;
  pos = pos + dt * velN + (real(0.5) * dt * dt) * ace;
  if (eulerStep) {
    vel = velN + dt * ace;
    rho = rhoN + dt * drho;
  } else {
    vel = velM1 + (2 * dt) * ace;
    rho = rhoM1 + (2 * dt) * drho;
  }
  velM1 = velN;
  rhoM1 = rhoN;
}

/// Shifting displacement -D grad C, capped, and zero at the free surface (div r below the
/// threshold). D = A h |v| dt (Fickian, Skillen et al. 2013) or, with the PST of delta+-SPH
/// (Sun et al. 2017), D = CFL Ma (2h)^2 with Ma = max|v| / c0: active where |v| vanishes too.
/// The PST is written per step of the subdomain's stable length; stepShare (dt over that length,
/// Subdomain::setReferenceStep) keeps its rate per unit time when the step is shorter.
VRSPH_HD real shiftingCoefficient(int model, real A, real h, real dt, real stepShare, Real3 vel, real cfl,
                                  real velMax, real c0) {
  return model == 0 ? A * h * norm(vel) * dt : cfl * (velMax / c0) * 4 * h * h * stepShare;
}

VRSPH_HD Real3 shiftingDisplacement(real D, real cap, real tfs, Real3 gradC, real divR) {
  if (divR < tfs) return Real3{};
  Real3 d = -D * gradC;
  const real n = norm(d);
  if (n > cap) d = (cap / n) * d;
  return d;
}

}  // namespace vrsph
