// One interface of a variable-resolution subdomain as the physics sees it: an axis-aligned box
// whose boundary separates the subdomain's fluid region from a partner subdomain (docs/design.md,
// variable resolution). A child's own box has its fluid inside; the hole a child cuts in its
// parent has the parent's fluid outside. Plain data, copied to the device as a kernel argument.
#pragma once
#include "physics/Real3.h"

namespace vrsph {

/// Most interfaces one subdomain may have (its own box plus the holes of its children).
constexpr int kMaxVresInterfaces = 8;

struct VresBox {
  Real3 lo, hi;      // the box boundary (the interface itself)
  int inside = 1;    // +1: the subdomain's fluid is inside the box; -1: outside it
  real width = 0;    // buffer thickness beyond the interface, away from the fluid (length units)
  real margin = 0;   // fixed-particle layer beyond the buffer's far edge (about 2h)
  int partner = -1;  // index of the subdomain on the other side
};

}  // namespace vrsph
