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

/// counts[3 j + e - 1] for event e (VresEvent) at interface j, then the removals in all: zeroed
/// by the corrector, which reads them (kCalls).
constexpr int kRemovedAt = 3 * kMaxVresInterfaces;
constexpr int kFlagsAt = kRemovedAt + 1;  // the exclusion flags' {non-finite, excluded} at COR
constexpr int kCalls = kFlagsAt + 2;
constexpr int kListsAt = kCalls;  // the lengths of a fill's two lists (buffer, margin)
/// Then per interface j the fills' {sampled, lowered, removed} since the last takeInterfaceEvents,
/// which reads them back once for all the fills of a VR.
constexpr int kFillStatsAt = kListsAt + 2;
constexpr int kFillStats = 3;
constexpr int kCounts = kFillStatsAt + kFillStats * kMaxVresInterfaces;

void zeroCalls(DeviceArray<int>& counts) {
  deviceZero(counts.data(), kCalls * sizeof(int));
}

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
/// from the partner; keep[i] = 0 for those to remove; stats (the interface's {sampled, lowered,
/// removed}) accumulate. velStart/rhoStart (the stored start of the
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
               int* __restrict__ stats) {
  constexpr int kL = kFillLanes<kOrder, kLanes>;
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int n = *count;
  if (t == 0 && n > 0) atomicAdd(&stats[0], n);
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
  if (p.order < kOrder) atomicAdd(&stats[1], 1);
  if (velStart != nullptr) {
    vresRefillMidStep(p, w, vel[i], rho[i], velStart[i], rhoStart[i]);
  } else if (!vresRefill(p, w, vel[i], rho[i])) {
    keep[i] = 0;
    atomicAdd(&stats[2], 1);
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
  vresCounts_.zero();
}

void GpuSubdomain::applyVresTransitionsAndExclude(double tEnd, const char* finiteCheck) {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  why_.resize(nf);
  keep_.resize(nf);
  dst_.resize(nf);
  zeroCalls(vresCounts_);
  vresTransitionFlagKernel<<<blocksFor(nf), kBlock>>>(
      kernelTable<kMaxVresInterfaces>(opt_.interfaces), nf, p_, finiteCheck != nullptr, pos_.data(),
      vel_.data(), rho_.data(), zone_.data(),
      FlagOut{why_.data(), keep_.data(), vresCounts_.data() + kFlagsAt}, vresCounts_.data());
  VRSPH_CUDA_LAUNCHED(vresTransitionFlagKernel);
  int c[kCalls];  // the one round trip of this corrector
  copyDeviceToHost(c, vresCounts_.data(), sizeof c);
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
  hostSamples_.push_back(std::make_unique<PinnedVector<InterfaceSample>>());
  hostSamples_.back()->resize(points.size());
  requested_.push_back(0);
  return static_cast<int>(samplePoints_.size()) - 1;
}

void GpuSubdomain::requestSamples(int set) {
  const std::size_t k = static_cast<std::size_t>(set);
  const DeviceArray<Real3>& points = samplePoints_.at(k);
  const int n = static_cast<int>(points.size());
  requested_[k] = 1;
  if (n == 0) return;
  const CouplingSource s = couplingSource();
  // Grown once to the largest set: a later request's kernel writes it only after this request's
  // copy has read it (stream order).
  if (points.size() > samples_.size()) samples_.resize(points.size());
  dispatchKernel(opt_.kernel, [&](auto kernelTag) {
    withLanes(opt_.lanes, [&](auto lanes) {
      constexpr int kL = decltype(lanes)::value;
      sampleKernel<decltype(kernelTag)::value, kL>
          <<<blocksFor(n * kL), kBlock>>>(s, n, points.data(), samples_.data());
    });
  });
  VRSPH_CUDA_LAUNCHED(sampleKernel);
  copyDeviceToHostAsync(hostSamples_[k]->data(), samples_.data(), points.size() * sizeof(InterfaceSample));
  samplesCopied_.record();
}

const InterfaceSample* GpuSubdomain::sampleFluid(int set) {
  const std::size_t k = static_cast<std::size_t>(set);
  if (!requested_.at(k)) requestSamples(set);
  requested_[k] = 0;
  samplesCopied_.wait();  // at once for all sets requested together
  return hostSamples_[k]->data();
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

void GpuSubdomain::fillBuffer(const CouplingSource& partner, int iface, FillMode mode) {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  keep_.resize(nf);
  dst_.resize(nf);
  // The VR's first step-end fill here: nothing marked yet (a mid-step removes nothing: keep_ is
  // not read then).
  if (!mode.midStep && !fillMarking_) {
    setAll(keep_, nf, 1);
    fillMarking_ = true;
  }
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
  int* stats = vresCounts_.data() + kFillStatsAt + kFillStats * iface;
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
        kernel<<<blocksFor(nf * lanes), kBlock>>>(partner, lists[l], counts + l, pos_.data(), mode.weight,
                                                  vel_.data(), rho_.data(),
                                                  mode.midStep ? vel0_.data() : nullptr,
                                                  mode.midStep ? rho0_.data() : nullptr, keep_.data(), stats);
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
  // Every interface's counts so far, queued back: takeInterfaceEvents reads the latest copy.
  fillCounts_.resize(kFillStats * kMaxVresInterfaces);
  copyDeviceToHostAsync(fillCounts_.data(), vresCounts_.data() + kFillStatsAt,
                        fillCounts_.size() * sizeof(int));
  fillCountsCopied_.record();
  fillsQueued_ = true;
}

std::vector<Subdomain::InterfaceEvents> GpuSubdomain::takeInterfaceEvents() {
  if (fillsQueued_) {
    // The first subdomain's wait ends when every fill of the VR has, on every subdomain (they were
    // all queued before any take).
    fillCountsCopied_.wait();
    const int* c = fillCounts_.data();
    int removed = 0;
    for (std::size_t j = 0; j < ifaceEvents_.size(); ++j) {
      InterfaceEvents& e = ifaceEvents_[j];
      e.sampled += static_cast<std::uint64_t>(c[kFillStats * j]);
      e.lowered += static_cast<std::uint64_t>(c[kFillStats * j + 1]);
      e.removed += static_cast<std::uint64_t>(c[kFillStats * j + 2]);
      removed += c[kFillStats * j + 2];
    }
    deviceZero(vresCounts_.data() + kFillStatsAt, fillCounts_.size() * sizeof(int));
    const int nf = static_cast<int>(pos_.size());
    if (removed > 0) {
      compactFluid(nf, nf - removed);
      sortStale_ = true;
    }
    fillsQueued_ = fillMarking_ = false;
  }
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
