// Small generic kernels of the GPU backend: gather by a permutation, order-keeping compaction and
// appending; the pressure write that kernels which compute a density can fuse in.
#pragma once
#include <algorithm>
#include <vector>

#include "gpu/DeviceArray.h"
#include "gpu/GpuCheck.cuh"
#include "physics/Eos.h"
#include "physics/SimParams.h"

namespace vrsph::gpu {

/// Where a kernel that has just computed a density writes its momentum pressure (saves a pass
/// that reads the density again). press null: the pressure is left to a later pass.
struct PressureOut {
  freal* press = nullptr;
  freal rho0 = 0, B = 0, gamma = 0, pBackground = 0;

  __device__ void write(int i, freal rho) const {
    if (press) press[i] = momentumPressure(rho, rho0, B, gamma, pBackground);
  }
};

inline PressureOut pressureOut(const SimParams& p, freal* press) {
  return PressureOut{press, p.rho0, static_cast<freal>(p.B), p.gamma, p.pBackground};
}

/// Up to N small structs (open-boundary zones, interfaces) passed to a kernel by value, in the
/// kernel parameter space.
template <class T, int N>
struct KernelTable {
  T item[N];
  int n = 0;
};

template <int N, class T>
KernelTable<T, N> kernelTable(const std::vector<T>& items) {
  KernelTable<T, N> t;
  std::copy(items.begin(), items.begin() + std::min<std::size_t>(items.size(), N), t.item);
  t.n = static_cast<int>(std::min<std::size_t>(items.size(), N));
  return t;
}

template <class T>
__global__ void gatherKernel(int n, const int* __restrict__ perm, const T* __restrict__ in,
                             T* __restrict__ out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = in[perm[i]];
}

/// a <- a[perm] (n = perm's size), using scratch as the second buffer (swapped in).
template <class T>
void gather(const int* perm, int n, DeviceArray<T>& a, DeviceArray<T>& scratch) {
  scratch.resize(n);
  if (n > 0) {
    gatherKernel<<<blocksFor(n), kBlock>>>(n, perm, a.data(), scratch.data());
    VRSPH_CUDA_LAUNCHED(gatherKernel);
  }
  a.swap(scratch);
}

template <class T>
__global__ void compactKernel(int n, const int* __restrict__ keep, const int* __restrict__ dst,
                              const T* __restrict__ in, T* __restrict__ out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n && keep[i]) out[dst[i]] = in[i];
}

/// Keeps the entries i with keep[i] != 0, in order; dst is the exclusive sum of keep and
/// kept the number of them.
template <class T>
void compact(const int* keep, const int* dst, int n, int kept, DeviceArray<T>& a, DeviceArray<T>& scratch) {
  scratch.resize(kept);
  if (n > 0) {
    compactKernel<<<blocksFor(n), kBlock>>>(n, keep, dst, a.data(), scratch.data());
    VRSPH_CUDA_LAUNCHED(compactKernel);
  }
  a.swap(scratch);
}

template <class T>
__global__ void setAllKernel(int n, T value, T* __restrict__ out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = value;
}

/// a[0..n) <- value.
template <class T>
void setAll(DeviceArray<T>& a, int n, T value) {
  if (n > 0) {
    setAllKernel<<<blocksFor(n), kBlock>>>(n, value, a.data());
    VRSPH_CUDA_LAUNCHED(setAllKernel);
  }
}

/// a <- a followed by tail.
template <class T>
void append(DeviceArray<T>& a, const DeviceArray<T>& tail) {
  const std::size_t n0 = a.size();
  a.resize(n0 + tail.size());
  if (!tail.empty()) copyDeviceToDevice(a.data() + n0, tail.data(), tail.size() * sizeof(T));
}

}  // namespace vrsph::gpu
