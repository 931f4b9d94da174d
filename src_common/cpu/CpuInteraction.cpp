// The interaction phases (IP, IC) of the CPU backend: the feature set is chosen once, at
// construction, as a member function pointer to the instantiated loop.
#include <algorithm>

#include "core/FeatureDispatch.h"
#include "cpu/CpuSubdomain.h"
#include "cpu/OmpPolicy.h"

namespace vrsph {

InteractionView CpuSubdomain::view() const {
  InteractionView v;
  v.params = p_;
  v.fluidGrid = grid_;
  v.fluidGrid.cellStart = sort_.cellStart().data();
  v.fluidGrid.pos = pos_.data();
  v.fluid = ParticleFields{vel_.data(), rho_.data(), press_.data(), static_cast<int>(pos_.size())};
  v.boundGrid = grid_;
  v.boundGrid.cellStart = bCellStart_.data();
  v.boundGrid.pos = bPos_.data();
  v.bound = ParticleFields{bVel_.data(), bRho_.data(), bPress_.data(), static_cast<int>(bPos_.size()),
                           bViscVel_.data()};
  return v;
}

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
  if (nb > 0) {  // first: the fluid pass reads the walls' no-slip velocity
#pragma omp parallel for schedule(dynamic, 256) if (nb >= kOmpMinHeavy)
    for (int a = 0; a < nb; ++a) interactBoundParticle<F>(a, v, bDrho_.data(), bViscVel_.data());
  }
#pragma omp parallel for schedule(dynamic, 256) if (nf >= kOmpMinHeavy)
  for (int a = 0; a < nf; ++a) interactFluidParticle<F>(a, v, out);
  real aceMax = 0, viscMax = 0, velMax = 0;
#pragma omp parallel for reduction(max : aceMax, viscMax, velMax) schedule(static) if (nf >= kOmpMinLight)
  for (int a = 0; a < nf; ++a) {
    aceMax = std::max(aceMax, norm(ace_[a]));
    viscMax = std::max(viscMax, viscDt_[a]);
    velMax = std::max(velMax, norm(vel_[a]));
  }
  crit_.aceMax = std::max(crit_.aceMax, aceMax);
  crit_.viscDtMax = std::max(crit_.viscDtMax, viscMax);
  crit_.velMax = std::max(crit_.velMax, velMax);
  if (countPairs_) countPairs(v);
}

void CpuSubdomain::selectInteraction() {
  const bool shift = opt_.shifting;
  dispatchFeatures(opt_.kernel, opt_.visco, opt_.ddt, shift,
                   [&](auto f) { interactFn_ = &CpuSubdomain::interactWith<decltype(f)>; });
}

void CpuSubdomain::countPairs(const InteractionView& v) {
  const int nf = static_cast<int>(pos_.size());
  std::uint64_t pairs = 0;
#pragma omp parallel for reduction(+ : pairs) schedule(dynamic, 256) if (nf >= kOmpMinHeavy)
  for (int a = 0; a < nf; ++a) {
    std::uint64_t c = 0;
    auto count = [&](int, Real3, real r2) { c += r2 > 0; };
    forEachNeighbour(v.fluidGrid, pos_[a], count);
    if (v.bound.count > 0) forEachNeighbour(v.boundGrid, pos_[a], count);
    pairs += c;
  }
  pairs_ += pairs;
}

void CpuSubdomain::interact(Phase phase) {
  if (phase == Phase::IP) sortFluid();
  computePressure();
  (this->*interactFn_)();
}

}  // namespace vrsph
