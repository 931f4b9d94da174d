// The interaction kernels: one thread per particle, each calling the shared per-particle gather
// (physics/ParticleInteraction.h) that the CPU's OpenMP loop calls. Included by the generated
// GpuInteraction<Kernel><Visco>.cu files, which instantiate launchInteraction<F>.
#pragma once
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuInteraction.h"

#ifndef VRSPH_CUDA_MIN_BLOCKS
#define VRSPH_CUDA_MIN_BLOCKS 1
#endif

namespace vrsph::gpu {

template <class F>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    boundInteractionKernel(InteractionView v, real* __restrict__ drho, Real3* __restrict__ viscVel, int n) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < n) interactBoundParticle<F>(a, v, drho, viscVel);
}

template <class F>
__global__ void __launch_bounds__(kBlock, VRSPH_CUDA_MIN_BLOCKS)
    fluidInteractionKernel(InteractionView v, FluidDerivatives out, StabilityCriteria* __restrict__ crit,
                           int n) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  interactFluidParticle<F>(a, v, out);
  // The per-particle terms of the CPU's max-reduction, reduced afterwards with CUB.
  StabilityCriteria c;
  c.aceMax = norm(out.ace[a]);
  c.viscDtMax = out.viscDt[a];
  c.velMax = norm(v.fluid.vel[a]);
  crit[a] = c;
}

template <class F>
void launchInteraction(const InteractionArgs& a) {
  if (a.nBound > 0) {  // first: the fluid pass reads the walls' no-slip velocity
    boundInteractionKernel<F><<<blocksFor(a.nBound), kBlock>>>(a.view, a.boundDrho, a.boundViscVel, a.nBound);
    VRSPH_CUDA_LAUNCHED(boundInteractionKernel);
  }
  if (a.nFluid > 0) {
    fluidInteractionKernel<F><<<blocksFor(a.nFluid), kBlock>>>(a.view, a.out, a.crit, a.nFluid);
    VRSPH_CUDA_LAUNCHED(fluidInteractionKernel);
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
