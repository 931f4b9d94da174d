// Runtime options of a solver backend, chosen from the case once.
#pragma once
#include <vector>

#include "core/BoundarySetup.h"
#include "physics/PhysicsOptions.h"
#include "physics/VresBox.h"

namespace vrsph {

enum class Integrator { Symplectic, Verlet };

struct SolverOptions {
  KernelType kernel = KernelType::Wendland;
  ViscoType visco = ViscoType::Artificial;
  DensityDiffusionType ddt = DensityDiffusionType::None;
  bool shifting = false;
  bool shiftWithBound = false;  // boundary particles enter grad C (DualSPHysics Shifting=3)
  Integrator integrator = Integrator::Symplectic;
  int verletSteps = 40;
  int mdbcSlip = 0;  // 0: DBC; 1..3: mDBC with that SlipMode (the particles carry ghost offsets)
  std::vector<BodySpec> bodies;
  std::vector<OpenZoneSpec> zones;
  std::vector<VresBox> interfaces;  // variable resolution: the subdomain's region (empty: none)
  int vresOrder = 1;                // buffer interpolation (VResOrder): 2 quadratic, 1 first order, 0 Shepard
  // Threads (lanes) that split a fluid particle's neighbours in the interaction, and a buffer
  // particle's or interface point's in the coupling: 1, or kInteractionLanes in a small
  // variable-resolution subdomain (lanesFor, physics/LaneSplit.h). Both backends sum the lanes'
  // shares in the same tree, so the choice changes the rounding, not the backends' agreement.
  int lanes = 1;
};

}  // namespace vrsph
