// <casedef><vres> (DualSPHysics v5.4): nested refinement boxes, as the case writes them. The
// subdomains they make (snapped boxes, buffers, holes) are derived in case/VresGeometry.h.
#pragma once
#include <vector>

#include "case/SourceLoc.h"
#include "physics/Real3.h"

namespace vrsph {

/// One <bufferbox>: a region refined by dpRatio with respect to its parent (the enclosing
/// bufferbox, or the whole case for a box directly under <vres>).
struct VresBoxDef {
  real dpRatio = 2;       // dp = parent dp / dpRatio
  Real3 point;            // lower corner as written
  Real3 size;             // as written, or <endpoint> - <point>
  real buffSizeH = 2;     // this box's buffer thickness in its own h; also the buffer of its children's holes
  real overlappingH = 0;  // how far the parent's fluid reaches into the box, in this box's h
  SourceLoc loc;
  std::vector<VresBoxDef> children;
};

/// Interpolation onto buffer particles: DualSPHysics's -vres_order / -vres_method / -vres_threshold
/// command-line options, given here as the parameters VResOrder, VResMethod, VResThreshold.
enum class VresMethod { Liu = 0, Mls = 1 };  // Liu-Liu corrected kernel; moving least squares

struct VresDef {
  bool present = false;  // a <vres> with at least one active <bufferbox>
  real buffSizeH = 2;    // <vres><buffsizeh>: the buffer of the holes cut in the root subdomain
  std::vector<VresBoxDef> boxes;
  int order = 1;  // 0: Shepard; 1: first-order corrected; 2: quadratic (moving least squares)
  VresMethod method = VresMethod::Liu;
  real threshold = 100;  // condition number of the correction matrix above which order 0 is used
  // VResMidStepRefill: buffers refilled at every half step of their own subdomain (a VR after each
  // finest predictor too), toward the partner's next state, linearly in time, when it is ahead
  // (docs/design.md, "Refill at every half step"). Off: at the finest level's step ends only.
  bool midStepRefill = false;
  SourceLoc loc;
};

}  // namespace vrsph
