// Several device-to-device copies in one kernel launch: the LTS guard keeps a dozen arrays per
// subdomain at every global step's start, and a launch per array was a tenth of that step's
// launches on the small subdomains where launches bound the step (docs/results/lts.md, "Launch
// overhead"). Plain C++ header.
#pragma once
#include <cstddef>
#include <vector>

#include "gpu/DeviceArray.h"

namespace vrsph::gpu {

class DeviceCopyBatch {
 public:
  /// dst becomes a copy of src (sized now, copied at run()).
  template <class T>
  void add(DeviceArray<T>& dst, const DeviceArray<T>& src) {
    dst.resizeDiscarding(src.size());
    add(dst.data(), src.data(), src.size() * sizeof(T));
  }
  void add(void* dst, const void* src, std::size_t bytes);
  /// Queues the copies added since the last run (in launches of up to kMaxSegments), then forgets them.
  void run();

  static constexpr int kMaxSegments = 16;

 private:
  struct Segment {
    void* dst;
    const void* src;
    std::size_t bytes;
  };
  std::vector<Segment> seg_;
};

}  // namespace vrsph::gpu
