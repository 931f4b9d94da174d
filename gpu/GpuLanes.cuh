// The GPU half of physics/LaneSplit.h: a group of kLanes consecutive threads of a warp adds its
// lanes' shares by xor shuffles, offsets kLanes / 2, ..., 1, in the tree combineLanes takes on the
// host (at offset o lane l adds lane l ^ o, which for l < o is l + o). Every lane of the warp
// calls these (the shuffles name the full warp).
#pragma once
#include "physics/LaneSplit.h"
#include "physics/PairTerms.h"

namespace vrsph::gpu {

template <int kLanes, class T>
__device__ T laneSum(T x, int o) {
  return x + __shfl_xor_sync(0xffffffffu, x, o, kLanes);
}

template <int kLanes, int N>
__device__ void reduceLanes(LaneSums<N>& s) {
  for (int o = kLanes / 2; o > 0; o /= 2)
    for (int i = 0; i < N; ++i) s.v[i] = laneSum<kLanes>(s.v[i], o);
}

/// FluidSums as laneAdd(FluidSums&, ...) (physics/ParticleInteraction.h): the shifting sums only
/// with kShift (they are zero without).
template <int kLanes, bool kShift>
__device__ void reduceLanes(FluidSums& s) {
  for (int o = kLanes / 2; o > 0; o /= 2) {
    s.ace.x = laneSum<kLanes>(s.ace.x, o);
    s.ace.y = laneSum<kLanes>(s.ace.y, o);
    s.ace.z = laneSum<kLanes>(s.ace.z, o);
    s.drho = laneSum<kLanes>(s.drho, o);
    s.viscDt = largerOf(s.viscDt, __shfl_xor_sync(0xffffffffu, s.viscDt, o, kLanes));
    if constexpr (kShift) {
      s.gradC.x = laneSum<kLanes>(s.gradC.x, o);
      s.gradC.y = laneSum<kLanes>(s.gradC.y, o);
      s.gradC.z = laneSum<kLanes>(s.gradC.z, o);
      s.divR = laneSum<kLanes>(s.divR, o);
    }
  }
}

}  // namespace vrsph::gpu
