// The interaction launch of the GPU backend, as a function pointer chosen once per solver from the
// runtime options (the same dispatchFeatures as the CPU). Plain C++ declarations; the kernels are
// templates in GpuInteraction.cuh, instantiated per kernel/viscosity pair in generated .cu files so
// that a parallel build compiles them side by side.
#pragma once
#include "core/SolverOptions.h"
#include "physics/ParticleInteraction.h"
#include "physics/TimeStep.h"

namespace vrsph::gpu {

/// Device pointers and sizes of one interaction (IP or IC).
struct InteractionArgs {
  InteractionView view;               // device pointers, cell order
  FluidDerivatives out;               // fluid derivatives (device)
  real* boundDrho = nullptr;          // walls' d rho / dt (device)
  Real3* boundViscVel = nullptr;      // walls' no-slip velocity (device), read by the fluid pass
  StabilityCriteria* crit = nullptr;  // per fluid particle: |a|, viscDt, |v| (device)
  int nFluid = 0, nBound = 0;
};

using InteractionLauncher = void (*)(const InteractionArgs&);

/// Launches the wall pass then the fluid pass (asynchronously, default stream).
template <class F>
void launchInteraction(const InteractionArgs& a);

/// The launcher for the options; throws std::runtime_error naming a combination not compiled in.
InteractionLauncher selectInteraction(const SolverOptions& o);

/// Adds the number of neighbour pairs (r > 0) of every fluid particle to *counter (device).
void launchPairCount(const InteractionView& v, int nFluid, unsigned long long* counter);

}  // namespace vrsph::gpu
