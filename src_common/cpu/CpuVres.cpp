// Variable resolution on the CPU backend: the roles of the particles against the subdomain's
// interfaces (physics/VresZone.h) at its step ends, and the coupling surface the coupler
// (src_mr/VresCoupler) drives: a partner's read view, sampling at interface points, new buffer
// particles and the corrected interpolation of the buffers.
#include <algorithm>

#include "core/FeatureDispatch.h"
#include "cpu/CpuSubdomain.h"
#include "cpu/OmpPolicy.h"
#include "physics/BufferRole.h"
#include "physics/VresZone.h"

namespace vrsph {

void CpuSubdomain::assignVresRoles() {
  if (opt_.interfaces.empty()) return;
  ifaceEvents_.assign(opt_.interfaces.size(), InterfaceEvents{});
  if (!mk_.empty()) vresMk_ = mk_.front();
  vresAssignRoles(opt_.interfaces.data(), static_cast<int>(opt_.interfaces.size()), p_.dim, pos_.data(),
                  zone_.data(), pos_.size());
}

void CpuSubdomain::applyVresTransitions() {
  const int nf = static_cast<int>(pos_.size());
  const int n = static_cast<int>(opt_.interfaces.size());
  std::vector<char> out(nf, 0);
  std::vector<VresTransition> t(nf);
  int nOut = 0;
#pragma omp parallel for reduction(+ : nOut) schedule(static) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i) {
    if (isOpenRole(zone_[i])) continue;
    t[i] = vresTransition(opt_.interfaces.data(), n, zone_[i], pos_[i], p_.dim);
    zone_[i] = static_cast<std::uint8_t>(t[i].role);
    if (t[i].event == kVresRemove) out[i] = 1, ++nOut;
  }
  for (int i = 0; i < nf; ++i) {  // counts in index order: the same on every run
    InterfaceEvents& e = ifaceEvents_[static_cast<std::size_t>(std::max(t[i].iface, 0))];
    if (t[i].event == kVresRemove)
      ++e.removed;
    else if (t[i].event == kVresToFluid)
      ++e.toFluid;
    else if (t[i].event == kVresToBuffer)
      ++e.toBuffer;
  }
  if (nOut > 0) compactFluid(out);
}

void CpuSubdomain::sortIfStale() {
  if (!sortStale_) return;
  sortFluid();
  sortStale_ = false;
}

CouplingSource CpuSubdomain::couplingSource() {
  sortIfStale();
  return couplingSourceOf(grid_, sort_.cellStart().data(), pos_.data(), rho_.data(), vel_.data(),
                          zone_.empty() ? nullptr : zone_.data(), p_, opt_.kernel);
}

int CpuSubdomain::addSamplePoints(const std::vector<Real3>& points) {
  samplePoints_.push_back(points);
  samples_.emplace_back();
  requested_.push_back(0);
  return static_cast<int>(samplePoints_.size()) - 1;
}

void CpuSubdomain::requestSamples(int set) {
  const std::size_t k = static_cast<std::size_t>(set);
  const std::vector<Real3>& points = samplePoints_.at(k);
  std::vector<InterfaceSample>& out = samples_[k];
  requested_[k] = 1;
  out.resize(points.size());
  if (points.empty()) return;
  const CouplingSource s = couplingSource();
  const int n = static_cast<int>(points.size());
  dispatchKernel(opt_.kernel, [&](auto kernelTag) {
    withLanes(opt_.lanes, [&](auto lanes) {
      constexpr KernelType K = decltype(kernelTag)::value;
#pragma omp parallel for schedule(static) if (n >= kOmpMinLight)
      for (int q = 0; q < n; ++q)
        out[q] = interfaceSampleOf(vresInterfaceSample<K, decltype(lanes)::value>(points[q], s.grid, s.rho,
                                                                                  s.vel, s.params, s.role));
    });
  });
}

const InterfaceSample* CpuSubdomain::sampleFluid(int set) {
  const std::size_t k = static_cast<std::size_t>(set);
  if (!requested_.at(k)) requestSamples(set);
  requested_[k] = 0;
  return samples_[k].data();
}

void CpuSubdomain::addBufferParticles(const std::vector<Real3>& points, int iface) {
  if (points.empty()) return;
  const ParticleId first = ids().take(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    pos_.push_back(points[k]);
    vel_.push_back(Freal3{});
    rho_.push_back(p_.rho0);
    mk_.push_back(vresMk_);
    id_.push_back(first + k);
    zone_.push_back(static_cast<std::uint8_t>(kVresMarginRole + iface));  // born at the margin's far edge
    if (opt_.integrator == Integrator::Verlet) velM1_.push_back(Freal3{}), rhoM1_.push_back(p_.rho0);
  }
  sortStale_ = true;
}

void CpuSubdomain::fillBuffer(const CouplingSource& partner, int iface, FillMode mode) {
  const int nf = static_cast<int>(pos_.size());
  const bool shepardMargin = vresShepardMargin(opt_.interfaces[static_cast<std::size_t>(iface)], p_.support);
  // The VR's first step-end fill here marks from a clean slate; a mid-step removes nothing.
  if (!mode.midStep && fillOut_.empty()) fillOut_.assign(static_cast<std::size_t>(nf), 0);
  std::vector<char>& out = fillOut_;
  int nOut = 0, nSampled = 0, nLowered = 0;
  dispatchKernel(partner.kernel, [&](auto kernelTag) {
    withLanes(opt_.lanes, [&](auto lanes) {
      constexpr KernelType K = decltype(kernelTag)::value;
#pragma omp parallel for reduction(+ : nOut, nSampled, nLowered) schedule(dynamic, 256) if (nf >= kOmpMinLight)
      for (int i = 0; i < nf; ++i) {
        if (!isVresRole(zone_[i]) || vresInterfaceOf(zone_[i]) != iface) continue;
        const PointSample s = vresBufferSample<K, decltype(lanes)::value>(
            zone_[i], shepardMargin, opt_.vresOrder, pos_[i], partner.grid, partner.rho, partner.vel,
            partner.params, partner.role);
        ++nSampled;
        if (s.order < vresBufferOrder(zone_[i], shepardMargin, opt_.vresOrder)) ++nLowered;
        if (mode.midStep)
          vresRefillMidStep(s, mode.weight, vel_[i], rho_[i], vel0_[i], rho0_[i]);
        else if (!vresRefill(s, mode.weight, vel_[i], rho_[i]))
          out[i] = 1, ++nOut;
      }
    });
  });
  InterfaceEvents& e = ifaceEvents_[static_cast<std::size_t>(iface)];
  e.sampled += static_cast<std::uint64_t>(nSampled);
  e.lowered += static_cast<std::uint64_t>(nLowered);
  e.removed += static_cast<std::uint64_t>(nOut);
  fillOutCount_ += nOut;
}

std::vector<Subdomain::InterfaceEvents> CpuSubdomain::takeInterfaceEvents() {
  if (fillOutCount_ > 0) {
    compactFluid(fillOut_);
    sortStale_ = true;
  }
  fillOut_.clear();
  fillOutCount_ = 0;
  std::vector<InterfaceEvents> e = ifaceEvents_;
  std::fill(ifaceEvents_.begin(), ifaceEvents_.end(), InterfaceEvents{});
  return e;
}

}  // namespace vrsph
