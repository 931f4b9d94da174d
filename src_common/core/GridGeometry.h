// Cell grid of a subdomain: cells no smaller than half the kernel support over its grid box,
// scanned two cells to each side. Against cells of a whole support (3x3x3), the 5x5x5 scan of
// half-support cells visits 43% fewer candidates per neighbour in 3D (3.7 instead of 6.45); the
// row trim of forEachNeighbour takes that to 2.5 (2D: 1.7 instead of 2.0).
#pragma once
#include <cmath>

#include "physics/GridView.h"
#include "physics/SimParams.h"

namespace vrsph {

constexpr int kCellReach = 2;

/// A GridView with its geometry filled in (no particle data yet). 2D cases (x-z) get one cell in y.

inline GridView makeGridGeometry(const SimParams& p) {
  GridView g;
  g.reach = kCellReach;
  const real cellMin = p.support / kCellReach;
  const bool onDomain =
      p.gridMin.x == p.gridMax.x && p.gridMin.y == p.gridMax.y && p.gridMin.z == p.gridMax.z;
  const Real3 lo = onDomain ? p.domainMin : p.gridMin, hi = onDomain ? p.domainMax : p.gridMax;
  g.origin = lo;
  g.support2 = p.support * p.support;
  // The row trim of forEachNeighbour works from the cells of the last sort: 1% of slack covers the
  // half step a particle moves before the corrector's interaction (|v| dt / 2 < 0.005 support at
  // CFL 0.2 and |v| < 0.1 c0), so no pair is lost that the full block would have found.
  g.trim2 = (1.01 * p.support) * (1.01 * p.support);
  for (int d = 0; d < 3; ++d) {
    const real len = component(hi, d) - component(lo, d);
    const int n = (len > 0 && !(p.dim == 2 && d == 1)) ? static_cast<int>(std::floor(len / cellMin)) : 1;
    g.nc[d] = n < 1 ? 1 : n;
    g.invCell[d] = len > 0 ? g.nc[d] / len : 0;
    g.cell[d] = len > 0 ? len / g.nc[d] : 0;
    g.period[d] = p.periodic[d] ? len : 0;
  }
  return g;
}

}  // namespace vrsph
