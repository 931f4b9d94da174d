// Cell-linked list: forEachNeighbour against brute force (with periodic minimum images), and the
// properties of the CellSort permutation and cell table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "FieldPrecision.h"
#include "core/GridGeometry.h"
#include "cpu/CellSort.h"
#include "physics/GridView.h"
#include "physics/SimParams.h"

namespace vrsph {
namespace {

struct GridCase {
  std::string name;
  int dim;
  Real3 lo, hi;
  real support;
  int periodic[3];
};

SimParams makeParams(const GridCase& s) {
  SimParams p;
  p.dim = s.dim;
  p.h = s.support / 2;
  p.support = s.support;
  p.domainMin = s.lo;
  p.domainMax = s.hi;
  for (int d = 0; d < 3; ++d) p.periodic[d] = s.periodic[d];
  return p;
}

/// Uniform in the box, widened by spill on each side of the non-periodic axes (particles there are
/// clamped into the edge cells).
std::vector<Real3> randomPositions(const GridCase& s, int n, unsigned seed, real spill = 0) {
  std::mt19937_64 rng(seed);
  std::vector<Real3> pos(n);
  for (auto& x : pos) {
    for (int d = 0; d < 3; ++d) {
      const real w = s.periodic[d] ? 0 : spill;
      const real a = component(s.lo, d) - w, b = component(s.hi, d) + w;
      std::uniform_real_distribution<real> u(a, b);
      setComponent(x, d, b > a ? u(rng) : a);
    }
  }
  return pos;
}

/// Minimum-image a - b on periodic axes.
Real3 minimumImage(Real3 a, Real3 b, const SimParams& p) {
  Real3 r = a - b;
  for (int d = 0; d < 3; ++d) {
    if (!p.periodic[d]) continue;
    const real len = component(p.domainMax, d) - component(p.domainMin, d);
    real x = component(r, d);
    x -= len * std::round(x / len);
    setComponent(r, d, x);
  }
  return r;
}

struct Found {
  int j;
  Freal3 rab;
  freal r2;
};

void checkAgainstBruteForce(const GridCase& s, int n, real spill = 0) {
  SCOPED_TRACE(s.name);
  const SimParams p = makeParams(s);
  GridView grid = makeGridGeometry(p);
  for (int d = 0; d < 3; ++d) {
    if (p.periodic[d]) {
      ASSERT_GE(grid.nc[d], 2 * grid.reach + 1)
          << "axis " << d << ": need >= 2 reach + 1 cells on a periodic axis";
    }
    // Cells are never smaller than support / reach (what makes a sweep of reach cells per side
    // sufficient).
    if (grid.nc[d] > 1) {
      ASSERT_GE(grid.reach / grid.invCell[d], p.support * (1 - 1e-12)) << "axis " << d;
    }
  }

  std::vector<Real3> pos = randomPositions(s, n, 12345u + static_cast<unsigned>(s.name.size()), spill);
  CellSort sort;
  sort.build(grid, pos.data(), n);
  std::vector<Real3> scratch;
  sort.apply(pos, scratch);
  grid.cellStart = sort.cellStart().data();
  grid.pos = pos.data();

  const real s2 = p.support * p.support;
  long pairs = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<Found> got;
    forEachNeighbour(grid, pos[i], [&](int j, Freal3 rab, freal r2) { got.push_back({j, rab, r2}); });
    std::sort(got.begin(), got.end(), [](const Found& a, const Found& b) { return a.j < b.j; });
    for (std::size_t k = 1; k < got.size(); ++k)
      ASSERT_NE(got[k].j, got[k - 1].j) << "particle " << i << " visits neighbour " << got[k].j << " twice";

    // The eight lanes of forEachNeighbour<8> together visit the same neighbours, each once, with
    // the same offsets (what the VRes sampling's lanes split, physics/VresZone.h).
    std::vector<Found> dealt;
    for (int l = 0; l < 8; ++l)
      forEachNeighbour<8>(
          grid, pos[i],
          [&](int j, Freal3 rab, freal r2) {
            dealt.push_back({j, rab, r2});
          },
          l);
    std::sort(dealt.begin(), dealt.end(), [](const Found& a, const Found& b) { return a.j < b.j; });
    ASSERT_EQ(dealt.size(), got.size()) << "particle " << i << ": the lanes' neighbours";
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(dealt[k].j, got[k].j) << "particle " << i;
      EXPECT_EQ(dealt[k].r2, got[k].r2);
      EXPECT_EQ(dealt[k].rab.x, got[k].rab.x);
      EXPECT_EQ(dealt[k].rab.z, got[k].rab.z);
    }

    std::vector<int> want;
    for (int j = 0; j < n; ++j)
      if (norm2(minimumImage(pos[i], pos[j], p)) < s2) want.push_back(j);

    std::vector<int> gotIdx;
    for (const auto& f : got) gotIdx.push_back(f.j);
    ASSERT_EQ(gotIdx, want) << "particle " << i;
    pairs += static_cast<long>(want.size());

    for (const auto& f : got) {
      const Real3 ref = minimumImage(pos[i], pos[f.j], p);
      // Both are differences of the same doubles, one shifted by the period: equal to rounding
      // of coordinates O(1), so 1e-12 absolute, plus the offset's rounding to freal (an ulp of it).
      const double tol = 1e-12 + test::kFieldEps * norm(ref);
      EXPECT_NEAR(f.rab.x, ref.x, tol);
      EXPECT_NEAR(f.rab.y, ref.y, tol);
      EXPECT_NEAR(f.rab.z, ref.z, tol);
      // r2 is |rab|^2 of the very vector passed: exactly equal.
      EXPECT_EQ(f.r2, norm2(f.rab));
      EXPECT_LT(f.r2, s2);
    }
  }
  // Guard against a vacuous test: the support must catch a fair number of neighbours.
  EXPECT_GT(pairs, 5L * n) << "too few neighbours for a meaningful comparison";
}

TEST(NeighbourSearch, ThreeDOpen) {
  checkAgainstBruteForce({"3D open", 3, make3(0, 0, 0), make3(1.0, 0.8, 0.9), 0.17, {0, 0, 0}}, 2000);
}

TEST(NeighbourSearch, ThreeDPeriodicXYSingleCellZ) {
  // x and y periodic with >= 3 cells; z non-periodic with a single cell (length < support).
  checkAgainstBruteForce({"3D periodic xy", 3, make3(-0.3, 0.1, 0), make3(0.72, 0.85, 0.15), 0.2, {1, 1, 0}},
                         2000);
}

TEST(NeighbourSearch, ThreeDAllPeriodic) {
  checkAgainstBruteForce({"3D periodic xyz", 3, make3(0, 0, 0), make3(0.75, 0.66, 0.7), 0.21, {1, 1, 1}},
                         2000);
}

TEST(NeighbourSearch, ThreeDPeriodicThreeCellsExactly) {
  // Exactly three cells per periodic axis: the wrap reaches the opposite cell, which is also a
  // direct neighbour's neighbour; every pair must still be seen once.
  checkAgainstBruteForce({"3D 3 cells", 3, make3(0, 0, 0), make3(0.65, 0.65, 0.65), 0.2, {1, 1, 1}}, 2000);
}

TEST(NeighbourSearch, ThreeDParticlesBeyondTheGrid) {
  // Up to 1.5 supports outside the box on the closed axes: clamped into the edge cells, which the
  // row trim must treat as reaching to infinity.
  checkAgainstBruteForce({"3D beyond", 3, make3(0, 0, 0), make3(0.9, 0.7, 0.8), 0.17, {1, 0, 0}}, 2000, 0.25);
}

TEST(NeighbourSearch, TwoDParticlesBeyondTheGrid) {
  checkAgainstBruteForce({"2D beyond", 2, make3(0, 0, 0), make3(0.8, 0, 0.6), 0.06, {0, 0, 0}}, 2000, 0.09);
}

TEST(NeighbourSearch, TwoDOpen) {
  checkAgainstBruteForce({"2D open", 2, make3(0, 0, 0), make3(1.0, 0, 0.7), 0.06, {0, 0, 0}}, 2000);
}

TEST(NeighbourSearch, TwoDPeriodicX) {
  checkAgainstBruteForce({"2D periodic x", 2, make3(0.5, 0, -0.2), make3(1.5, 0, 0.5), 0.06, {1, 0, 0}},
                         2000);
}

TEST(NeighbourSearch, TwoDPeriodicXSingleCellZ) {
  // z non-periodic and thinner than the support (a single cell), x periodic.
  checkAgainstBruteForce({"2D periodic x thin z", 2, make3(0, 0, 0), make3(2.0, 0, 0.04), 0.05, {1, 0, 0}},
                         2000);
}

TEST(NeighbourSearch, TwoDAllPeriodic) {
  checkAgainstBruteForce({"2D periodic xz", 2, make3(0, 0, 0), make3(0.8, 0, 0.6), 0.05, {1, 0, 1}}, 2000);
}

TEST(CellSort, StablePermutationAndCellTable) {
  GridCase s{"sort", 3, make3(0, 0, 0), make3(1, 1, 1), 0.2, {0, 0, 0}};
  const SimParams p = makeParams(s);
  GridView grid = makeGridGeometry(p);
  const int n = 3000;
  std::vector<Real3> pos = randomPositions(s, n, 777u);
  CellSort sort;
  sort.build(grid, pos.data(), n);
  const auto& perm = sort.permutation();
  const auto& start = sort.cellStart();

  ASSERT_EQ(static_cast<int>(perm.size()), n);
  ASSERT_EQ(static_cast<int>(start.size()), grid.cellCount() + 1);
  EXPECT_EQ(start.front(), 0);
  EXPECT_EQ(start.back(), n);
  for (std::size_t c = 1; c < start.size(); ++c) EXPECT_LE(start[c - 1], start[c]) << "cell " << c;

  // A permutation: every index once.
  std::vector<int> sorted(perm.begin(), perm.end());
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);

  // Particle k of the sorted order lies in the cell whose range holds k; within a cell the original
  // indices increase (stable).
  for (int c = 0; c < grid.cellCount(); ++c) {
    for (int k = start[c]; k < start[c + 1]; ++k) {
      EXPECT_EQ(grid.cellOf(pos[perm[k]]), c) << "sorted slot " << k;
      if (k > start[c]) {
        EXPECT_LT(perm[k - 1], perm[k]) << "unstable order in cell " << c;
      }
    }
  }

  // apply() gathers a[perm[i]].
  std::vector<int> tag(n), scratch;
  for (int i = 0; i < n; ++i) tag[i] = 10 * i + 3;
  sort.apply(tag, scratch);
  for (int i = 0; i < n; ++i) ASSERT_EQ(tag[i], 10 * perm[i] + 3);
}

TEST(CellSort, ClampsOutsideAndEmptyCells) {
  // Particles outside the box go to the nearest edge cell; many cells stay empty.
  GridCase s{"clamp", 3, make3(0, 0, 0), make3(1, 1, 1), 0.1, {0, 0, 0}};
  const SimParams p = makeParams(s);
  GridView grid = makeGridGeometry(p);
  std::vector<Real3> pos = {make3(-5, 0.5, 0.5), make3(5, 5, 5), make3(0.02, 0.02, 0.02), make3(-1, -1, -1)};
  CellSort sort;
  sort.build(grid, pos.data(), static_cast<int>(pos.size()));
  const auto& start = sort.cellStart();
  EXPECT_EQ(start.back(), 4);
  const int last = grid.cellCount() - 1;
  EXPECT_EQ(start[1] - start[0], 2);  // particles 2 and 3 in cell 0
  EXPECT_EQ(start[last + 1] - start[last], 1);
  EXPECT_EQ(sort.permutation()[0], 2);  // stable: 2 before 3
  EXPECT_EQ(sort.permutation()[1], 3);
  EXPECT_EQ(sort.permutation()[2], 0);
  EXPECT_EQ(sort.permutation()[3], 1);
}

}  // namespace
}  // namespace vrsph
