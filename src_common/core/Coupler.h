// The VR phase as the driver sees it: buffer creation/deletion and interpolation between
// subdomains once they hold states at the same time. A single-resolution run has none.
#pragma once
#include <cstdint>

namespace vrsph {

class Coupler {
 public:
  virtual ~Coupler() = default;
  /// Subdomains listed in the event are synchronised at tick (units of dt_min / 2).
  virtual void couple(std::int64_t tick) = 0;
};

}  // namespace vrsph
