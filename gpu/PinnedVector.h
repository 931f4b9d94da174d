// Page-locked host storage (gpu/DeviceArray.h, hostAlloc) for what crosses the link at every step
// or VR (the interface samples, the counts and maxima read back behind queued copies): a pageable
// copy goes through a staging buffer, and only a copy into page-locked memory can be queued
// without the host waiting. Reallocated only when its capacity grows; the contents are not kept
// then (every user overwrites all of it).
#pragma once
#include <cstddef>

#include "gpu/DeviceArray.h"

namespace vrsph::gpu {

template <class T>
class PinnedVector {
 public:
  PinnedVector() = default;
  PinnedVector(const PinnedVector&) = delete;
  PinnedVector& operator=(const PinnedVector&) = delete;
  ~PinnedVector() { hostFree(p_); }

  void resize(std::size_t n) {
    if (n > cap_) {
      hostFree(p_);
      p_ = nullptr;
      p_ = static_cast<T*>(hostAlloc(n * sizeof(T)));
      cap_ = n;
    }
    n_ = n;
  }
  T* data() { return p_; }
  const T* data() const { return p_; }
  std::size_t size() const { return n_; }
  const T& operator[](std::size_t i) const { return p_[i]; }

 private:
  T* p_ = nullptr;
  std::size_t n_ = 0, cap_ = 0;
};

}  // namespace vrsph::gpu
