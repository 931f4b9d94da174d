#include <cub/device/device_radix_sort.cuh>
#include <stdexcept>

#include "gpu/GpuCellSort.h"
#include "gpu/GpuCheck.cuh"

namespace vrsph::gpu {

namespace {

__global__ void cellKeysKernel(GridView grid, const Real3* __restrict__ pos, int n, int* __restrict__ cell) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) cell[i] = grid.cellOf(pos[i]);
}

__global__ void iotaKernel(int n, int* __restrict__ index) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) index[i] = i;
}

/// cellStart[c] = first sorted position whose cell is >= c (lower bound), c = 0..ncell.
__global__ void cellStartKernel(const int* __restrict__ sortedCell, int n, int ncell,
                                int* __restrict__ cellStart) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c > ncell) return;
  int lo = 0, hi = n;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (sortedCell[mid] < c)
      lo = mid + 1;
    else
      hi = mid;
  }
  cellStart[c] = lo;
}

/// Bits needed for keys 0..ncell-1: the radix sort skips the rest.
int keyBits(int ncell) {
  int b = 1;
  while (b < 31 && (1 << b) < ncell) ++b;
  return b;
}

}  // namespace

int* GpuCellSort::keysFor(int n) {
  cell_.resize(n);
  return cell_.data();
}

void GpuCellSort::build(const GridView& grid, const Real3* pos, int n) {
  keysFor(n);
  if (n > 0) {
    cellKeysKernel<<<blocksFor(n), kBlock>>>(grid, pos, n, cell_.data());
    VRSPH_CUDA_LAUNCHED(cellKeysKernel);
  }
  buildFromKeys(grid, n);
}

void GpuCellSort::buildFromKeys(const GridView& grid, int n) {
  const int ncell = grid.cellCount();
  if (static_cast<int>(cell_.size()) != n) throw std::logic_error("GpuCellSort: keys of another size");
  cellSorted_.resize(n);
  perm_.resize(n);
  cellStart_.resize(ncell + 1);
  if (static_cast<int>(index_.size()) != n) {  // the sort's input values 0..n-1: the sort leaves them
    index_.resize(n);
    if (n > 0) {
      iotaKernel<<<blocksFor(n), kBlock>>>(n, index_.data());
      VRSPH_CUDA_LAUNCHED(iotaKernel);
    }
  }
  if (n > 0) {
    std::size_t bytes = 0;
    const int bits = keyBits(ncell);
    VRSPH_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, bytes, cell_.data(), cellSorted_.data(),
                                                     index_.data(), perm_.data(), n, 0, bits));
    temp_.resize(bytes);
    VRSPH_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(temp_.data(), bytes, cell_.data(), cellSorted_.data(),
                                                     index_.data(), perm_.data(), n, 0, bits));
  }
  cellStartKernel<<<blocksFor(ncell + 1), kBlock>>>(cellSorted_.data(), n, ncell, cellStart_.data());
  VRSPH_CUDA_LAUNCHED(cellStartKernel);
}

}  // namespace vrsph::gpu
