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

/// Adds the corrected sums of boundary particle a's ghost node (at pos + ghost[a]) over the fluid
/// near it, split as addCorrectedSums: every fluid-array particle but a VRes margin's is a donor
/// (the margin's values are Shepard's). Nothing for a particle without a ghost (zero offset).
template <KernelType K, int kLanes = 1, bool kDealt = false>
VRSPH_HD void addMdbcSums(int a, const InteractionView& v, const Real3* ghost, int lane, CorrectedSums* s) {
  const Real3 off = ghost[a];
  if (norm2(off) <= 0) return;
  addCorrectedSums<K, false, kLanes, kDealt>(v.fluidGrid, v.fluid.rho, v.fluid.vel, v.params,
                                             v.boundGrid.pos[a] + off, v.fluid.role, kVresMarginRole, lane,
                                             s);
}

/// Density and viscous velocity of boundary particle a from its ghost node's sums (addMdbcSums).
/// A particle without a ghost or without fluid near its ghost keeps rho0 and its wall velocity.
VRSPH_HD void mdbcFromSums(int a, const InteractionView& v, const Real3* ghost, int slip,
                           const CorrectedSums& sums, freal* rhoOut, Freal3* viscVelOut) {
  const SimParams& p = v.params;
  const Real3 off = ghost[a];
  const Freal3 vWall = v.bound.vel[a];
  const real len2 = norm2(off);
  const PointSample s = len2 > 0 ? correctedSample(sums, p) : PointSample{};
  if (len2 <= 0 || s.order < 0) {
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

/// Density and viscous velocity of boundary particle a, its ghost's neighbours split over kLanes
/// as a GPU group of the subdomain's lanes splits them (physics/LaneSplit.h; summed in the same
/// tree, so both backends give the same bits). A wall holds a few hundred to a few thousand
/// particles: one thread each kept a GPU's step waiting on their neighbour loops (the 2D
/// cylinder's walls took 0.11 ms a pass, docs/results/lts.md "Launch overhead").
template <KernelType K, int kLanes = 1>
VRSPH_HD void mdbcBoundParticle(int a, const InteractionView& v, const Real3* ghost, int slip, freal* rhoOut,
                                Freal3* viscVelOut) {
  CorrectedSums s[kLanes];
  addMdbcSums<K, kLanes, kLanes != 1>(a, v, ghost, 0, s);
  combineLanes<kLanes>(s);
  mdbcFromSums(a, v, ghost, slip, s[0], rhoOut, viscVelOut);
}

}  // namespace vrsph
