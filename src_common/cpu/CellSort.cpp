#include "cpu/CellSort.h"

#include "cpu/OmpPolicy.h"

namespace vrsph {

void CellSort::build(const GridView& grid, const Real3* pos, int n) {
  const int ncell = grid.cellCount();
  cell_.resize(n);
#pragma omp parallel for schedule(static) if (n >= kOmpMinLight)
  for (int i = 0; i < n; ++i) cell_[i] = grid.cellOf(pos[i]);

  cellStart_.assign(ncell + 1, 0);
  for (int i = 0; i < n; ++i) ++cellStart_[cell_[i] + 1];
  for (int c = 0; c < ncell; ++c) cellStart_[c + 1] += cellStart_[c];

  perm_.resize(n);
  std::vector<int> next(cellStart_.begin(), cellStart_.end() - 1);
  for (int i = 0; i < n; ++i) perm_[next[cell_[i]]++] = i;
}

}  // namespace vrsph
