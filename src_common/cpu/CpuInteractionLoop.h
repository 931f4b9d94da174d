// The CPU interaction loop for one feature set (IP, IC): a template, instantiated for each
// kernel x viscosity pair in its own generated file (src_common/cpu/CpuInteractionVariant.cpp.in,
// the 8 density-diffusion x shifting variants each), so that a parallel build compiles them side by
// side rather than one file holding all 48. Included only by those files.
#pragma once
#include <algorithm>

#include "cpu/CpuSubdomain.h"
#include "cpu/OmpPolicy.h"
#include "physics/BodyForce.h"
#include "physics/BufferRole.h"
#include "physics/Eos.h"
#include "physics/Mdbc.h"

namespace vrsph {

template <class F>
void CpuSubdomain::interactWith() {
  const InteractionView v = view();
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
  FluidDerivatives out{ace_.data(), drho_.data(), viscDt_.data(), nullptr, nullptr};
  if constexpr (F::shifting) {
    out.gradC = gradC_.data();
    out.divR = divR_.data();
  }
  if (nb > 0) {  // first: the fluid pass reads the walls' density (mDBC) and viscous velocity
    if (opt_.mdbcSlip > 0) {
      withLanes(opt_.lanes, [&](auto lanes) {
#pragma omp parallel for schedule(dynamic, 256) if (nb >= kOmpMinHeavy)
        for (int a = 0; a < nb; ++a)
          mdbcBoundParticle<F::kernel, decltype(lanes)::value>(a, v, bGhost_.data(), opt_.mdbcSlip,
                                                               bRho_.data(), bViscVel_.data());
      });
#pragma omp parallel for schedule(static) if (nb >= kOmpMinLight)
      for (int i = 0; i < nb; ++i)
        bPress_[i] = momentumPressure(bRho_[i], p_.rho0, p_.B, p_.gamma, p_.pBackground);
    } else {
#pragma omp parallel for schedule(dynamic, 256) if (nb >= kOmpMinHeavy)
      for (int a = 0; a < nb; ++a) interactBoundParticle<F>(a, v, bDrho_.data(), bViscVel_.data());
    }
  }
  if (opt_.lanes == kInteractionLanes) {  // the GPU's lanes' sums, to its bits
#pragma omp parallel for schedule(dynamic, 256) if (nf >= kOmpMinHeavy)
    for (int a = 0; a < nf; ++a)
      interactParticleInLanes<F, kInteractionLanes>(a, zone_.empty() ? 0 : zone_[a], v, out);
  } else {
#pragma omp parallel for schedule(dynamic, 256) if (nf >= kOmpMinHeavy)
    for (int a = 0; a < nf; ++a) interactParticle<F>(a, zone_.empty() ? 0 : zone_[a], v, out);
  }
  if (!zone_.empty()) {  // buffer particles move with their imposed or extrapolated velocity only
#pragma omp parallel for schedule(static) if (nf >= kOmpMinLight)
    for (int a = 0; a < nf; ++a) {
      // An interface's buffer particles took no rates (interactVresBufferParticle) and are shifted.
      if (!isOpenRole(zone_[a])) continue;
      ace_[a] = Freal3{};
      drho_[a] = 0;
      if constexpr (F::shifting) gradC_[a] = Freal3{};
    }
  }
  const bool forcePhase = phase_ == (opt_.integrator == Integrator::Symplectic ? Phase::IC : Phase::IP);
  if (!bodyIdx_.empty() && forcePhase) sumBodyLoads<F>(v);
  real aceMax = 0, viscMax = 0, velMax = 0;
#pragma omp parallel for reduction(max : aceMax, viscMax, velMax) schedule(static) if (nf >= kOmpMinLight)
  for (int a = 0; a < nf; ++a) {
    aceMax = std::max<real>(aceMax, norm(ace_[a]));
    viscMax = std::max<real>(viscMax, viscDt_[a]);
    velMax = std::max<real>(velMax, norm(vel_[a]));
  }
  crit_.aceMax = std::max(crit_.aceMax, aceMax);
  crit_.viscDtMax = std::max(crit_.viscDtMax, viscMax);
  crit_.velMax = std::max(crit_.velMax, velMax);
  if (countPairs_) countPairs(v);
}

template <class F>
void CpuSubdomain::sumBodyLoads(const InteractionView& v) {
  loads_.resize(bodyIdx_.size());
  for (std::size_t k = 0; k < bodyIdx_.size(); ++k) {
    const std::vector<int>& idx = bodyIdx_[k];
    const Real3 c = opt_.bodies[k].center;
    const int n = static_cast<int>(idx.size());
    real fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0;
#pragma omp parallel for reduction(+ : fx, fy, fz, mx, my, mz) schedule(static) if (n >= kOmpMinLight)
    for (int i = 0; i < n; ++i) {
      const int a = idx[i];
      const Real3 f = toReal3(boundParticleForce<F>(a, v));  // summed in real
      const Real3 m = bodyMoment(bPos_[a], c, f);
      fx += f.x, fy += f.y, fz += f.z;
      mx += m.x, my += m.y, mz += m.z;
    }
    loads_[k] = BodyLoad{opt_.bodies[k].mk, 0, Real3{fx, fy, fz}, Real3{mx, my, mz}};
  }
}

}  // namespace vrsph

/// Explicit instantiations of the loop for kernel K and viscosity V (8 variants).
#define VRSPH_CPU_INSTANTIATE_DS(K, V)                                                                    \
  namespace vrsph {                                                                                       \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::None, false>>();          \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::None, true>>();           \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::Molteni, false>>();       \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::Molteni, true>>();        \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::Fourtakas, false>>();     \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::Fourtakas, true>>();      \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::FourtakasFull, false>>(); \
  template void CpuSubdomain::interactWith<Features<K, V, DensityDiffusionType::FourtakasFull, true>>();  \
  }
