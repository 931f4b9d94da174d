// The solver constants of one resolution as a pure function of the case and dp. rho0, gamma, c0
// and B are shared by every subdomain: density is interpolated across interfaces, so the
// equation of state must be the same on both sides (docs/design.md, variable resolution).
#pragma once
#include "case/CaseDef.h"
#include "physics/SimParams.h"

namespace vrsph {

struct SharedConstants {
  real hswl = 0;         // water height used for speedsystem (auto or given)
  real speedSystem = 0;  // sqrt(|g| hswl) (auto or given)
  real c0 = 0;
  real B = 0;
};

/// hswl, speedsystem, c0 and B from the constants (DualSPHysics rules); fluidHeight is the extent
/// in z of the fluid particles, used when hswl is automatic. Throws CaseError when c0 is zero.
SharedConstants sharedConstants(const CaseDef& def, real fluidHeight);

/// SimParams of a subdomain of particle spacing dp: h (coefh, hdp, or a given h scaled with dp),
/// kernel constants, masses (automatic, or given ones scaled with dp^dim), viscosity, density
/// diffusion, shifting and exclusion limits. The domain and grid boxes are left to the caller.
SimParams resolutionParams(const CaseDef& def, const SharedConstants& s, real dp);

}  // namespace vrsph
