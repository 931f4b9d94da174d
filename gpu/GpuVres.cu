// Variable resolution on the GPU backend, the twin of cpu/CpuVres.cpp: the roles against the
// subdomain's interfaces at its step ends, and the coupling surface the coupler (src_mr) drives.
// A partner's view holds its device arrays and cell table, so the corrected interpolations run in
// kernels; what crosses to the host is the interface points and their samples (one per point,
// not per particle), the new particles' positions and a few counts.
#include <algorithm>
#include <stdexcept>

#include "core/FeatureDispatch.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuKernels.cuh"
#include "gpu/GpuSubdomain.h"
#include "physics/BufferRole.h"
#include "physics/PointInterpolation.h"
#include "physics/VresZone.h"

namespace vrsph::gpu {

namespace {

using VresTable = KernelTable<VresBox, kMaxVresInterfaces>;  // the interfaces by value

/// counts[3 j + e - 1] for event e (VresEvent) at interface j, then the removals in all.
constexpr int kRemovedAt = 3 * kMaxVresInterfaces;
constexpr int kSampledAt = kRemovedAt + 1, kLoweredAt = kRemovedAt + 2;  // fillKernel's counts

__global__ void vresTransitionKernel(VresTable t, int n, int dim, const Real3* __restrict__ pos,
                                     std::uint8_t* __restrict__ zone, int* __restrict__ keep,
                                     int* __restrict__ counts) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keep[i] = 1;
  const int role = zone[i];
  if (isOpenRole(role)) return;
  const VresTransition tr = vresTransition(t.item, t.n, role, pos[i], dim);
  zone[i] = static_cast<std::uint8_t>(tr.role);
  if (tr.event == kVresStay) return;
  atomicAdd(&counts[3 * tr.iface + tr.event - 1], 1);
  if (tr.event == kVresRemove) {
    keep[i] = 0;
    atomicAdd(&counts[kRemovedAt], 1);
  }
}

template <KernelType K>
__global__ void sampleKernel(CouplingSource s, int n, const Real3* __restrict__ points,
                             PointSample* __restrict__ out) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k < n) out[k] = samplePoint<K, true>(s.grid, s.rho, s.vel, s.params, points[k], s.role);
}

/// Refills the buffer particles of one role from the partner; keep[i] = 0 for those to remove.
/// velStart/rhoStart (the stored start of the step) are set only at a mid-step, where nothing is
/// removed (vresRefillMidStep).
template <KernelType K>
__global__ void fillKernel(CouplingSource s, int n, int iface, bool shepardMargin, int order,
                           const Real3* __restrict__ pos, Freal3* __restrict__ vel, freal* __restrict__ rho,
                           Freal3* __restrict__ velStart, freal* __restrict__ rhoStart,
                           const std::uint8_t* __restrict__ zone, int* __restrict__ keep,
                           int* __restrict__ counts) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keep[i] = 1;
  const int role = zone[i];
  if (!isVresRole(role) || vresInterfaceOf(role) != iface) return;
  const PointSample p =
      vresBufferSample<K>(role, shepardMargin, order, pos[i], s.grid, s.rho, s.vel, s.params, s.role);
  // One atomic per warp for the count: every buffer particle of the interface passes here.
  const unsigned active = __activemask();
  if (static_cast<int>(threadIdx.x & 31u) == __ffs(static_cast<int>(active)) - 1)
    atomicAdd(&counts[kSampledAt], __popc(active));
  if (p.order < vresBufferOrder(role, shepardMargin, order)) atomicAdd(&counts[kLoweredAt], 1);
  if (velStart != nullptr) {
    vresRefillMidStep(p, vel[i], rho[i], velStart[i], rhoStart[i]);
  } else if (!vresRefill(p, vel[i], rho[i])) {
    keep[i] = 0;
    atomicAdd(&counts[kRemovedAt], 1);
  }
}

}  // namespace

void GpuSubdomain::assignVresRoles(const std::vector<Real3>& pos, std::vector<std::uint8_t>& zone) {
  ifaceEvents_.assign(opt_.interfaces.size(), InterfaceEvents{});
  vresAssignRoles(opt_.interfaces.data(), static_cast<int>(opt_.interfaces.size()), p_.dim, pos.data(),
                  zone.data(), zone.size());
  vresCounts_.resize(kLoweredAt + 1);
}

void GpuSubdomain::applyVresTransitions() {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  keep_.resize(nf);
  dst_.resize(nf);
  vresCounts_.zero();
  vresTransitionKernel<<<blocksFor(nf), kBlock>>>(kernelTable<kMaxVresInterfaces>(opt_.interfaces), nf,
                                                  p_.dim, pos_.data(), zone_.data(), keep_.data(),
                                                  vresCounts_.data());
  VRSPH_CUDA_LAUNCHED(vresTransitionKernel);
  const std::vector<int> c = vresCounts_.download();
  for (std::size_t j = 0; j < ifaceEvents_.size(); ++j) {
    InterfaceEvents& e = ifaceEvents_[j];
    e.toBuffer += static_cast<std::uint64_t>(c[3 * j + kVresToBuffer - 1]);
    e.toFluid += static_cast<std::uint64_t>(c[3 * j + kVresToFluid - 1]);
    e.removed += static_cast<std::uint64_t>(c[3 * j + kVresRemove - 1]);
  }
  if (c[kRemovedAt] > 0) compactFluid(nf, nf - c[kRemovedAt]);
}

void GpuSubdomain::sortIfStale() {
  if (sortStale_) sortFluid();
}

CouplingSource GpuSubdomain::couplingSource() {
  sortIfStale();
  return couplingSourceOf(grid_, sort_.cellStart(), pos_.data(), rho_.data(), vel_.data(),
                          zone_.empty() ? nullptr : zone_.data(), p_, opt_.kernel);
}

std::vector<PointSample> GpuSubdomain::sampleFluid(const std::vector<Real3>& points) {
  if (points.empty()) return {};
  const CouplingSource s = couplingSource();
  const int n = static_cast<int>(points.size());
  samplePos_.upload(points);
  samples_.resize(points.size());
  dispatchKernel(opt_.kernel, [&](auto kernelTag) {
    sampleKernel<decltype(kernelTag)::value>
        <<<blocksFor(n), kBlock>>>(s, n, samplePos_.data(), samples_.data());
  });
  VRSPH_CUDA_LAUNCHED(sampleKernel);
  return samples_.download();
}

void GpuSubdomain::addBufferParticles(const std::vector<Real3>& points, int iface) {
  if (points.empty()) return;
  const std::size_t n = points.size();
  const ParticleId first = ids().take(n);
  std::vector<ParticleId> id(n);
  for (std::size_t k = 0; k < n; ++k) id[k] = first + k;
  bornPos_.upload(points);
  bornVel_.upload(std::vector<Freal3>(n, Freal3{}));
  bornRho_.upload(std::vector<freal>(n, p_.rho0));
  bornMk_.upload(std::vector<std::int32_t>(n, vresMk_));
  bornId_.upload(id);
  bornZone_.upload(std::vector<std::uint8_t>(n, static_cast<std::uint8_t>(kVresMarginRole + iface)));
  appendBorn();
  sortStale_ = true;
  keysReady_ = false;
}

Subdomain::BufferFill GpuSubdomain::fillBuffer(const CouplingSource& partner, int iface, bool midStep) {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return {};
  keep_.resize(nf);
  dst_.resize(nf);
  vresCounts_.zero();
  const bool shepardMargin = vresShepardMargin(opt_.interfaces[static_cast<std::size_t>(iface)], p_.support);
  dispatchKernel(partner.kernel, [&](auto kernelTag) {
    fillKernel<decltype(kernelTag)::value><<<blocksFor(nf), kBlock>>>(
        partner, nf, iface, shepardMargin, opt_.vresOrder, pos_.data(), vel_.data(), rho_.data(),
        midStep ? vel0_.data() : nullptr, midStep ? rho0_.data() : nullptr, zone_.data(), keep_.data(),
        vresCounts_.data());
  });
  VRSPH_CUDA_LAUNCHED(fillKernel);
  int c[3] = {0, 0, 0};  // removed, sampled, lowered: adjacent
  copyDeviceToHost(c, vresCounts_.data() + kRemovedAt, sizeof c);
  if (c[0] > 0) {
    compactFluid(nf, nf - c[0]);
    sortStale_ = true;
  }
  return {static_cast<std::uint64_t>(c[1]), static_cast<std::uint64_t>(c[0]),
          static_cast<std::uint64_t>(c[2])};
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
