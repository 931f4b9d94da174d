// Per-particle interaction: the gather over one particle's neighbours, written once and run by
// the CPU solver (an OpenMP loop) and the GPU solver (one thread per particle) alike.
#pragma once
#include "physics/GridView.h"
#include "physics/PairTerms.h"

namespace vrsph {

/// Read-only particle fields in cell order. The grid's pos is the same array as pos.
struct ParticleFields {
  const Real3* vel = nullptr;
  const real* rho = nullptr;
  const real* press = nullptr;
  int count = 0;
};

/// What the fluid interaction writes, indexed like the fluid particles.
struct FluidDerivatives {
  Real3* ace = nullptr;
  real* drho = nullptr;
  real* viscDt = nullptr;
  Real3* gradC = nullptr;  // only with shifting
  real* divR = nullptr;    // only with shifting
};

struct InteractionView {
  SimParams params;
  GridView fluidGrid, boundGrid;
  ParticleFields fluid, bound;
};

template <class F>
VRSPH_HD void interactFluidParticle(int a, const InteractionView& v, const FluidDerivatives& out) {
  const SimParams& p = v.params;
  const Real3 pa = v.fluidGrid.pos[a];
  const PairSide sa{v.fluid.vel[a], v.fluid.rho[a], v.fluid.press[a], p.massFluid};
  FluidSums s;
  forEachNeighbour(v.fluidGrid, pa, [&](int b, Real3 rab, real r2) {
    if (r2 <= real(0)) return;
    const PairSide sb{v.fluid.vel[b], v.fluid.rho[b], v.fluid.press[b], p.massFluid};
    fluidPair<F, false>(p, rab, r2, sa, sb, s);
  });
  if (v.bound.count > 0) {  // uniform per launch: a case without walls skips the pass entirely
    forEachNeighbour(v.boundGrid, pa, [&](int b, Real3 rab, real r2) {
      if (r2 <= real(0)) return;
      const PairSide sb{v.bound.vel[b], v.bound.rho[b], v.bound.press[b], p.massBound};
      fluidPair<F, true>(p, rab, r2, sa, sb, s);
    });
  }
  out.ace[a] = s.ace + p.gravity;
  out.drho[a] = s.drho;
  out.viscDt[a] = s.viscDt;
  if constexpr (F::shifting) {
    out.gradC[a] = s.gradC;
    out.divR[a] = s.divR;
  }
}

/// Density rate of a boundary particle (DBC) from its fluid neighbours.
template <class F>
VRSPH_HD void interactBoundParticle(int a, const InteractionView& v, real* drhoOut) {
  const SimParams& p = v.params;
  const Real3 pa = v.boundGrid.pos[a];
  const PairSide sa{v.bound.vel[a], v.bound.rho[a], v.bound.press[a], p.massBound};
  real drho = 0;
  forEachNeighbour(v.fluidGrid, pa, [&](int b, Real3 rab, real r2) {
    if (r2 <= real(0)) return;
    const PairSide sb{v.fluid.vel[b], v.fluid.rho[b], v.fluid.press[b], p.massFluid};
    drho += boundPairDrho<F>(p, rab, r2, sa, sb);
  });
  drhoOut[a] = drho;
}

}  // namespace vrsph
