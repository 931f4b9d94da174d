// The options that change the inner loop, fixed at compile time so that a case pays nothing for
// what it does not use (no viscosity: no viscosity term; no shifting: no shifting sums).
#pragma once
#include "physics/PhysicsOptions.h"

namespace vrsph {

template <KernelType K, ViscoType V, DensityDiffusionType D, bool Shift>
struct Features {
  static constexpr KernelType kernel = K;
  static constexpr ViscoType visco = V;
  static constexpr DensityDiffusionType ddt = D;
  static constexpr bool shifting = Shift;
};

}  // namespace vrsph
