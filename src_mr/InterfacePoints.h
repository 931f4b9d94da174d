// The interface points of one variable-resolution interface: a lattice on the buffer's far edge
// where the partner's fluid is sampled and the inflowing mass accumulates until it makes a new
// buffer particle (physics/VresZone.h).
#pragma once
#include <vector>

#include "physics/Real3.h"
#include "physics/VresBox.h"

namespace vrsph {

struct InterfacePoint {
  Real3 pos;     // on the far edge, at the centre of its face cell
  Real3 normal;  // unit, axis-aligned, toward the subdomain's fluid (into the buffer)
  real area;     // the face cell: about dp (2D) or dp^2 (3D)
  int iface;     // index of the interface among its subdomain's
};

/// Points on the far edge of b's buffer (b's boundary moved by width away from the fluid: grown
/// for a child's box, shrunk for a hole), one at the centre of each cell of a lattice of spacing
/// about dp on each face. A face whose extent is not a multiple of dp gets round(extent / dp)
/// cells (at least 1) of the exact fraction, so the areas add up to the far edge's surface. Points
/// outside the open box (domainMin, domainMax) are dropped: no fluid flows in from beyond the
/// domain; on a periodic axis (periodic[a] != 0) the closed range is kept, since the fluid goes on
/// across the boundary. Order: faces x lo, x hi, (y lo, y hi,) z lo, z hi; on a face the lower tangential
/// axis runs fastest. In 2D (x-z) y is flat and the points lie on the box's mid-plane in y.
std::vector<InterfacePoint> interfacePoints(const VresBox& b, int iface, real dp, int dim, Real3 domainMin,
                                            Real3 domainMax, const int* periodic = nullptr);

}  // namespace vrsph
