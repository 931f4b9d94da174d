#include "gpu/DeviceEvent.h"
#include "gpu/GpuCheck.cuh"

namespace vrsph::gpu {

DeviceEvent::~DeviceEvent() {
  if (e_) cudaEventDestroy(e_);
}

void DeviceEvent::record() {
  // Timing off: the cheapest kind of event to record and to wait for.
  if (!e_) VRSPH_CUDA_CHECK(cudaEventCreateWithFlags(&e_, cudaEventDisableTiming));
  VRSPH_CUDA_CHECK(cudaEventRecord(e_, 0));
}

void DeviceEvent::wait() const {
  if (!e_) return;
  VRSPH_CUDA_CHECK(cudaEventSynchronize(e_));
}

}  // namespace vrsph::gpu
