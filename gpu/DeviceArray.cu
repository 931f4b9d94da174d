#include <string>

#include "gpu/DeviceArray.h"
#include "gpu/GpuCheck.cuh"

namespace vrsph::gpu {

void* deviceAlloc(std::size_t bytes) {
  if (bytes == 0) return nullptr;
  void* p = nullptr;
  const cudaError_t e = cudaMalloc(&p, bytes);
  if (e != cudaSuccess)
    throw std::runtime_error("GPU: cannot allocate " + std::to_string(bytes) +
                             " bytes of device memory: " + cudaGetErrorString(e));
  return p;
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
  if (bytes == 0) return nullptr;
  void* p = nullptr;
  const cudaError_t e = cudaMallocHost(&p, bytes);
  if (e != cudaSuccess)
    throw std::runtime_error("GPU: cannot allocate " + std::to_string(bytes) +
                             " bytes of page-locked host memory: " + cudaGetErrorString(e));
  return p;
}
void hostFree(void* p) noexcept {
  if (p) cudaFreeHost(p);
}

}  // namespace vrsph::gpu
