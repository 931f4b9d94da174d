// Lanes that split one particle's (or point's) neighbours: forEachNeighbour<kLanes> deals out each
// cell row's candidates in turn, each lane sums its share, and the shares are added in one fixed
// tree, on the GPU by xor shuffles within a group of kLanes threads (gpu/GpuLanes.cuh), on the host
// one after the other (combineLanes), so that both backends give the same bits.
#pragma once
#include "physics/HostDevice.h"
#include "physics/Real3.h"

namespace vrsph {

/// Lanes that split one particle's neighbours in the interaction of a variable-resolution
/// subdomain (SolverOptions::interactionLanes): such subdomains are small for a GPU, and a thread
/// per particle left the card waiting on one chain of dependent loads per particle.
constexpr int kInteractionLanes = 8;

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
