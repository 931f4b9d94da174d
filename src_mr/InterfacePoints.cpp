#include "src_mr/InterfacePoints.h"

#include <cmath>
#include <initializer_list>

namespace vrsph {

std::vector<InterfacePoint> interfacePoints(const VresBox& b, int iface, real dp, int dim, Real3 domainMin,
                                            Real3 domainMax, const int* periodic) {
  std::vector<InterfacePoint> out;
  const auto flat = [dim](int a) { return dim == 2 && a == 1; };
  // The far edge: width away from the fluid, outward from a child's box, inward into a hole.
  const real grow = b.inside > 0 ? b.width : -b.width;
  real lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = component(b.lo, a) - grow;
    hi[a] = component(b.hi, a) + grow;
    if (flat(a)) lo[a] = hi[a] = (component(b.lo, a) + component(b.hi, a)) / 2;
    if (!flat(a) && !(hi[a] > lo[a])) return out;  // a hole no wider than its two buffers
  }
  // Lattice of face cells along each axis: round(extent / dp), at least one.
  int n[3];
  real step[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = flat(a) ? 1 : static_cast<int>(std::lround((hi[a] - lo[a]) / dp));
    if (n[a] < 1) n[a] = 1;
    step[a] = flat(a) ? 0 : (hi[a] - lo[a]) / n[a];
  }
  const auto insideDomain = [&](Real3 x) {
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const real v = component(x, a), from = component(domainMin, a), to = component(domainMax, a);
      if (periodic && periodic[a] ? !(v >= from && v <= to) : !(v > from && v < to)) return false;
    }
    return true;
  };
  for (int a = 0; a < 3; ++a) {
    if (flat(a)) continue;
    // Tangential axes of the face normal to a, lower first (the flat axis contributes one cell).
    const int t0 = a == 0 ? 1 : 0, t1 = a == 2 ? 1 : 2;
    real area = 1;
    for (int t : {t0, t1})
      if (!flat(t)) area *= step[t];
    for (int side = 0; side < 2; ++side) {
      // The lower face's fluid lies toward +a for a child's box, toward -a for a hole.
      const real into = side == 0 ? 1 : -1;
      Real3 normal;
      setComponent(normal, a, b.inside > 0 ? into : -into);
      for (int j = 0; j < n[t1]; ++j) {
        for (int i = 0; i < n[t0]; ++i) {
          Real3 x;
          setComponent(x, a, side == 0 ? lo[a] : hi[a]);
          setComponent(x, t0, flat(t0) ? lo[t0] : lo[t0] + (i + real(0.5)) * step[t0]);
          setComponent(x, t1, flat(t1) ? lo[t1] : lo[t1] + (j + real(0.5)) * step[t1]);
          if (insideDomain(x)) out.push_back({x, normal, area, iface});
        }
      }
    }
  }
  return out;
}

}  // namespace vrsph
