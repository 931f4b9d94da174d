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
void copyDeviceToDevice(void* dst, const void* src, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice));
}
void deviceZero(void* p, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaMemset(p, 0, bytes));
}
void hostPin(void* p, std::size_t bytes) {
  VRSPH_CUDA_CHECK(cudaHostRegister(p, bytes, cudaHostRegisterDefault));
}
void hostUnpin(void* p) noexcept {
  cudaHostUnregister(p);
}

}  // namespace vrsph::gpu
