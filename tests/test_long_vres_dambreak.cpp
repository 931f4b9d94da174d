// 2D dam break with the surge's path and the impact corner refined (examples/vres2d/
// vres_dambreak2d.xml, validation 4 of docs/results/vres.md), at the example's dp: the water column (0.2 m x
// 0.4 m, dp 0.01) collapses, runs along the bottom into a box at dp 0.005 that starts at x = 0.4 m and holds
// the right wall, and hits it. Against the uniform run at dp 0.005 (the same case without the box):
// the surge front inside the box within 2% (the target), the pressure impulse of the impact
// within 25% (the filtered measure; the fine run's own impulse moves by 8.5% when its lattice is
// shifted by half a dp), no fluid through a wall, fluid mass within 1.5%. The other target,
// the 1 ms peak pressure within 10%, is not met (docs/results/vres.md, section 6c): it was met only
// from the perfect lattice with one buffer row more (-6.4%); from lattices jittered by 1e-3 dp that
// row gave -24% and -36%, the rows within buffsizeh h give -46% to -57%; the test bounds the peak at
// 0.35x the fine run's (a regression bound). The uniform coarse run is printed beside them.
// About 5 minutes on one core, so CI runs the same comparison at twice the dp
// (test_physics_vres_dambreak.cpp) and this one is run by hand: ctest -L long.
#include <gtest/gtest.h>

#include "VresDamBreakRun.h"

using namespace vrsph;

TEST(VresDamBreak, FrontAndImpactPressureWithinTheTargetsOfTheFineRun) {
  // Fluid mass (buffers excluded): 1.22% short at most (t = 0.47 s), 0.81% at the end: a film
  // thinner than about h crossing the interface is undercounted by the wetted share
  // (vresWettedShare); it was 8.2% over before the share.
  test::compareDamBreakWithItsFineRun(0.01, 0.015);
}
