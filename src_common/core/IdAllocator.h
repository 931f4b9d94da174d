// The one source of new particle ids of a run: every subdomain that creates particles (open
// boundaries, variable-resolution buffers) takes a block here, so that ids never collide across
// subdomains. Checkpoints keep next() so that a restart continues the same sequence.
#pragma once
#include <cstdint>

#include "physics/ParticleId.h"

namespace vrsph {

class IdAllocator {
 public:
  explicit IdAllocator(ParticleId next = 0) : next_(next) {}

  /// The first of n consecutive new ids.
  ParticleId take(std::uint64_t n) {
    const ParticleId first = next_;
    next_ += n;
    return first;
  }
  ParticleId next() const { return next_; }
  void setNext(ParticleId next) { next_ = next; }

 private:
  ParticleId next_;
};

}  // namespace vrsph
