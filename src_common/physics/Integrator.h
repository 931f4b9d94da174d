// Per-particle updates of the time integrators (docs/design.md), called by both backends. Step
// lengths and positions are real (double); fields freal, each increment rounded once to it
// (physics/Real3.h).
#pragma once
#include "physics/Real3.h"

namespace vrsph {

/// Symplectic predictor: half step with the derivatives at t^n.
VRSPH_HD void symplecticPredict(real dt, Real3 pos0, Freal3 vel0, freal rho0, Freal3 ace, freal drho,
                                Real3& pos, Freal3& vel, freal& rho) {
  const real h = real(0.5) * dt;
  pos = pos0 + h * toReal3(vel0);
  vel = vel0 + freal(h) * ace;
  rho = rho0 + freal(h) * drho;
}

/// Symplectic density closure rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -(drho/rho)^{n+1/2} dt.
VRSPH_HD freal symplecticDensity(real dt, freal rho0, freal rhoHalf, freal drhoHalf) {
  const freal eps = -drhoHalf / rhoHalf * freal(dt);
  return rho0 * (2 - eps) / (2 + eps);
}

/// Symplectic corrector with the derivatives at t^{n+1/2}; shift is the shifting displacement.
VRSPH_HD void symplecticCorrect(real dt, Real3 pos0, Freal3 vel0, freal rho0, Freal3 ace, freal drho,
                                Freal3 shift, Real3& pos, Freal3& vel, freal& rho) {
  const Freal3 velNew = vel0 + freal(dt) * ace;
  rho = symplecticDensity(dt, rho0, rho, drho);
  pos = pos0 + (real(0.5) * dt) * toReal3(vel0 + velNew) + toReal3(shift);
  vel = velNew;
}

/// Wall particles (DBC) only integrate density, floored at rhoMin (rho0) so that walls never
/// pull fluid in. v < lo ? lo : v keeps a NaN visible.
VRSPH_HD freal floorAt(freal v, freal lo) {
  return v < lo ? lo : v;
}

VRSPH_HD freal wallDensityPredict(real dt, freal rho0, freal drho, freal rhoMin) {
  return floorAt(rho0 + freal(real(0.5) * dt) * drho, rhoMin);
}

VRSPH_HD freal wallDensityCorrect(real dt, freal rho0, freal rhoHalf, freal drhoHalf, freal rhoMin) {
  return floorAt(symplecticDensity(dt, rho0, rhoHalf, drhoHalf), rhoMin);
}

/// Verlet density of a wall particle; rhoM1 takes the value at t^n.
VRSPH_HD void wallDensityVerlet(real dt, bool eulerStep, freal drho, freal rhoMin, freal& rho, freal& rhoM1) {
  const freal rhoN = rho;
  rho = floorAt((eulerStep ? rhoN : rhoM1) + freal(eulerStep ? dt : 2 * dt) * drho, rhoMin);
  rhoM1 = rhoN;
}

/// Verlet (DualSPHysics form): leapfrog over two steps, with a plain Euler step every
/// VerletSteps to damp the odd-even decoupling. velM1/rhoM1 hold the values at t^{n-1}.
VRSPH_HD void verletUpdate(real dt, bool eulerStep, Freal3 ace, freal drho, Real3& pos, Freal3& vel,
                           freal& rho, Freal3& velM1, freal& rhoM1) {
  const Freal3 velN = vel;
  const freal rhoN = rho;
  pos = pos + dt * toReal3(velN) + (real(0.5) * dt * dt) * toReal3(ace);
  if (eulerStep) {
    vel = velN + freal(dt) * ace;
    rho = rhoN + freal(dt) * drho;
  } else {
    vel = velM1 + freal(2 * dt) * ace;
    rho = rhoM1 + freal(2 * dt) * drho;
  }
  velM1 = velN;
  rhoM1 = rhoN;
}

/// Shifting displacement -D grad C, capped, and zero at the free surface (div r below the
/// threshold). D = A h |v| dt (Fickian, Skillen et al. 2013) or, with the PST of delta+-SPH
/// (Sun et al. 2017), D = CFL Ma (2h)^2 with Ma = max|v| / c0: active where |v| vanishes too.
/// The PST is written per step of the subdomain's stable length; stepShare (dt over that length,
/// Subdomain::setReferenceStep) keeps its rate per unit time when the step is shorter.
VRSPH_HD freal shiftingCoefficient(int model, freal A, freal h, real dt, real stepShare, Freal3 vel,
                                   freal cfl, real velMax, freal c0) {
  return model == 0 ? A * h * norm(vel) * freal(dt) : cfl * freal(velMax / c0) * 4 * h * h * freal(stepShare);
}

VRSPH_HD Freal3 shiftingDisplacement(freal D, freal cap, freal tfs, Freal3 gradC, freal divR) {
  if (divR < tfs) return Freal3{};
  Freal3 d = -D * gradC;
  const freal n = norm(d);
  if (n > cap) d = (cap / n) * d;
  return d;
}

}  // namespace vrsph
