// Which CUDA device the GPU backend would run on, asked without side effects on the host code.
#pragma once
#include <cstddef>
#include <string>

namespace vrsph::gpu {

struct DeviceInfo {
  bool usable = false;       // a device is present and this build has code for it
  int count = 0;             // CUDA devices visible (CUDA_VISIBLE_DEVICES applies)
  std::string name;          // e.g. "NVIDIA H100 80GB HBM3"
  int major = 0, minor = 0;  // compute capability
  std::size_t memoryBytes = 0;
  std::string reason;    // why not usable (for the user), empty when usable
  std::string builtFor;  // CUDA architectures compiled in, e.g. "90"
};

/// Device 0 of the visible devices. Never throws.
DeviceInfo queryDevice();

/// One line for `vrsph info` and logs: "NVIDIA H100 80GB HBM3 (compute 9.0, 79.1 GiB)".
std::string describe(const DeviceInfo& d);

}  // namespace vrsph::gpu
