#include "case/ResolutionParams.h"

#include <cmath>

#include "case/CaseError.h"
#include "physics/Kernels.h"

namespace vrsph {

SharedConstants sharedConstants(const CaseDef& def, real fluidHeight) {
  const Constants& c = def.constants;
  SharedConstants s;
  s.hswl = c.hswlAuto ? fluidHeight : c.hswl;
  s.speedSystem = c.speedSystemAuto ? std::sqrt(norm(c.gravity) * s.hswl) : c.speedSystem;
  s.c0 = c.speedSoundAuto ? c.coefSound * s.speedSystem : c.speedSound;
  if (!(s.c0 > 0))
    throw CaseError(
        c.loc.line > 0 ? c.loc : def.definitionLoc,
        "the automatic speed of sound is zero (coefsound * sqrt(|g| * hswl) with no gravity or no "
        "water height); set <speedsound value=\"...\" auto=\"false\"/> in <constantsdef>");
  s.B = c.bAuto ? s.c0 * s.c0 * c.rho0 / c.gamma : c.b;
  return s;
}

SimParams resolutionParams(const CaseDef& def, const SharedConstants& s, real dp) {
  const Constants& c = def.constants;
  const Parameters& pr = def.params;
  SimParams p;
  const int dim = def.dim;
  // Given values are for the case's dp; at the root they are taken as they are (bit for bit).
  const bool atCaseDp = dp == def.dp;
  const real ratio = dp / def.dp;
  const real volumeRatio = dim == 2 ? ratio * ratio : ratio * ratio * ratio;
  p.dim = dim;
  p.dp = dp;
  p.h = !c.hAuto ? (atCaseDp ? c.h : c.h * ratio)
                 : (c.hdp > 0 ? c.hdp * dp : c.coefh * std::sqrt(real(dim)) * dp);
  p.support = 2 * p.h;
  const real h = p.h;
  const bool wendland = pr.kernel == KernelType::Wendland;
  p.kernelNorm =
      wendland ? Kernel<KernelType::Wendland>::norm(dim, h) : Kernel<KernelType::Cubic>::norm(dim, h);
  p.rho0 = c.rho0;
  p.gamma = c.gamma;
  p.gravity = toFreal3(c.gravity);
  p.c0 = s.c0;
  p.B = s.B;
  const real cellVolume = dim == 2 ? dp * dp : dp * dp * dp;
  p.massFluid = c.massFluidAuto ? c.rho0 * cellVolume : (atCaseDp ? c.massFluid : c.massFluid * volumeRatio);
  p.massBound = c.massBoundAuto ? c.rho0 * cellVolume : (atCaseDp ? c.massBound : c.massBound * volumeRatio);
  p.cfl = c.cflNumber;
  p.alpha = pr.viscoType == ViscoType::Artificial ? pr.visco : 0;
  p.nu = pr.viscoType == ViscoType::Laminar ? pr.visco : 0;
  p.viscoBoundFactor = pr.viscoBoundFactor;
  p.wallNoSlip = pr.wallNoSlip ? 1 : 0;
  p.pBackground = pr.backgroundPressure;
  p.shiftModel = pr.shiftModel;
  if (pr.shiftModel == 1) {  // PST (Sun et al. 2017): R = 0.2, n = 4, relative to W(dp)
    p.shiftR = real(0.2);
    p.shiftW0 = wendland ? Kernel<KernelType::Wendland>::w(dp / h, p.kernelNorm)
                         : Kernel<KernelType::Cubic>::w(dp / h, p.kernelNorm);
  }
  p.eta2 = real(0.01) * h * h;
  p = withReciprocals(p);
  p.ddtCoef = pr.densityDT == DensityDiffusionType::None ? 0 : 2 * pr.densityDTValue * h * p.c0;
  p.shiftA = pr.shifting == ShiftingMode::None ? 0 : std::abs(pr.shiftCoef);
  p.shiftTFS = pr.shiftTFS > 0 ? pr.shiftTFS : (dim == 2 ? real(1.5) : real(2.75));
  p.shiftCap = real(0.1) * dp;
  for (int a = 0; a < 3; ++a) p.periodic[a] = pr.periodic[a] ? 1 : 0;
  p.rhopOutMin = pr.rhopOutMin;
  p.rhopOutMax = pr.rhopOutMax;
  return p;
}

}  // namespace vrsph
