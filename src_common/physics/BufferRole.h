// What a fluid-array particle is, in one byte per particle that both backends keep when a case
// has open boundaries or variable-resolution interfaces: 0 fluid; 1..kMaxOpenRoles a buffer
// particle of that open-boundary zone; kVresRole + j a buffer particle of the subdomain's
// interface j (its outer part is the fixed margin). A buffer particle of either kind takes no
// forces (its rates are zeroed) and moves with the velocity its buffer gives it; only role 0
// particles are donors of an interpolation.
#pragma once
#include <cstdint>

#include "physics/HostDevice.h"

namespace vrsph {

constexpr int kMaxOpenRoles = 15;
constexpr std::uint8_t kVresRole = 16;

VRSPH_HD bool isOpenRole(int role) {
  return role > 0 && role <= kMaxOpenRoles;
}
VRSPH_HD bool isVresRole(int role) {
  return role >= kVresRole;
}

}  // namespace vrsph
