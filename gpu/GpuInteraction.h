// The interaction launch of the GPU backend, as a function pointer chosen once per solver from the
// runtime options (the same dispatchFeatures as the CPU). Plain C++ declarations; the kernels are
// templates in GpuInteraction.cuh, instantiated per kernel/viscosity pair in generated .cu files so
// that a parallel build compiles them side by side.
#pragma once
#include <cstdint>

#include "core/SolverOptions.h"
#include "physics/ParticleInteraction.h"
#include "physics/TimeStep.h"

namespace vrsph::gpu {

/// Force and moment of the fluid on one boundary particle of a body (summed per body with CUB).
struct BodyTerm {
  Real3 force, moment;
};

/// Componentwise max of two criteria with std::max's choice (the CPU's reduction): the block
/// reduction of the fluid pass and the device reduction over its blocks.
struct MaxCriteria {
  VRSPH_HD StabilityCriteria operator()(const StabilityCriteria& a, const StabilityCriteria& b) const {
    StabilityCriteria c;
    c.aceMax = a.aceMax < b.aceMax ? b.aceMax : a.aceMax;
    c.viscDtMax = a.viscDtMax < b.viscDtMax ? b.viscDtMax : a.viscDtMax;
    c.velMax = a.velMax < b.velMax ? b.velMax : a.velMax;
    return c;
  }
};

/// The symplectic corrector run by the IC fluid pass itself (no shifting, no open boundaries): each
/// thread takes its particle from x^n (pos0, vel0, rho0) to x^{n+1} in place with the derivatives
/// still in registers, so ace and drho are not stored and read back. In place is safe because no
/// other thread reads a particle's x^n; the pass reads the predicted state of the neighbours from
/// the view. Also counts exclusions and non-finite states ({non-finite, excluded}, as the separate
/// corrector) and writes the cell key of each wrapped position for the next sort.
struct FusedCorrector {
  real dt = 0;
  Real3* pos0 = nullptr;  // null: no fused corrector
  Freal3* vel0 = nullptr;
  freal* rho0 = nullptr;
  int* counts = nullptr;
  int* cellKeys = nullptr;
};

/// Device pointers and sizes of one interaction (IP or IC).
struct InteractionArgs {
  InteractionView view;               // device pointers, cell order
  FluidDerivatives out;               // fluid derivatives (device)
  freal* boundDrho = nullptr;         // walls' d rho / dt (device)
  Freal3* boundViscVel = nullptr;     // walls' no-slip velocity (device), read by the fluid pass
  StabilityCriteria* crit = nullptr;  // running max |a|, viscDt, |v| (device): each block folds its own in
  int nFluid = 0, nBound = 0;
  // mDBC (mdbcSlip > 0): the wall pass takes density and viscous velocity from the ghost nodes.
  int mdbcSlip = 0;
  const Real3* ghost = nullptr;
  freal *boundRho = nullptr, *boundPress = nullptr;  // written by the mDBC pass
  // Open boundaries: buffer particles (zone != 0) get no derivatives and enter the criteria with
  // |a| = 0. Null without zones.
  const std::uint8_t* zone = nullptr;
  // Body loads (force phase only): the terms of the boundary particles bodyIdx[0..nBodyTerms).
  const int* bodyIdx = nullptr;
  const Real3* bodyCenter = nullptr;  // moment centre of each entry's body
  BodyTerm* bodyTerms = nullptr;
  int nBodyTerms = 0;
  FusedCorrector corrector;  // IC only, when set
  int lanes = 1;             // threads per fluid particle: 1, or kInteractionLanes (SolverOptions)
};

using InteractionLauncher = void (*)(const InteractionArgs&);

/// Launches the wall pass (DBC or mDBC), the fluid pass, the zeroing of open-boundary buffers and
/// the body terms (asynchronously, default stream), in the CPU's order.
template <class F>
void launchInteraction(const InteractionArgs& a);

/// The launcher for the options; throws std::runtime_error naming a combination not compiled in.
InteractionLauncher selectInteraction(const SolverOptions& o);

/// Adds the number of neighbour pairs (r > 0) of every fluid particle to *counter (device).
void launchPairCount(const InteractionView& v, int nFluid, unsigned long long* counter);

}  // namespace vrsph::gpu
