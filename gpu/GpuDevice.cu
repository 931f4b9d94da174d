#include <cuda_runtime.h>

#include <cstdio>

#include "gpu/GpuDevice.h"

namespace vrsph::gpu {

namespace {
__global__ void probeKernel() {}
}  // namespace

DeviceInfo queryDevice() {
  DeviceInfo d;
#ifdef VRSPH_CUDA_ARCHITECTURES
  d.builtFor = VRSPH_CUDA_ARCHITECTURES;
#endif
  cudaError_t e = cudaGetDeviceCount(&d.count);
  if (e != cudaSuccess || d.count == 0) {
    d.count = 0;
    d.reason = e != cudaSuccess ? std::string(cudaGetErrorString(e)) : "no CUDA device visible";
    cudaGetLastError();  // clear the sticky-free error so later calls start clean
    return d;
  }
  cudaDeviceProp prop{};
  e = cudaGetDeviceProperties(&prop, 0);
  if (e != cudaSuccess) {
    d.reason = std::string("cannot read device 0: ") + cudaGetErrorString(e);
    return d;
  }
  d.name = prop.name;
  d.major = prop.major;
  d.minor = prop.minor;
  d.memoryBytes = prop.totalGlobalMem;
  // The build carries code for some architectures only: check that device 0 can run it.
  cudaFuncAttributes attr{};
  e = cudaFuncGetAttributes(&attr, probeKernel);
  if (e != cudaSuccess) {
    d.reason = "this build has no GPU code for compute capability " + std::to_string(d.major) + "." +
               std::to_string(d.minor) + " (built for " + d.builtFor +
               "; reconfigure with -DCMAKE_CUDA_ARCHITECTURES=" + std::to_string(d.major) +
               std::to_string(d.minor) + "): " + cudaGetErrorString(e);
    cudaGetLastError();
    return d;
  }
  d.usable = true;
  return d;
}

std::string describe(const DeviceInfo& d) {
  if (d.name.empty()) return "none";
  char mem[64];
  std::snprintf(mem, sizeof mem, "%.1f GiB", double(d.memoryBytes) / (1024.0 * 1024.0 * 1024.0));
  return d.name + " (compute " + std::to_string(d.major) + "." + std::to_string(d.minor) + ", " + mem + ")";
}

}  // namespace vrsph::gpu
