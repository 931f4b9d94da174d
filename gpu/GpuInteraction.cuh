// The interaction kernels: one thread per particle, each calling the shared per-particle gather
// (physics/ParticleInteraction.h) that the CPU's OpenMP loop calls. Included by the generated
// GpuInteraction<Kernel><Visco>.cu files, which instantiate launchInteraction<F>.
#pragma once
#include <cub/block/block_reduce.cuh>
#include <stdexcept>

#include "gpu/GpuCheck.cuh"
#include "gpu/GpuExclusion.cuh"
#include "gpu/GpuInteraction.h"
#include "gpu/GpuLanes.cuh"
#include "physics/BodyForce.h"
#include "physics/BufferRole.h"
#include "physics/Eos.h"
#include "physics/Mdbc.h"

#ifndef VRSPH_CUDA_MIN_BLOCKS
#define VRSPH_CUDA_MIN_BLOCKS 1
#endif

namespace vrsph::gpu {

template <class F>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    boundInteractionKernel(InteractionView v, freal* __restrict__ drho, Freal3* __restrict__ viscVel, int n) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < n) interactBoundParticle<F>(a, v, drho, viscVel);
}

/// max(*a, v) for v >= 0 (and *a >= 0), exact: non-negative floats order as their bit patterns.
__device__ inline void atomicMaxNonNegative(double* a, double v) {
  atomicMax(reinterpret_cast<unsigned long long*>(a),
            static_cast<unsigned long long>(__double_as_longlong(v + 0.0)));
}
__device__ inline void atomicMaxNonNegative(float* a, float v) {
  atomicMax(reinterpret_cast<unsigned int*>(a), __float_as_uint(v + 0.0f));
}

/// Folds the block's maxima of the CPU's per-particle criteria into the running maximum *crit
/// with one atomic per criterion and block, so no reduction pass follows the kernel. The criteria
/// are >= 0, where the order of doubles is that of their bits as unsigned integers (+ 0 turns a
/// -0 into +0). Every thread of the block calls it; those without a particle bring the identity
/// (zeros).
__device__ inline void foldCriteria(const StabilityCriteria& c, StabilityCriteria* crit) {
  using BlockMax = cub::BlockReduce<StabilityCriteria, kBlock>;
  __shared__ typename BlockMax::TempStorage temp;
  const StabilityCriteria m = BlockMax(temp).Reduce(c, MaxCriteria{});
  if (threadIdx.x == 0) {
    atomicMaxNonNegative(&crit->aceMax, m.aceMax);
    atomicMaxNonNegative(&crit->viscDtMax, m.viscDtMax);
    atomicMaxNonNegative(&crit->velMax, m.velMax);
  }
}

/// The fluid pass, a thread per particle; its criteria folded in (foldCriteria). With kFused, the
/// corrector (FusedCorrector) follows the sums instead of storing them.
template <class F, bool kFused>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    fluidInteractionKernel(InteractionView v, FluidDerivatives out, const std::uint8_t* zone,
                           StabilityCriteria* __restrict__ crit, FusedCorrector cor, int n) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  // Read before the pair loop: the flag kept across it costs no spills, a read after it does (and
  // so would __restrict__ on zone, which lets the compiler sink the read).
  const int role = a < n && zone ? zone[a] : 0;
  const bool buffer = role != 0;
  StabilityCriteria c;
  if (a < n) {
    if constexpr (kFused) {
      static_assert(!F::shifting, "the fused corrector has no shifting (its D needs the step's velMax)");
      const FluidSums s = fluidParticleSums<F>(a, v);
      const Freal3 ace = s.ace + v.params.gravity;
      c.aceMax = norm(ace);
      c.viscDtMax = s.viscDt;
      c.velMax = norm(v.fluid.vel[a]);
      Real3 x;
      Freal3 u;
      freal r = v.fluid.rho[a];
      correctFluidParticle(a, cor.dt, v.params, v.fluidGrid, cor.pos0[a], cor.vel0[a], cor.rho0[a], ace,
                           s.drho, Freal3{}, FlagOut{nullptr, nullptr, cor.counts}, cor.cellKeys, x, u, r);
      cor.pos0[a] = x;
      cor.vel0[a] = u;
      cor.rho0[a] = r;
    } else {
      interactParticle<F>(a, role, v, out);
      // A buffer particle's acceleration is 0 (VRes) or zeroed afterwards (open): 0 enters the max.
      c.aceMax = norm(out.ace[a]);
      if (buffer) c.aceMax = 0;
      c.viscDtMax = out.viscDt[a];
      c.velMax = norm(v.fluid.vel[a]);
    }
  }
  foldCriteria(c, crit);
}

/// The fluid pass of a variable-resolution subdomain (InteractionArgs::lanes): kLanes threads per
/// particle, each summing a share of its neighbours (addParticleSumsOfLane), added by shuffles in
/// the tree the CPU's interactParticleInLanes takes; the group's first lane writes the rates and
/// brings the particle's criteria to the block's maximum, the others bring zeros.
template <class F, int kLanes>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    fluidInteractionLanesKernel(InteractionView v, FluidDerivatives out, const std::uint8_t* zone,
                                StabilityCriteria* __restrict__ crit, int n) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int a = t / kLanes, lane = t % kLanes;
  const int role = a < n && zone ? zone[a] : 0;
  FluidSums s;
  if (a < n) addParticleSumsOfLane<F, kLanes>(a, role, v, lane, s);
  reduceLanes<kLanes, F::shifting>(s);
  StabilityCriteria c;
  if (a < n && lane == 0) {
    writeParticle<F>(a, role, s, v, out);
    c.aceMax = role != 0 ? 0 : norm(out.ace[a]);  // a buffer particle (either kind) brings 0
    c.viscDtMax = out.viscDt[a];
    c.velMax = norm(v.fluid.vel[a]);
  }
  foldCriteria(c, crit);
}

/// mDBC wall pass, then the wall's pressure from its new density (per particle, as the CPU's two
/// loops: nothing else reads the wall pressure in between).
template <KernelType K>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    mdbcBoundKernel(InteractionView v, const Real3* __restrict__ ghost, int slip, freal* __restrict__ rho,
                    freal* __restrict__ press, Freal3* __restrict__ viscVel, int n) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  mdbcBoundParticle<K>(a, v, ghost, slip, rho, viscVel);
  const SimParams& p = v.params;
  press[a] = momentumPressure(rho[a], p.rho0, p.B, p.gamma, p.pBackground);
}

/// The same with kLanes threads per wall particle splitting its ghost node's neighbours (the
/// subdomain's lanes, as the fluid pass's): every thread of a warp reaches the shuffles.
template <KernelType K, int kLanes>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    mdbcBoundLanesKernel(InteractionView v, const Real3* __restrict__ ghost, int slip,
                         freal* __restrict__ rho, freal* __restrict__ press, Freal3* __restrict__ viscVel,
                         int n) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int a = t / kLanes, lane = t % kLanes;
  CorrectedSums s;
  if (a < n) addMdbcSums<K, kLanes>(a, v, ghost, lane, &s);
  reduceLanes<kLanes>(s);
  if (a >= n || lane != 0) return;
  mdbcFromSums(a, v, ghost, slip, s, rho, viscVel);
  const SimParams& p = v.params;
  press[a] = momentumPressure(rho[a], p.rho0, p.B, p.gamma, p.pBackground);
}

/// Buffer particles move with their imposed or extrapolated velocity only (the fluid pass already
/// took their zero acceleration into the stability maximum, as on the CPU).
template <bool kShift>
__global__ void zeroBufferKernel(const std::uint8_t* __restrict__ zone, FluidDerivatives out, int n) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  // An interface's buffer particles took no rates (interactVresBufferParticle) and are shifted.
  if (a >= n || !isOpenRole(zone[a])) return;
  out.ace[a] = Freal3{};
  out.drho[a] = 0;
  if constexpr (kShift) out.gradC[a] = Freal3{};
}

template <class F>
__global__ void bodyTermKernel(InteractionView v, const int* __restrict__ idx,
                               const Real3* __restrict__ center, BodyTerm* __restrict__ out, int n) {
  const int e = blockIdx.x * blockDim.x + threadIdx.x;
  if (e >= n) return;
  const int a = idx[e];
  const Real3 f = toReal3(boundParticleForce<F>(a, v));  // summed per body in real
  out[e] = BodyTerm{f, bodyMoment(v.boundGrid.pos[a], center[e], f)};
}

template <class F>
void launchInteraction(const InteractionArgs& a) {
  if (a.nBound > 0) {  // first: the fluid pass reads the walls' density (mDBC) and viscous velocity
    if (a.mdbcSlip > 0 && a.lanes == kInteractionLanes) {
      mdbcBoundLanesKernel<F::kernel, kInteractionLanes><<<blocksFor(a.nBound * kInteractionLanes), kBlock>>>(
          a.view, a.ghost, a.mdbcSlip, a.boundRho, a.boundPress, a.boundViscVel, a.nBound);
      VRSPH_CUDA_LAUNCHED(mdbcBoundLanesKernel);
    } else if (a.mdbcSlip > 0) {
      mdbcBoundKernel<F::kernel><<<blocksFor(a.nBound), kBlock>>>(a.view, a.ghost, a.mdbcSlip, a.boundRho,
                                                                  a.boundPress, a.boundViscVel, a.nBound);
      VRSPH_CUDA_LAUNCHED(mdbcBoundKernel);
    } else {
      boundInteractionKernel<F>
          <<<blocksFor(a.nBound), kBlock>>>(a.view, a.boundDrho, a.boundViscVel, a.nBound);
      VRSPH_CUDA_LAUNCHED(boundInteractionKernel);
    }
  }
  if (a.nFluid > 0) {
    if (a.corrector.pos0) {
      if constexpr (F::shifting) {
        throw std::logic_error("GPU backend: the fused corrector was asked for with shifting");
      } else {
        if (a.zone)
          throw std::logic_error("GPU backend: the fused corrector was asked for with open boundaries");
        fluidInteractionKernel<F, true>
            <<<blocksFor(a.nFluid), kBlock>>>(a.view, a.out, a.zone, a.crit, a.corrector, a.nFluid);
      }
    } else if (a.lanes == kInteractionLanes) {
      fluidInteractionLanesKernel<F, kInteractionLanes>
          <<<blocksFor(a.nFluid * kInteractionLanes), kBlock>>>(a.view, a.out, a.zone, a.crit, a.nFluid);
    } else {
      fluidInteractionKernel<F, false>
          <<<blocksFor(a.nFluid), kBlock>>>(a.view, a.out, a.zone, a.crit, a.corrector, a.nFluid);
    }
    VRSPH_CUDA_LAUNCHED(fluidInteractionKernel);
    if (a.zone) {
      zeroBufferKernel<F::shifting><<<blocksFor(a.nFluid), kBlock>>>(a.zone, a.out, a.nFluid);
      VRSPH_CUDA_LAUNCHED(zeroBufferKernel);
    }
  }
  if (a.nBodyTerms > 0) {
    bodyTermKernel<F>
        <<<blocksFor(a.nBodyTerms), kBlock>>>(a.view, a.bodyIdx, a.bodyCenter, a.bodyTerms, a.nBodyTerms);
    VRSPH_CUDA_LAUNCHED(bodyTermKernel);
  }
}

}  // namespace vrsph::gpu

/// Explicit instantiations for one kernel and viscosity, every density diffusion and shifting.
#define VRSPH_GPU_INSTANTIATE_DS(K, V)                                                                       \
  namespace vrsph::gpu {                                                                                     \
  template void launchInteraction<Features<K, V, DensityDiffusionType::None, false>>(                        \
      const InteractionArgs&);                                                                               \
  template void launchInteraction<Features<K, V, DensityDiffusionType::None, true>>(const InteractionArgs&); \
  template void launchInteraction<Features<K, V, DensityDiffusionType::Molteni, false>>(                     \
      const InteractionArgs&);                                                                               \
  template void launchInteraction<Features<K, V, DensityDiffusionType::Molteni, true>>(                      \
      const InteractionArgs&);                                                                               \
  template void launchInteraction<Features<K, V, DensityDiffusionType::Fourtakas, false>>(                   \
      const InteractionArgs&);                                                                               \
  template void launchInteraction<Features<K, V, DensityDiffusionType::Fourtakas, true>>(                    \
      const InteractionArgs&);                                                                               \
  template void launchInteraction<Features<K, V, DensityDiffusionType::FourtakasFull, false>>(               \
      const InteractionArgs&);                                                                               \
  template void launchInteraction<Features<K, V, DensityDiffusionType::FourtakasFull, true>>(                \
      const InteractionArgs&);                                                                               \
  }
