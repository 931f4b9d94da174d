// The GPU twin of cpu/CellSort: particles ordered by cell with a CUB radix sort of
// (cell, index) pairs. Radix sort is stable, so the order (and cellStart) equals the CPU's
// stable counting sort for the same positions.
#pragma once
#include <cstdint>

#include "gpu/DeviceArray.h"
#include "physics/GridView.h"

namespace vrsph::gpu {

class GpuCellSort {
 public:
  /// Computes the cell of each of the n device positions, the stable permutation and cellStart
  /// (ncell + 1 entries, on the device).
  void build(const GridView& grid, const Real3* pos, int n);
  /// Sizes the key array for n particles and returns it (device), for a kernel that already has
  /// the positions in registers to write grid.cellOf(x) there; buildFromKeys then sorts them.
  int* keysFor(int n);
  void buildFromKeys(const GridView& grid, int n);

  const int* cellStart() const { return cellStart_.data(); }
  const int* permutation() const { return perm_.data(); }
  int size() const { return static_cast<int>(perm_.size()); }
  /// Moves the cell table out (for arrays sorted once, such as the walls).
  DeviceArray<int> takeCellStart() { return std::move(cellStart_); }

 private:
  DeviceArray<int> cell_, cellSorted_, index_, perm_, cellStart_;
  DeviceArray<unsigned char> temp_;
};

}  // namespace vrsph::gpu
