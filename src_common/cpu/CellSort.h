// Reorders particles by cell (a stable counting sort: the per-cell counts are the cell table the
// neighbour loop needs anyway) so that neighbours are close in memory.
#pragma once
#include <vector>

#include "cpu/OmpPolicy.h"
#include "physics/GridView.h"

namespace vrsph {

class CellSort {
 public:
  /// Computes the cell of each of the n positions, the stable permutation and cellStart.
  void build(const GridView& grid, const Real3* pos, int n);

  const std::vector<int>& cellStart() const { return cellStart_; }
  const std::vector<int>& permutation() const { return perm_; }

  /// a <- a[perm], using scratch as the second buffer (swapped in).
  template <class T>
  void apply(std::vector<T>& a, std::vector<T>& scratch) const {
    const int n = static_cast<int>(perm_.size());
    scratch.resize(n);
#pragma omp parallel for schedule(static) if (n >= kOmpMinLight)
    for (int i = 0; i < n; ++i) scratch[i] = a[perm_[i]];
    a.swap(scratch);
  }

 private:
  std::vector<int> cell_, perm_, cellStart_;
};

}  // namespace vrsph
