// Force of the fluid on one boundary particle: minus the momentum its fluid neighbours receive
// from it in the fluid pass, m_f * (pair acceleration of f due to the wall particle). Summed over
// a body this is exactly the reaction of what the fluid feels (pressure and viscous terms).
#pragma once
#include "physics/ParticleInteraction.h"

namespace vrsph {

template <class F>
VRSPH_HD Freal3 boundParticleForce(int a, const InteractionView& v) {
  const SimParams& p = v.params;
  const Real3 pa = v.boundGrid.pos[a];
  const PairSide sb{v.bound.vel[a], v.bound.rho[a], v.bound.press[a], p.massBound, v.bound.viscVel[a]};
  FluidSums s;
  forEachNeighbour(v.fluidGrid, pa, [&](int f, Freal3 rab, freal r2) {
    if (r2 <= freal(0)) return;
    const PairSide sf{v.fluid.vel[f], v.fluid.rho[f], v.fluid.press[f], p.massFluid, v.fluid.vel[f]};
    fluidPair<F, true>(p, -rab, r2, sf, sb, s);  // as the fluid pass: r_fa = x_f - x_a
  });
  return -p.massFluid * s.ace;
}

/// Moment about center of force f acting at x (r x f, r = x - center).
VRSPH_HD Real3 bodyMoment(Real3 x, Real3 center, Real3 f) {
  const Real3 r = x - center;
  return make3(r.y * f.z - r.z * f.y, r.z * f.x - r.x * f.z, r.x * f.y - r.y * f.x);
}

}  // namespace vrsph
