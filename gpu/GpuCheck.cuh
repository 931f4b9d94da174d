// CUDA error checks and launch shapes for the GPU backend's .cu files.
#pragma once
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace vrsph::gpu {

[[noreturn]] inline void throwCudaError(cudaError_t e, const char* what, const char* file, int line) {
  throw std::runtime_error(std::string("CUDA error in ") + what + " (" + file + ":" + std::to_string(line) +
                           "): " + cudaGetErrorName(e) + ": " + cudaGetErrorString(e));
}

#define VRSPH_CUDA_CHECK(expr)                                                                        \
  do {                                                                                                \
    const cudaError_t vrsphErr_ = (expr);                                                             \
    if (vrsphErr_ != cudaSuccess) ::vrsph::gpu::throwCudaError(vrsphErr_, #expr, __FILE__, __LINE__); \
  } while (0)

/// After a kernel launch: launch errors only (no synchronisation).
#define VRSPH_CUDA_LAUNCHED(name) VRSPH_CUDA_CHECK(cudaGetLastError())

constexpr int kBlock = 256;  // threads per block of the per-particle kernels
inline int blocksFor(int n) {
  return (n + kBlock - 1) / kBlock;
}

}  // namespace vrsph::gpu
