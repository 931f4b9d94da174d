// Force and moment of the fluid on one body (the boundary particles of one mk).
#pragma once
#include "physics/Real3.h"

namespace vrsph {

struct BodyLoad {
  int mk = 0;
  double time = 0;  // the state the interaction saw (mid-step for the symplectic corrector)
  Real3 force, moment;
};

}  // namespace vrsph
