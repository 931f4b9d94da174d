// Cell grid of a subdomain: cells no smaller than the kernel support over the domain box.
#pragma once
#include <cmath>

#include "physics/GridView.h"
#include "physics/SimParams.h"

namespace vrsph {

/// A GridView with its geometry filled in (no particle data yet).
inline GridView makeGridGeometry(const SimParams& p) {
  GridView g;
  g.origin = p.domainMin;
  g.support2 = p.support * p.support;
  for (int d = 0; d < 3; ++d) {
    const real len = component(p.domainMax, d) - component(p.domainMin, d);
    const int n = len > 0 ? static_cast<int>(std::floor(len / p.support)) : 1;
    g.nc[d] = n < 1 ? 1 : n;
    g.invCell[d] = len > 0 ? g.nc[d] / len : 0;
    g.period[d] = p.periodic[d] ? len : 0;
  }
  return g;
}

}  // namespace vrsph
