// Per-particle interaction: the gather over one particle's neighbours, written once and run by
// the CPU solver (an OpenMP loop) and the GPU solver (one thread per particle) alike.
#pragma once
#include "physics/BufferRole.h"
#include "physics/GridView.h"
#include "physics/LaneSplit.h"
#include "physics/PairTerms.h"

namespace vrsph {

/// Read-only particle fields in cell order. The grid's pos is the same array as pos.
struct ParticleFields {
  const Freal3* vel = nullptr;
  const freal* rho = nullptr;
  const freal* press = nullptr;
  int count = 0;
  const Freal3* viscVel = nullptr;     // walls: velocity for the viscous terms (fluid: vel)
  const std::uint8_t* role = nullptr;  // fluid, when it has roles (physics/BufferRole.h)
};

/// What the fluid interaction writes, indexed like the fluid particles.
struct FluidDerivatives {
  Freal3* ace = nullptr;
  freal* drho = nullptr;
  freal* viscDt = nullptr;
  Freal3* gradC = nullptr;  // only with shifting
  freal* divR = nullptr;    // only with shifting
};

struct InteractionView {
  SimParams params;
  GridView fluidGrid, boundGrid;
  ParticleFields fluid, bound;
};

/// Adds fluid particle a's pairs with its fluid and wall neighbours (gravity not added) to s: all
/// of them into s[0] with kLanes = 1; lane's share into s[0] with kLanes > 1 (a GPU group of
/// kLanes threads splitting a's neighbours); with kDealt every lane's share into s[lane].
template <class F, int kLanes = 1, bool kDealt = false>
VRSPH_HD void addFluidParticleSums(int a, const InteractionView& v, int lane, FluidSums* s) {
  const SimParams& p = v.params;
  const Real3 pa = v.fluidGrid.pos[a];
  const PairSide sa{v.fluid.vel[a], v.fluid.rho[a], v.fluid.press[a], p.massFluid, v.fluid.vel[a]};
  forEachNeighbour<kLanes, kDealt>(
      v.fluidGrid, pa,
      [&](int b, Freal3 rab, freal r2, auto... l) {
        if (r2 <= freal(0)) return;
        const PairSide sb{v.fluid.vel[b], v.fluid.rho[b], v.fluid.press[b], p.massFluid, v.fluid.vel[b]};
        fluidPair<F, false>(p, rab, r2, sa, sb, s[laneOf(l...)]);
      },
      lane);
  if (v.bound.count > 0) {  // uniform per launch: a case without walls skips the pass entirely
    forEachNeighbour<kLanes, kDealt>(
        v.boundGrid, pa,
        [&](int b, Freal3 rab, freal r2, auto... l) {
          if (r2 <= freal(0)) return;
          const PairSide sb{v.bound.vel[b], v.bound.rho[b], v.bound.press[b], p.massBound,
                            v.bound.viscVel[b]};
          fluidPair<F, true>(p, rab, r2, sa, sb, s[laneOf(l...)]);
        },
        lane);
  }
}

/// The sums of fluid particle a over its fluid and wall neighbours (gravity not added).
template <class F>
VRSPH_HD FluidSums fluidParticleSums(int a, const InteractionView& v) {
  FluidSums s;
  addFluidParticleSums<F>(a, v, 0, &s);
  return s;
}

/// Adds a variable-resolution buffer particle's shifting sums (interactVresBufferParticle) to s,
/// split as addFluidParticleSums.
template <class F, int kLanes = 1, bool kDealt = false>
VRSPH_HD void addVresBufferSums(int a, const InteractionView& v, int lane, FluidSums* s) {
  const SimParams& p = v.params;
  const Real3 pa = v.fluidGrid.pos[a];
  forEachNeighbour<kLanes, kDealt>(
      v.fluidGrid, pa,
      [&](int b, Freal3 rab, freal r2, auto... l) {
        if (r2 > freal(0)) shiftOnlyPair<F, false>(p, rab, r2, p.massFluid, v.fluid.rho[b], s[laneOf(l...)]);
      },
      lane);
  if (v.bound.count > 0) {
    forEachNeighbour<kLanes, kDealt>(
        v.boundGrid, pa,
        [&](int b, Freal3 rab, freal r2, auto... l) {
          if (r2 > freal(0)) shiftOnlyPair<F, true>(p, rab, r2, p.massBound, v.bound.rho[b], s[laneOf(l...)]);
        },
        lane);
  }
}

/// Writes fluid particle a's rates from its sums.
template <class F>
VRSPH_HD void writeFluidParticle(int a, const FluidSums& s, const InteractionView& v,
                                 const FluidDerivatives& out) {
  out.ace[a] = s.ace + v.params.gravity;
  out.drho[a] = s.drho;
  out.viscDt[a] = s.viscDt;
  if constexpr (F::shifting) {
    out.gradC[a] = s.gradC;
    out.divR[a] = s.divR;
  }
}

/// Writes a variable-resolution buffer particle's: zero rates, and its shifting sums.
template <class F>
VRSPH_HD void writeVresBufferParticle(int a, const FluidSums& s, const FluidDerivatives& out) {
  out.ace[a] = Freal3{};
  out.drho[a] = 0;
  out.viscDt[a] = 0;
  if constexpr (F::shifting) {
    out.gradC[a] = s.gradC;
    out.divR[a] = s.divR;
  }
}

template <class F>
VRSPH_HD void interactFluidParticle(int a, const InteractionView& v, const FluidDerivatives& out) {
  writeFluidParticle<F>(a, fluidParticleSums<F>(a, v), v, out);
}

/// A variable-resolution buffer particle (its margin included): its velocity and density come from
/// its partner and its rates are not integrated, so of the interaction it takes only the shifting
/// sums (when shifting is on), which move it along the interface (vresShift); its rates are zero
/// and it adds nothing to the time-step criteria. Skipping the rest is most of what the buffers
/// would otherwise cost the interaction (docs/design.md, variable resolution: cost).
template <class F>
VRSPH_HD void interactVresBufferParticle(int a, const InteractionView& v, const FluidDerivatives& out) {
  FluidSums s;
  if constexpr (F::shifting) addVresBufferSums<F>(a, v, 0, &s);
  writeVresBufferParticle<F>(a, s, out);
}

/// The fluid-array particle a of role `role` (physics/BufferRole.h): the full interaction, or a
/// variable-resolution buffer particle's part of it. An open-boundary buffer particle takes the
/// full one (its rates are zeroed afterwards; its viscous criterion counts, as it always has).
template <class F>
VRSPH_HD void interactParticle(int a, int role, const InteractionView& v, const FluidDerivatives& out) {
  if (isVresRole(role))
    interactVresBufferParticle<F>(a, v, out);
  else
    interactFluidParticle<F>(a, v, out);
}

/// Adds two lanes' sums (combineLanes's step): sums add, the viscous criterion takes the larger.
VRSPH_HD void laneAdd(FluidSums& a, const FluidSums& b) {
  a.ace = a.ace + b.ace;
  a.drho = a.drho + b.drho;
  a.viscDt = largerOf(a.viscDt, b.viscDt);
  a.gradC = a.gradC + b.gradC;
  a.divR = a.divR + b.divR;
}

/// Lane's share of particle a's sums (role as interactParticle's; a buffer particle's without
/// shifting is empty).
template <class F, int kLanes>
VRSPH_HD void addParticleSumsOfLane(int a, int role, const InteractionView& v, int lane, FluidSums& s) {
  if (!isVresRole(role))
    addFluidParticleSums<F, kLanes>(a, v, lane, &s);
  else if constexpr (F::shifting)
    addVresBufferSums<F, kLanes>(a, v, lane, &s);
}

/// Writes particle a's rates from the sums of all its neighbours (role as interactParticle's).
template <class F>
VRSPH_HD void writeParticle(int a, int role, const FluidSums& s, const InteractionView& v,
                            const FluidDerivatives& out) {
  if (isVresRole(role))
    writeVresBufferParticle<F>(a, s, out);
  else
    writeFluidParticle<F>(a, s, v, out);
}

/// interactParticle with the neighbours split over kLanes lanes and their sums added in the GPU
/// group's tree (combineLanes): the host's way, in one pass, to the device's bits.
template <class F, int kLanes>
VRSPH_HD void interactParticleInLanes(int a, int role, const InteractionView& v,
                                      const FluidDerivatives& out) {
  FluidSums s[kLanes];
  if (!isVresRole(role))
    addFluidParticleSums<F, kLanes, true>(a, v, 0, s);
  else if constexpr (F::shifting)
    addVresBufferSums<F, kLanes, true>(a, v, 0, s);
  combineLanes<kLanes>(s);
  writeParticle<F>(a, role, s[0], v, out);
}

/// Density rate of a boundary particle (DBC) from its fluid neighbours, and with wall no-slip on,
/// its velocity for the viscous terms: 2 v_wall - (Shepard average of the fluid velocity).
/// Runs before the fluid pass of the same phase, which reads viscVelOut.
template <class F>
VRSPH_HD void interactBoundParticle(int a, const InteractionView& v, freal* drhoOut, Freal3* viscVelOut) {
  const SimParams& p = v.params;
  const Real3 pa = v.boundGrid.pos[a];
  const PairSide sa{v.bound.vel[a], v.bound.rho[a], v.bound.press[a], p.massBound, v.bound.vel[a]};
  freal drho = 0, wsum = 0;
  Freal3 vsum;
  const bool noSlip = p.wallNoSlip != 0;  // uniform per launch
  forEachNeighbour(v.fluidGrid, pa, [&](int b, Freal3 rab, freal r2) {
    if (r2 <= freal(0)) return;
    const PairSide sb{v.fluid.vel[b], v.fluid.rho[b], v.fluid.press[b], p.massFluid, v.fluid.vel[b]};
    drho += boundPairDrho<F>(p, rab, r2, sa, sb);
    if (noSlip) {
      const freal w = Kernel<F::kernel>::w(std::sqrt(r2) * p.invH, p.kernelNorm) * p.massFluid / sb.rho;
      wsum += w;
      vsum += w * sb.vel;
    }
  });
  drhoOut[a] = drho;
  if (noSlip) viscVelOut[a] = wsum > 0 ? 2 * sa.vel - (1 / wsum) * vsum : sa.vel;
}

}  // namespace vrsph
