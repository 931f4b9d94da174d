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

// cellStart[c] = the first sorted position whose cell is >= c (a lower bound), c = 0..ncell.
// Most cells are found from the particles: the first particle of each occupied cell writes its
// cell's entry and those of the empty cells just before it (and the last particle those after
// it), when that run is short. The few cells of longer empty runs keep the sentinel -1 and take a
// binary search. This reads the sorted keys once instead of searching them for every cell.
constexpr int kShortRun = 32;
constexpr int kUnset = -1;  // cudaMemset byte 0xFF

__global__ void cellStartFromParticlesKernel(const int* __restrict__ sortedCell, int n, int ncell,
                                             int* __restrict__ cellStart) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const int c = sortedCell[i];
  const int before = i > 0 ? sortedCell[i - 1] : -1;
  if (c != before && c - before <= kShortRun)
    for (int k = before + 1; k <= c; ++k) cellStart[k] = i;
  else if (c != before)
    cellStart[c] = i;
  if (i == n - 1 && ncell - c <= kShortRun)
    for (int k = c + 1; k <= ncell; ++k) cellStart[k] = n;
}

__global__ void cellStartSearchKernel(const int* __restrict__ sortedCell, int n, int ncell,
                                      int* __restrict__ cellStart) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c > ncell || cellStart[c] != kUnset) return;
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
  VRSPH_CUDA_CHECK(cudaMemsetAsync(cellStart_.data(), 0xFF, (ncell + 1) * sizeof(int)));
  if (n > 0) {
    cellStartFromParticlesKernel<<<blocksFor(n), kBlock>>>(cellSorted_.data(), n, ncell, cellStart_.data());
    VRSPH_CUDA_LAUNCHED(cellStartFromParticlesKernel);
  }
  cellStartSearchKernel<<<blocksFor(ncell + 1), kBlock>>>(cellSorted_.data(), n, ncell, cellStart_.data());
  VRSPH_CUDA_LAUNCHED(cellStartSearchKernel);
}

}  // namespace vrsph::gpu
