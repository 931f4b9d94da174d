// A CUDA event on the default stream, for reading back a result queued without a host round trip
// (copyDeviceToHostAsync): record() after the copy, wait() before the host reads it; wait() costs
// nothing once a later synchronising call has drained the stream. Plain C++ header.
#pragma once

struct CUevent_st;  // cudaEvent_t's pointee, so that the app includes this without nvcc

namespace vrsph::gpu {

class DeviceEvent {
 public:
  DeviceEvent() = default;  // created at the first record(): a member costs nothing without a device
  ~DeviceEvent();
  DeviceEvent(const DeviceEvent&) = delete;
  DeviceEvent& operator=(const DeviceEvent&) = delete;

  void record();      // after the work queued so far
  void wait() const;  // until that work has completed (at once if never recorded)

 private:
  CUevent_st* e_ = nullptr;
};

}  // namespace vrsph::gpu
