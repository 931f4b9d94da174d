// A host vector whose storage is page-locked (gpu/DeviceArray.h, hostPin) for the copies that
// cross the link every VR (the interface samples): a pageable copy goes through a staging buffer
// at a fraction of the link's speed. Pinned again only when its capacity grows.
#pragma once
#include <cstddef>
#include <vector>

#include "gpu/DeviceArray.h"

namespace vrsph::gpu {

template <class T>
class PinnedVector {
 public:
  PinnedVector() = default;
  PinnedVector(const PinnedVector&) = delete;
  PinnedVector& operator=(const PinnedVector&) = delete;
  ~PinnedVector() { unpin(); }

  void resize(std::size_t n) {
    if (n > v_.capacity()) {
      unpin();
      v_.reserve(n);
      hostPin(v_.data(), v_.capacity() * sizeof(T));
      pinned_ = v_.data();
    }
    v_.resize(n);
  }
  T* data() { return v_.data(); }
  std::size_t size() const { return v_.size(); }
  const std::vector<T>& vector() const { return v_; }

 private:
  void unpin() noexcept {
    if (pinned_ != nullptr) hostUnpin(pinned_);
    pinned_ = nullptr;
  }
  std::vector<T> v_;
  T* pinned_ = nullptr;
};

}  // namespace vrsph::gpu
