// Constants of one subdomain that the physics functions read. Plain data, copied to the device
// as a kernel argument.
#pragma once
#include "physics/Real3.h"

namespace vrsph {

struct SimParams {
  int dim = 3;
  real dp = 0;
  real h = 0;
  real support = 0;     // kernel support radius (2h)
  real kernelNorm = 0;  // aD of the kernel (dimension dependent)
  // Set by withReciprocals: the pair loop multiplies by these where it would divide (a double
  // division costs about ten FP64 instructions on a GPU).
  real invH = 0;      // 1 / h
  real gradNorm = 0;  // aD / h^2
  real rho0 = 1000;
  real gamma = 7;
  real B = 0;            // Tait coefficient rho0 c0^2 / gamma
  real pBackground = 0;  // added to the EOS pressure in the momentum equation (internal flows)
  real c0 = 0;
  real cfl = 0.2;
  Real3 gravity;
  real massFluid = 0;
  real massBound = 0;
  real alpha = 0;  // artificial viscosity
  real nu = 0;     // laminar kinematic viscosity
  real viscoBoundFactor = 1;
  int wallNoSlip = 0;         // walls take the no-slip velocity 2 v_wall - v_fluid in viscous terms
  real eta2 = 0;              // 0.01 h^2
  real ddtCoef = 0;           // 2 delta h c0 of the density diffusion term
  real shiftA = 2;            // Fickian shifting coefficient (positive)
  real shiftTFS = 1.5;        // free-surface threshold on div r
  real shiftCap = 0;          // max shift per step (0.1 dp)
  int shiftModel = 0;         // 0: Fickian (Skillen et al. 2013), 1: PST of delta+-SPH (Sun et al. 2017)
  real shiftR = 0;            // PST anti-clumping weight R (0.2); 0 for Fickian
  real shiftW0 = 0;           // W at r = dp (PST)
  real shiftBoundFactor = 0;  // 1: boundary particles enter grad C (Shifting=3, full)
  int periodic[3] = {0, 0, 0};
  Real3 domainMin, domainMax;  // outside: excluded (periodic axes wrap instead)
  real rhopOutMin = 0, rhopOutMax = 0;
};

/// p with the reciprocals derived from h and kernelNorm (the solvers apply it to what they get).
inline SimParams withReciprocals(SimParams p) {
  p.invH = 1 / p.h;
  p.gradNorm = p.kernelNorm / (p.h * p.h);
  return p;
}

}  // namespace vrsph
