#include <string>

#include "gpu/DeviceArray.h"
#include "gpu/GpuCheck.cuh"

namespace vrsph::gpu {

namespace {
/// alloc(&p, bytes) (cudaMalloc, cudaMallocHost) or an error naming the size and the memory.
template <class Alloc>
void* allocOrThrow(Alloc alloc, std::size_t bytes, const char* what) {
  if (bytes == 0) return nullptr;
  void* p = nullptr;
  const cudaError_t e = alloc(&p, bytes);
  if (e != cudaSuccess)
    throw std::runtime_error("GPU: cannot allocate " + std::to_string(bytes) + " bytes of " + what + ": " +
                             cudaGetErrorString(e));
  return p;
}
}  // namespace

void* deviceAlloc(std::size_t bytes) {
  return allocOrThrow([](void** p, std::size_t n) { return cudaMalloc(p, n); }, bytes, "device memory");
}

void deviceFree(void* p) noexcept {
  if (p) cudaFree(p);
}

void copyHostToDevice(void* dst, const void* src, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyHostToDevice));
}
void copyDeviceToHost(void* dst, const void* src, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToHost));
}
void copyDeviceToHostAsync(void* dst, const void* src, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemcpyAsync(dst, src, bytes, cudaMemcpyDeviceToHost, 0));
}
void copyDeviceToDevice(void* dst, const void* src, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice));
}
void deviceZero(void* p, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemset(p, 0, bytes));
}
void* hostAlloc(std::size_t bytes) {
  return allocOrThrow([](void** p, std::size_t n) { return cudaMallocHost(p, n); }, bytes,
                      "page-locked host memory");
}
void hostFree(void* p) noexcept {
  if (p) cudaFreeHost(p);
}

}  // namespace vrsph::gpu
