// Lanes that split one particle's (or point's) neighbours: forEachNeighbour<kLanes> deals out each
// cell row's candidates in turn, each lane sums its share, and the shares are added in one fixed
// tree, on the GPU by xor shuffles within a group of kLanes threads (gpu/GpuLanes.cuh), on the host
// one after the other (combineLanes), so that both backends give the same bits.
#pragma once
#include <cstddef>
#include <type_traits>

#include "physics/HostDevice.h"
#include "physics/Real3.h"

namespace vrsph {

/// Lanes that split one particle's (or buffer particle's, or interface point's) neighbours in a
/// small variable-resolution subdomain (SolverOptions::lanes): a thread per particle left the card
/// waiting on one chain of dependent loads per particle there.
constexpr int kInteractionLanes = 8;

/// The largest subdomain (fluid particles as generated) that splits its neighbours over lanes: on
/// one H100 (docs/results/vres.md, "Lanes") they made the 3-level cylinder's subdomains (3e4 to 7e4
/// particles, 2D) 17% faster and the 3D periodic box's (5.5e5 to 6.6e6) 6-33% slower, where one
/// thread per particle already fills the card (an H100 holds 2.7e5 resident threads). A constant of
/// the case, not of the card, so that every backend and every restart makes the same choice.
constexpr std::size_t kLanesMaxParticles = std::size_t(1) << 18;

/// The lanes of a subdomain: kInteractionLanes where it has interfaces and at most
/// kLanesMaxParticles fluid particles; 1 otherwise (single-resolution cases keep their bits).
inline int lanesFor(bool interfaces, std::size_t fluid) {
  return interfaces && fluid <= kLanesMaxParticles ? kInteractionLanes : 1;
}

/// Calls f with std::integral_constant<int, lanes> for lanes 1 or kInteractionLanes.
template <class F>
decltype(auto) withLanes(int lanes, F&& f) {
  if (lanes == kInteractionLanes) return f(std::integral_constant<int, kInteractionLanes>{});
  return f(std::integral_constant<int, 1>{});
}

/// Sums over a share of a point's neighbours that lanes splitting them add up (combineLanes):
/// kCount reals in v, nothing else, so that a GPU group can exchange them by shuffles.
template <int N>
struct LaneSums {
  static constexpr int kCount = N;
  real v[N];
  VRSPH_HD LaneSums() {
    for (int i = 0; i < N; ++i) v[i] = 0;
  }
};

template <int N>
VRSPH_HD void laneAdd(LaneSums<N>& a, const LaneSums<N>& b) {
  for (int i = 0; i < N; ++i) a.v[i] = a.v[i] + b.v[i];
}

/// Sums the lanes' shares s[0..kLanes) into s[0] in the tree a GPU group's xor shuffles take
/// (offsets kLanes / 2, ..., 1; lane l adds lane l + o), so that a host loop over the lanes gives
/// the device's result to the bit (a + b == b + a in IEEE arithmetic). laneAdd(a, b) adds b to a.
template <int kLanes, class S>
VRSPH_HD void combineLanes(S* s) {
  for (int o = kLanes / 2; o > 0; o /= 2)
    for (int l = 0; l < o; ++l) laneAdd(s[l], s[l + o]);
}

/// The lane of a neighbour: forEachNeighbour's dealt calls pass it, the others do not (lane 0).
VRSPH_HD int laneOf() {
  return 0;
}
VRSPH_HD int laneOf(int lane) {
  return lane;
}

}  // namespace vrsph
