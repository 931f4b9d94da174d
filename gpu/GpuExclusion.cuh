// The GPU backend's exclusion rule for one fluid particle: the CPU's finiteness check, then its
// excludeAndWrap rules in its order. Called by the flag pass at COR and, without open boundaries,
// by the symplectic corrector on the state it has just computed (saving a second read of it).
#pragma once
#include "physics/GridView.h"
#include "physics/Integrator.h"
#include "physics/ParticleFate.h"
#include "physics/SimParams.h"

namespace vrsph::gpu {

/// Where the flags go: why[i] -1 not finite, 0 kept, 1 position, 2 rhopmin, 3 rhopmax;
/// keep[i] = why[i] == 0; counts[0] += non-finite, counts[1] += excluded. why and keep null:
/// counts only (the corrector's pass, which saves writing 8 B per particle on every step).
struct FlagOut {
  int* why;
  int* keep;
  int* counts;
};

/// Flags particle i of state (x, v, rho) and wraps x into the periodic directions (not when the
/// state is not finite). Returns whether x changed.
__device__ inline bool flagParticle(int i, const SimParams& p, bool checkFinite, Real3& x, const Freal3& v,
                                    freal rho, const FlagOut& f) {
  if (checkFinite) {
    const bool ok = isfinite(x.x) && isfinite(x.y) && isfinite(x.z) && isfinite(v.x) && isfinite(v.y) &&
                    isfinite(v.z) && isfinite(rho);
    if (!ok) {
      if (f.why) f.why[i] = -1, f.keep[i] = 0;
      atomicAdd(&f.counts[0], 1);
      return false;
    }
  }
  bool moved = false;
  const int w = particleFate(p, x, rho, &moved);
  if (f.why) f.why[i] = w, f.keep[i] = w == 0;
  if (w) atomicAdd(&f.counts[1], 1);
  return moved;
}

/// The symplectic corrector of fluid particle i without open boundaries, shared by the corrector
/// pass and the IC kernel that runs it (FusedCorrector): x^{n+1} from x^n (pos0, vel0, rho0), the
/// derivatives and the predicted density r (replaced by the new one); then the counts (f.counts,
/// when set) with the periodic wrap, and the next sort's cell key (when cell is set).
__device__ inline void correctFluidParticle(int i, real dt, const SimParams& p, const GridView& grid,
                                            Real3 pos0, Freal3 vel0, freal rho0, Freal3 ace, freal drho,
                                            Freal3 shift, const FlagOut& f, int* cell, Real3& x, Freal3& u,
                                            freal& r) {
  symplecticCorrect(dt, pos0, vel0, rho0, ace, drho, shift, x, u, r);
  if (f.counts) flagParticle(i, p, true, x, u, r, f);
  if (cell) cell[i] = grid.cellOf(x);  // unused when a particle is excluded (the sort reads pos then)
}

}  // namespace vrsph::gpu
