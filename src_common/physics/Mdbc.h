// Modified dynamic boundary conditions (mDBC, English et al. 2022): a boundary particle takes the
// fluid state of its ghost node, mirrored across the wall surface along the normal, extrapolated
// back to itself; the fluid then sees a wall whose pressure continues the fluid's, without the gap
// of plain DBC.
#pragma once
#include "physics/ParticleInteraction.h"
#include "physics/PointInterpolation.h"

namespace vrsph {

/// DualSPHysics' SlipMode: 1 the wall velocity (DBC), 2 no-slip, 3 free slip.
enum MdbcSlip : int { kSlipWall = 1, kSlipNoSlip = 2, kSlipFree = 3 };

/// Density and viscous velocity of boundary particle a from its ghost node at pos + ghost[a].
/// A particle without a ghost (zero offset) or without fluid near its ghost keeps rho0 and its
/// wall velocity.
template <KernelType K>
VRSPH_HD void mdbcBoundParticle(int a, const InteractionView& v, const Real3* ghost, int slip, freal* rhoOut,
                                Freal3* viscVelOut) {
  const SimParams& p = v.params;
  const Real3 off = ghost[a];
  const Freal3 vWall = v.bound.vel[a];
  const real len2 = norm2(off);
  if (len2 <= 0) {
    rhoOut[a] = p.rho0;
    viscVelOut[a] = vWall;
    return;
  }
  const Real3 xa = v.boundGrid.pos[a];
  // Every fluid-array particle but a VRes margin's is a donor (the margin's values are Shepard's).
  const PointSample s =
      samplePoint<K>(v.fluidGrid, v.fluid.rho, v.fluid.vel, p, xa + off, v.fluid.role, kVresMarginRole);
  if (s.order < 0) {
    rhoOut[a] = p.rho0;
    viscVelOut[a] = vWall;
    return;
  }
  // The sample and its extrapolation in real (the corrected interpolation's solve); stored as freal.
  rhoOut[a] = freal(s.rhoAt(-off));
  const Freal3 vg = toFreal3(s.vel());
  if (slip == kSlipNoSlip) {
    viscVelOut[a] = 2 * vWall - vg;
  } else if (slip == kSlipFree) {  // mirror the normal component, keep the tangential one
    const Freal3 n = toFreal3((1 / std::sqrt(len2)) * off);
    viscVelOut[a] = vg - 2 * dot(vg - vWall, n) * n;
  } else {
    viscVelOut[a] = vWall;
  }
}

}  // namespace vrsph
