// What a fluid-array particle is, in one byte per particle that both backends keep when a case
// has open boundaries or variable-resolution interfaces: 0 fluid; 1..kMaxOpenRoles a buffer
// particle of that open-boundary zone; kVresRole + j a buffer particle of the subdomain's
// interface j, kVresMarginRole + j one of the fixed margin beyond that buffer's far edge. A buffer
// particle of either kind takes no forces and moves with the velocity its buffer gives it; only
// role 0 particles are donors of a coupling interpolation, and margin particles are no donors of
// the walls' (mDBC) either.
#pragma once
#include <cstdint>

#include "physics/HostDevice.h"
#include "physics/VresBox.h"

namespace vrsph {

constexpr int kMaxOpenRoles = 15;
constexpr std::uint8_t kVresRole = 16;
constexpr std::uint8_t kVresMarginRole = kVresRole + kMaxVresInterfaces;

VRSPH_HD bool isOpenRole(int role) {
  return role > 0 && role <= kMaxOpenRoles;
}
VRSPH_HD bool isVresRole(int role) {  // buffer or margin
  return role >= kVresRole;
}
VRSPH_HD bool isVresMarginRole(int role) {
  return role >= kVresMarginRole;
}
/// The interface of a buffer or margin role.
VRSPH_HD int vresInterfaceOf(int role) {
  return (role - kVresRole) % kMaxVresInterfaces;
}

}  // namespace vrsph
