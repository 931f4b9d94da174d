// The interaction phases (IP, IC) of the CPU backend: the feature set is chosen once, at
// construction, as a member function pointer to the loop instantiated for it
// (cpu/CpuInteractionLoop.h, compiled in the generated CpuInteraction<Kernel><Visco>.cpp files).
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
  if (!zone_.empty()) v.fluid.role = zone_.data();
  v.boundGrid = grid_;
  v.boundGrid.cellStart = bCellStart_.data();
  v.boundGrid.pos = bPos_.data();
  v.bound = ParticleFields{bVel_.data(), bRho_.data(), bPress_.data(), static_cast<int>(bPos_.size()),
                           bViscVel_.data()};
  return v;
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
    auto count = [&](int, Freal3, freal r2) { c += r2 > 0; };
    forEachNeighbour(v.fluidGrid, pos_[a], count);
    if (v.bound.count > 0) forEachNeighbour(v.boundGrid, pos_[a], count);
    pairs += c;
  }
  pairs_ += pairs;
}

void CpuSubdomain::interact(Phase phase) {
  phase_ = phase;
  if (phase == Phase::IP) {
    sortIfStale();  // a coupler may have sorted since the step's end (a stable sort: same order)
    if (!zones_.empty()) updateBuffers();
  }
  computePressure();
  (this->*interactFn_)();
}

}  // namespace vrsph
