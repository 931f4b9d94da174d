// The GPU backend's one array type: a typed buffer in device memory (structure of arrays, one
// DeviceArray per field). Plain C++: the CUDA calls live in DeviceArray.cu, so host code that
// holds a GpuSubdomain needs no CUDA header.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

namespace vrsph::gpu {

void* deviceAlloc(std::size_t bytes);  // throws std::runtime_error naming the size and the CUDA error
void deviceFree(void* p) noexcept;
void copyHostToDevice(void* dst, const void* src, std::size_t bytes);
void copyDeviceToHost(void* dst, const void* src, std::size_t bytes);
// Queued on the default stream, returns at once: dst must be page-locked (PinnedVector) and is
// read only after a later synchronising call or a DeviceEvent's wait.
void copyDeviceToHostAsync(void* dst, const void* src, std::size_t bytes);
void copyDeviceToDevice(void* dst, const void* src, std::size_t bytes);
void deviceZero(void* p, std::size_t bytes);
/// Page-locked host memory (cudaMallocHost): copies to and from it run at the link's speed without
/// a staging copy, and a queued copy returns at once. Its own pages: registering memory the
/// program already owns fails where two buffers share a page.
void* hostAlloc(std::size_t bytes);
void hostFree(void* p) noexcept;

template <class T>
class DeviceArray {
 public:
  using value_type = T;
  DeviceArray() = default;
  explicit DeviceArray(std::size_t n) { resize(n); }
  explicit DeviceArray(const std::vector<T>& host) { upload(host); }
  ~DeviceArray() { deviceFree(p_); }
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  DeviceArray(DeviceArray&& o) noexcept { swap(o); }
  DeviceArray& operator=(DeviceArray&& o) noexcept {
    swap(o);
    return *this;
  }

  T* data() { return static_cast<T*>(p_); }
  const T* data() const { return static_cast<const T*>(p_); }
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }

  /// New size; the first min(old, new) elements are kept. Shrinking keeps the allocation.
  void resize(std::size_t n) {
    if (n > cap_) {
      void* q = deviceAlloc(n * sizeof(T));
      if (n_ > 0) copyDeviceToDevice(q, p_, n_ * sizeof(T));
      deviceFree(p_);
      p_ = q;
      cap_ = n;
    }
    n_ = n;
  }
  /// New size, contents not kept (no copy when the allocation grows).
  void resizeDiscarding(std::size_t n) {
    n_ = 0;
    resize(n);
  }
  void zero() {
    if (n_ > 0) deviceZero(p_, n_ * sizeof(T));
  }
  void upload(const std::vector<T>& host) {
    resizeDiscarding(host.size());
    if (n_ > 0) copyHostToDevice(p_, host.data(), n_ * sizeof(T));
  }
  std::vector<T> download() const {
    std::vector<T> host(n_);
    if (n_ > 0) copyDeviceToHost(host.data(), p_, n_ * sizeof(T));
    return host;
  }
  void copyFrom(const DeviceArray& o) {
    resizeDiscarding(o.n_);
    if (n_ > 0) copyDeviceToDevice(p_, o.p_, n_ * sizeof(T));
  }
  void swap(DeviceArray& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    std::swap(cap_, o.cap_);
  }

 private:
  void* p_ = nullptr;
  std::size_t n_ = 0, cap_ = 0;
};

}  // namespace vrsph::gpu
