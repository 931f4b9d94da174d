// Turns the runtime options that change the inner loop into a Features type, once per solver
// construction: one generic fold per option, not a hand-written cascade.
#pragma once
#include <stdexcept>
#include <type_traits>

#include "physics/Features.h"

namespace vrsph {

template <auto... Vs>
struct ValueList {};

/// Calls f(std::integral_constant<E, V>{}) for the V in the list equal to v.
template <class E, E... Vs, class F>
void dispatchValue(E v, ValueList<Vs...>, F&& f) {
  const bool found = ((v == Vs ? (f(std::integral_constant<E, Vs>{}), true) : false) || ...);
  if (!found) throw std::logic_error("dispatchValue: option value not compiled in");
}

using KernelList = ValueList<KernelType::Wendland, KernelType::Cubic>;

/// Calls f(std::integral_constant<KernelType, K>{}) for passes that depend on the kernel only.
template <class F>
void dispatchKernel(KernelType k, F&& f) {
  dispatchValue(k, KernelList{}, f);
}

/// Calls f(Features<...>{}) for the given runtime options.
template <class F>
void dispatchFeatures(KernelType k, ViscoType v, DensityDiffusionType d, bool shift, F&& f) {
  using KL = KernelList;
  using VL = ValueList<ViscoType::None, ViscoType::Artificial, ViscoType::Laminar>;
  using DL = ValueList<DensityDiffusionType::None, DensityDiffusionType::Molteni,
                       DensityDiffusionType::Fourtakas, DensityDiffusionType::FourtakasFull>;
  dispatchValue(k, KL{}, [&](auto kc) {
    dispatchValue(v, VL{}, [&](auto vc) {
      dispatchValue(d, DL{}, [&](auto dc) {
        dispatchValue(shift, ValueList<false, true>{}, [&](auto sc) {
          f(Features<decltype(kc)::value, decltype(vc)::value, decltype(dc)::value, decltype(sc)::value>{});
        });
      });
    });
  });
}

}  // namespace vrsph
