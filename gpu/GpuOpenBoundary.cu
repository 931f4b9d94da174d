// Open boundaries of the GPU backend, the twin of cpu/CpuOpenBoundary.cpp: buffer values at IP
// (after the sort) and the zone transitions at the end of a step. New particles are numbered by an
// exclusive scan of the spawn flags over the particle order before the removals, and appended after
// the kept particles: the CPU's order and ids.
#include <algorithm>

#include "core/FeatureDispatch.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuKernels.cuh"
#include "gpu/GpuSubdomain.h"
#include "physics/BufferRole.h"
#include "physics/OpenBoundary.h"

namespace vrsph::gpu {

namespace {

using ZoneTable = KernelTable<OpenZone, kMaxZones>;  // the zones by value

/// Reads fluid (zone 0) only, writes buffers only: vel and rho are read and written in place.
template <KernelType K>
__global__ void bufferStateKernel(ZoneTable t, GridView g, SimParams p, int n, freal* rho, Freal3* vel,
                                  const std::uint8_t* __restrict__ zone) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || !isOpenRole(zone[i])) return;
  openBufferState<K>(t.item[zone[i] - 1], g, rho, vel, zone, p, g.pos[i], vel[i], rho[i]);
}

/// keep[i] = not removed; spawn[i] = a new buffer particle of zone spawnZone[i] appears behind i;
/// zone[i] becomes the particle's zone afterwards. counts: {removed, spawned}.
__global__ void transitionKernel(ZoneTable t, int n, const Real3* __restrict__ pos,
                                 std::uint8_t* __restrict__ zone, int* __restrict__ keep,
                                 int* __restrict__ spawn, std::uint8_t* __restrict__ spawnZone,
                                 int* __restrict__ counts) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (isVresRole(zone[i])) {  // an interface's buffer: the coupling's rules (GpuVres.cu)
    spawn[i] = 0, spawnZone[i] = 0, keep[i] = 1;
    return;
  }
  int next = 0;
  const int ev = zoneTransition(t.item, t.n, zone[i], pos[i], &next);
  const bool born = ev == kZoneToFluid;
  spawn[i] = born;
  spawnZone[i] = born ? zone[i] : 0;
  keep[i] = ev != kZoneRemove;
  zone[i] = static_cast<std::uint8_t>(next);
  if (ev == kZoneRemove) atomicAdd(&counts[0], 1);
  if (born) atomicAdd(&counts[1], 1);
}

struct Born {
  Real3* pos;
  Freal3* vel;
  freal* rho;
  std::int32_t* mk;
  ParticleId* id;
  std::uint8_t* zone;
};

/// The new particle of rank rank[i]: behind its parent, with the parent's velocity, density and mk.
__global__ void spawnKernel(ZoneTable t, int n, ParticleId firstId, const int* __restrict__ spawn,
                            const int* __restrict__ rank, const std::uint8_t* __restrict__ spawnZone,
                            const Real3* __restrict__ pos, const Freal3* __restrict__ vel,
                            const freal* __restrict__ rho, const std::int32_t* __restrict__ mk, Born b) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || !spawn[i]) return;
  const int k = rank[i];
  b.pos[k] = zoneSpawnPosition(t.item[spawnZone[i] - 1], pos[i]);
  b.vel[k] = vel[i];
  b.rho[k] = rho[i];
  b.mk[k] = mk[i];
  b.id[k] = firstId + static_cast<ParticleId>(k);
  b.zone[k] = spawnZone[i];
}

}  // namespace

void GpuSubdomain::updateBuffers() {
  for (std::size_t k = 0; k < zones_.size(); ++k) zones_[k].velocity = opt_.zones[k].velocityAt(time_);
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  GridView g = grid_;
  g.cellStart = sort_.cellStart();
  g.pos = pos_.data();
  const ZoneTable t = kernelTable<kMaxZones>(zones_);
  dispatchKernel(opt_.kernel, [&](auto kernelTag) {
    bufferStateKernel<decltype(kernelTag)::value>
        <<<blocksFor(nf), kBlock>>>(t, g, p_, nf, rho_.data(), vel_.data(), zone_.data());
  });
  VRSPH_CUDA_LAUNCHED(bufferStateKernel);
}

void GpuSubdomain::applyZoneTransitions(double tEnd) {
  time_ = tEnd;
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  const ZoneTable t = kernelTable<kMaxZones>(zones_);
  keep_.resize(nf);
  dst_.resize(nf);
  spawn_.resize(nf);
  rank_.resize(nf);
  spawnZone_.resize(nf);
  counts_.zero();
  transitionKernel<<<blocksFor(nf), kBlock>>>(t, nf, pos_.data(), zone_.data(), keep_.data(), spawn_.data(),
                                              spawnZone_.data(), counts_.data());
  VRSPH_CUDA_LAUNCHED(transitionKernel);
  int counts[2] = {0, 0};
  copyDeviceToHost(counts, counts_.data(), sizeof counts);
  const int nRemove = counts[0], nSpawn = counts[1];
  if (nSpawn > 0) {  // from the state before the removals, as the CPU
    exclusiveSum(spawn_.data(), rank_.data(), nf);
    bornPos_.resize(nSpawn);
    bornVel_.resize(nSpawn);
    bornRho_.resize(nSpawn);
    bornMk_.resize(nSpawn);
    bornId_.resize(nSpawn);
    bornZone_.resize(nSpawn);
    const Born b{bornPos_.data(), bornVel_.data(), bornRho_.data(),
                 bornMk_.data(),  bornId_.data(),  bornZone_.data()};
    spawnKernel<<<blocksFor(nf), kBlock>>>(t, nf, ids().take(static_cast<std::uint64_t>(nSpawn)),
                                           spawn_.data(), rank_.data(), spawnZone_.data(), pos_.data(),
                                           vel_.data(), rho_.data(), mk_.data(), b);
    VRSPH_CUDA_LAUNCHED(spawnKernel);
  }
  if (nRemove > 0) {
    compactFluid(nf, nf - nRemove);
    removed_ += static_cast<std::uint64_t>(nRemove);
  }
  if (nSpawn > 0) {
    appendBorn();
    created_ += static_cast<std::uint64_t>(nSpawn);
  }
}

void GpuSubdomain::appendBorn() {
  append(pos_, bornPos_);
  append(vel_, bornVel_);
  append(rho_, bornRho_);
  append(mk_, bornMk_);
  append(id_, bornId_);
  append(zone_, bornZone_);
  if (opt_.integrator == Integrator::Verlet) {  // the new particles' previous state is their state
    append(velM1_, bornVel_);
    append(rhoM1_, bornRho_);
  }
}

}  // namespace vrsph::gpu
