// Variable resolution on the GPU backend, the twin of cpu/CpuVres.cpp: the roles against the
// subdomain's interfaces at its step ends, and the coupling surface the coupler (src_mr) drives.
// A partner's view holds its device arrays and cell table, so the corrected interpolations run in
// kernels; what crosses to the host is the interface points and their samples (one per point,
// not per particle), the new particles' positions and a few counts.
#include <thrust/iterator/counting_iterator.h>
#include <thrust/iterator/discard_iterator.h>

#include <algorithm>
#include <cub/device/device_partition.cuh>
#include <cub/device/device_select.cuh>
#include <stdexcept>

#include "core/FeatureDispatch.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuExclusion.cuh"
#include "gpu/GpuKernels.cuh"
#include "gpu/GpuLanes.cuh"
#include "gpu/GpuSubdomain.h"
#include "physics/BufferRole.h"
#include "physics/PointInterpolation.h"
#include "physics/VresZone.h"

namespace vrsph::gpu {

namespace {

using VresTable = KernelTable<VresBox, kMaxVresInterfaces>;  // the interfaces by value

/// counts[3 j + e - 1] for event e (VresEvent) at interface j, then the removals in all.
constexpr int kRemovedAt = 3 * kMaxVresInterfaces;
constexpr int kLoweredAt = kRemovedAt + 1;  // fillKernel's count of samples below their order
constexpr int kListsAt = kRemovedAt + 2;    // the counts of a fill's two lists (buffer, margin)
constexpr int kFlagsAt = kListsAt + 2;      // the exclusion flags' {non-finite, excluded} at COR
constexpr int kCounts = kFlagsAt + 2;

/// The interfaces' step-end rule of fluid-array particle i, then, for a particle that stays, the
/// exclusion flags and the periodic wrap (GpuExclusion.cuh): the CPU's transitions and its
/// excludeAndWrap of what they keep, in one pass. A removed particle is no excluded one (why 0).
__global__ void vresTransitionFlagKernel(VresTable t, int n, SimParams p, bool checkFinite,
                                         Real3* __restrict__ pos, const Freal3* __restrict__ vel,
                                         const freal* __restrict__ rho, std::uint8_t* __restrict__ zone,
                                         FlagOut f, int* __restrict__ counts) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const int role = zone[i];
  if (!isOpenRole(role)) {
    const VresTransition tr = vresTransition(t.item, t.n, role, pos[i], p.dim);
    zone[i] = static_cast<std::uint8_t>(tr.role);
    if (tr.event != kVresStay) atomicAdd(&counts[3 * tr.iface + tr.event - 1], 1);
    if (tr.event == kVresRemove) {
      f.why[i] = 0, f.keep[i] = 0;
      atomicAdd(&counts[kRemovedAt], 1);
      return;
    }
  }
  Real3 x = pos[i];
  if (flagParticle(i, p, checkFinite, x, vel[i], rho[i], f)) pos[i] = x;
}

/// Resident blocks per SM asked of the sampling kernels: the first-order sums (32 doubles) need
/// about 144 registers, which leaves one block of 256 per SM; capped at 128 they take two (no
/// spills: ptxas -v).
#ifndef VRSPH_COUPLING_MIN_BLOCKS
#define VRSPH_COUPLING_MIN_BLOCKS 2
#endif
constexpr int kCouplingMinBlocks = VRSPH_COUPLING_MIN_BLOCKS;

/// The interface points' samples, kLanes threads per point.
template <KernelType K, int kLanes>
__global__ void __launch_bounds__(kBlock, kCouplingMinBlocks)
    sampleKernel(CouplingSource s, int n, const Real3* __restrict__ points,
                 InterfaceSample* __restrict__ out) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int k = t / kLanes, lane = t % kLanes;
  using L = VresLaneSampler<K, 1, kLanes, true>;
  typename L::Sums sums;
  if (k < n) L::add(points[k], s.grid, s.rho, s.vel, s.params, s.role, lane, sums);
  reduceLanes<kLanes>(sums);
  if (k < n && lane == 0) out[k] = interfaceSampleOf(L::finish(sums, s.params));
}

/// Lanes per particle of a fill of order kOrder in a subdomain of kLanes: the quadratic fit's 95
/// sums per lane would not fit a thread's registers, so it keeps one thread per particle.
template <int kOrder, int kLanes>
constexpr int kFillLanes = kOrder == 2 ? 1 : kLanes;

/// Refills the buffer or margin particles list[0..*count) (all of one role, sampled at order kOrder)
/// from the partner; keep[i] = 0 for those to remove. velStart/rhoStart (the stored start of the
/// step) are set only at a mid-step, where nothing is removed (vresRefillMidStep). Threads work
/// through the list, not the subdomain: buffer particles are a thin shell among the fluid, so a
/// thread per particle would leave most lanes of a sampling warp idle; kFillLanes threads split
/// each particle's neighbours, for the same reason. The list's length stays on the device (the
/// selection wrote it): the grid is sized for the whole subdomain and the warps past the list
/// leave at once, which costs less than the round trip that would size it (docs/results/lts.md,
/// "Launch overhead").
template <KernelType K, int kOrder, int kLanes>
__global__ void __launch_bounds__(kBlock, kOrder == 2 ? 1 : kCouplingMinBlocks)
    fillKernel(CouplingSource s, const int* __restrict__ list, const int* __restrict__ count,
               const Real3* __restrict__ pos, real w, Freal3* __restrict__ vel, freal* __restrict__ rho,
               Freal3* __restrict__ velStart, freal* __restrict__ rhoStart, int* __restrict__ keep,
               int* __restrict__ counts) {
  constexpr int kL = kFillLanes<kOrder, kLanes>;
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int n = *count;
  // Whole warps only: a lane group's shuffles below name every lane of the warp.
  if ((t & ~31) / kL >= n) return;
  const int k = t / kL, lane = t % kL;
  const int i = k < n ? list[k] : 0;
  PointSample p;
  if constexpr (kOrder == 2) {
    if (k >= n) return;
    p = vresSampleOfOrder<K, 2, 1>(pos[i], s.grid, s.rho, s.vel, s.params, s.role);
  } else {
    using L = VresLaneSampler<K, kOrder, kLanes>;
    typename L::Sums sums;
    if (k < n) L::add(pos[i], s.grid, s.rho, s.vel, s.params, s.role, lane, sums);
    reduceLanes<kLanes>(sums);
    if (k >= n || lane != 0) return;
    p = L::finish(sums, s.params);
  }
  if (p.order < kOrder) atomicAdd(&counts[kLoweredAt], 1);
  if (velStart != nullptr) {
    vresRefillMidStep(p, w, vel[i], rho[i], velStart[i], rhoStart[i]);
  } else if (!vresRefill(p, w, vel[i], rho[i])) {
    keep[i] = 0;
    atomicAdd(&counts[kRemovedAt], 1);
  }
}

/// Writes the n new margin particles at points[0..n) into the fluid arrays from index n0: all but
/// the position are the same for every new particle (and the ids consecutive), so only the
/// positions cross from the host.
struct BornVres {
  Real3* pos;
  Freal3 *vel, *velM1;  // velM1/rhoM1: Verlet only, else null
  freal *rho, *rhoM1;
  std::int32_t* mk;
  ParticleId* id;
  std::uint8_t* zone;
};

__global__ void appendVresBornKernel(int n0, int n, const Real3* __restrict__ points, ParticleId first,
                                     freal rho0, std::int32_t mk, std::uint8_t role, BornVres out) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= n) return;
  const int i = n0 + k;
  out.pos[i] = points[k];
  out.vel[i] = Freal3{};
  out.rho[i] = rho0;
  out.mk[i] = mk;
  out.id[i] = first + static_cast<ParticleId>(k);
  out.zone[i] = role;
  if (out.velM1) out.velM1[i] = Freal3{}, out.rhoM1[i] = rho0;  // the previous state is the state
}

/// Whether particle i has role a or role b (CUB's selection of a fill list).
struct HasRole {
  const std::uint8_t* zone;
  int a, b;
  __device__ bool operator()(int i) const { return zone[i] == a || zone[i] == b; }
};

}  // namespace

void GpuSubdomain::assignVresRoles(const std::vector<Real3>& pos, std::vector<std::uint8_t>& zone) {
  ifaceEvents_.assign(opt_.interfaces.size(), InterfaceEvents{});
  vresAssignRoles(opt_.interfaces.data(), static_cast<int>(opt_.interfaces.size()), p_.dim, pos.data(),
                  zone.data(), zone.size());
  vresCounts_.resize(kCounts);
}

void GpuSubdomain::applyVresTransitionsAndExclude(double tEnd, const char* finiteCheck) {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  why_.resize(nf);
  keep_.resize(nf);
  dst_.resize(nf);
  vresCounts_.zero();
  vresTransitionFlagKernel<<<blocksFor(nf), kBlock>>>(
      kernelTable<kMaxVresInterfaces>(opt_.interfaces), nf, p_, finiteCheck != nullptr, pos_.data(),
      vel_.data(), rho_.data(), zone_.data(),
      FlagOut{why_.data(), keep_.data(), vresCounts_.data() + kFlagsAt}, vresCounts_.data());
  VRSPH_CUDA_LAUNCHED(vresTransitionFlagKernel);
  const std::vector<int> c = vresCounts_.download();  // the one round trip of this corrector
  for (std::size_t j = 0; j < ifaceEvents_.size(); ++j) {
    InterfaceEvents& e = ifaceEvents_[j];
    e.toBuffer += static_cast<std::uint64_t>(c[3 * j + kVresToBuffer - 1]);
    e.toFluid += static_cast<std::uint64_t>(c[3 * j + kVresToFluid - 1]);
    e.removed += static_cast<std::uint64_t>(c[3 * j + kVresRemove - 1]);
  }
  if (c[kFlagsAt] > 0) reportNonFinite(finiteCheck);
  const int excluded = c[kFlagsAt + 1];
  if (excluded > 0) {
    reportExcluded(nf, tEnd);
    excludedCount_ += static_cast<std::uint64_t>(excluded);
  }
  const int out = c[kRemovedAt] + excluded;
  if (out > 0) compactFluid(nf, nf - out);
}

void GpuSubdomain::sortIfStale() {
  if (sortStale_) sortFluid();
}

CouplingSource GpuSubdomain::couplingSource() {
  sortIfStale();
  return couplingSourceOf(grid_, sort_.cellStart(), pos_.data(), rho_.data(), vel_.data(),
                          zone_.empty() ? nullptr : zone_.data(), p_, opt_.kernel);
}

int GpuSubdomain::addSamplePoints(const std::vector<Real3>& points) {
  samplePoints_.emplace_back(points);
  return static_cast<int>(samplePoints_.size()) - 1;
}

const std::vector<InterfaceSample>& GpuSubdomain::sampleFluid(int set) {
  const DeviceArray<Real3>& points = samplePoints_.at(static_cast<std::size_t>(set));
  const int n = static_cast<int>(points.size());
  hostSamples_.resize(points.size());
  if (n == 0) return hostSamples_.vector();
  const CouplingSource s = couplingSource();
  samples_.resize(points.size());
  dispatchKernel(opt_.kernel, [&](auto kernelTag) {
    withLanes(opt_.lanes, [&](auto lanes) {
      constexpr int kL = decltype(lanes)::value;
      sampleKernel<decltype(kernelTag)::value, kL>
          <<<blocksFor(n * kL), kBlock>>>(s, n, points.data(), samples_.data());
    });
  });
  VRSPH_CUDA_LAUNCHED(sampleKernel);
  copyDeviceToHost(hostSamples_.data(), samples_.data(), hostSamples_.size() * sizeof(InterfaceSample));
  return hostSamples_.vector();
}

void GpuSubdomain::addBufferParticles(const std::vector<Real3>& points, int iface) {
  if (points.empty()) return;
  const int n = static_cast<int>(points.size());
  const int n0 = static_cast<int>(pos_.size());
  const ParticleId first = ids().take(points.size());
  bornPos_.upload(points);  // one copy: a round trip per field was most of a VR event's host waits
  pos_.resize(n0 + n);
  vel_.resize(n0 + n);
  rho_.resize(n0 + n);
  mk_.resize(n0 + n);
  id_.resize(n0 + n);
  zone_.resize(n0 + n);
  const bool verlet = opt_.integrator == Integrator::Verlet;
  if (verlet) velM1_.resize(n0 + n), rhoM1_.resize(n0 + n);
  const BornVres out{pos_.data(),
                     vel_.data(),
                     verlet ? velM1_.data() : nullptr,
                     rho_.data(),
                     verlet ? rhoM1_.data() : nullptr,
                     mk_.data(),
                     id_.data(),
                     zone_.data()};
  appendVresBornKernel<<<blocksFor(n), kBlock>>>(n0, n, bornPos_.data(), first, p_.rho0, vresMk_,
                                                 static_cast<std::uint8_t>(kVresMarginRole + iface), out);
  VRSPH_CUDA_LAUNCHED(appendVresBornKernel);
  sortStale_ = true;
  keysReady_ = false;
}

Subdomain::BufferFill GpuSubdomain::fillBuffer(const CouplingSource& partner, int iface, FillMode mode) {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return {};
  keep_.resize(nf);
  dst_.resize(nf);
  vresCounts_.zero();
  if (!mode.midStep) setAll(keep_, nf, 1);  // a mid-step removes nothing: keep_ is not read then
  // The particles to sample, in index order (cell order, as the sampling reads the partner's
  // cells): buffer and margin in one list into dst_ (free until compactFluid) when they take the
  // same order, else the buffer's there and the margin's into fillList_; the counts at kListsAt.
  const int bufferRole = kVresRole + iface, marginRole = kVresMarginRole + iface;
  const bool shepardMargin = vresShepardMargin(opt_.interfaces[static_cast<std::size_t>(iface)], p_.support);
  const int order[2] = {vresBufferOrder(bufferRole, shepardMargin, opt_.vresOrder),
                        vresBufferOrder(marginRole, shepardMargin, opt_.vresOrder)};
  if (order[0] != order[1]) fillList_.resize(nf);  // else one list: no second array held
  int* lists[2] = {dst_.data(), fillList_.data()};
  int* counts = vresCounts_.data() + kListsAt;
  const thrust::counting_iterator<int> index(0);
  std::size_t bytes = 0;
  const auto select = [&](void* temp) {
    if (order[0] == order[1])
      return cub::DeviceSelect::If(temp, bytes, index, lists[0], counts, nf,
                                   HasRole{zone_.data(), bufferRole, marginRole});
    return cub::DevicePartition::If(temp, bytes, index, lists[0], lists[1], thrust::discard_iterator<>(),
                                    counts, nf, HasRole{zone_.data(), bufferRole, bufferRole},
                                    HasRole{zone_.data(), marginRole, marginRole});
  };
  VRSPH_CUDA_CHECK(select(nullptr));
  if (bytes > temp_.size()) temp_.resize(bytes);
  VRSPH_CUDA_CHECK(select(temp_.data()));
  for (int l = 0; l < (order[0] == order[1] ? 1 : 2); ++l) {
    dispatchKernel(partner.kernel, [&](auto kernelTag) {
      constexpr KernelType K = decltype(kernelTag)::value;
      auto launch = [&](auto kernel, int lanes) {
        kernel<<<blocksFor(nf * lanes), kBlock>>>(
            partner, lists[l], counts + l, pos_.data(), mode.weight, vel_.data(), rho_.data(),
            mode.midStep ? vel0_.data() : nullptr, mode.midStep ? rho0_.data() : nullptr, keep_.data(),
            vresCounts_.data());
      };
      if (order[l] == 2) return launch(fillKernel<K, 2, 1>, 1);
      withLanes(opt_.lanes, [&](auto lanes) {
        constexpr int kL = decltype(lanes)::value;
        if (order[l] == 0)
          launch(fillKernel<K, 0, kL>, kL);
        else
          launch(fillKernel<K, 1, kL>, kL);
      });
    });
    VRSPH_CUDA_LAUNCHED(fillKernel);
  }
  int c[4] = {0, 0, 0, 0};  // removed, lowered, the two lists' lengths: adjacent, one round trip
  copyDeviceToHost(c, vresCounts_.data() + kRemovedAt, sizeof c);
  if (c[0] > 0) {
    compactFluid(nf, nf - c[0]);
    sortStale_ = true;
  }
  return {static_cast<std::uint64_t>(c[2] + c[3]), static_cast<std::uint64_t>(c[0]),
          static_cast<std::uint64_t>(c[1])};
}

std::vector<Subdomain::InterfaceEvents> GpuSubdomain::takeInterfaceEvents() {
  std::vector<InterfaceEvents> e = ifaceEvents_;
  std::fill(ifaceEvents_.begin(), ifaceEvents_.end(), InterfaceEvents{});
  return e;
}

void GpuSubdomain::couplingWritten() {
  // The buffers' densities changed: no pressure computed before the write is current.
  fluidPressFresh_ = false;
  keysReady_ = false;
}

}  // namespace vrsph::gpu
