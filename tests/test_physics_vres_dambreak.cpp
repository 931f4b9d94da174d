// The VRes dam break of test_long_vres_dambreak.cpp at twice the example's dp, the size CI runs
// (a minute on one core instead of five): root dp 0.02 with the box at 0.01, against the uniform
// run at 0.01 (walls 0.08 m thick, a kernel support at the coarser dp). The targets are those of
// the full-size test, but for the fluid mass: the film that runs up the wall after the impact is
// thinner against h here, and the interface undercounts it by more (2.6% at most, t = 0.45 s,
// against 1.2% at the example's dp); bounded at 3%. Measured (one thread, 2026-12-21): front
// -0.54 / +0.21 / +0.85% of the fine run's, 1 ms peak +79.5% (the fine run's 29,687 Pa; 1 ms
// peaks are noise-dominated at this dp), impulse -21.4%.
#include <gtest/gtest.h>

#include "VresDamBreakRun.h"

using namespace vrsph;

TEST(VresDamBreak, AtTwiceTheExampleDpWithinTheTargetsOfTheFineRun) {
  test::compareDamBreakWithItsFineRun(0.02, 0.03);
}
