// The subdomains of a variable-resolution case: the root (the whole case) and one per <bufferbox>,
// each with its box snapped to its lattice, its interfaces (physics/VresBox.h) and the extent that
// its particles and cell grid cover. A pure function of the case, checked against it.
#pragma once
#include <vector>

#include "case/CaseDef.h"
#include "physics/VresBox.h"

namespace vrsph {

struct SubdomainGeometry {
  int index = 0;    // 0: root (the whole case), then the boxes depth-first in file order
  int parent = -1;  // -1 for the root
  int depth = 0;
  real dp = 0, h = 0;  // h = hRoot * dp / dpRoot, so any h rule of the case scales with dp
  bool root = true;
  Real3 origin;                     // a node of this subdomain's lattice (root: pointmin)
  Real3 boxLo, boxHi;               // the box on the parent's half nodes (root: pointmin..pointmax)
  std::vector<VresBox> interfaces;  // own box first (not for the root), then each child's hole
  Real3 gridMin, gridMax;           // child: box grown by width + margin; root: pointmin..pointmax
  SourceLoc loc;                    // the <bufferbox> (root: <definition>)
};

/// Subdomain 0 is the whole case; without <vres> it is the only one and has no interfaces.
/// Throws CaseError at the <bufferbox> whose box, buffer or hole does not fit.
std::vector<SubdomainGeometry> decomposeDomain(const CaseDef& def, real hRoot);

}  // namespace vrsph
