// What the driver and the coupler see of a backend's particle system: one subdomain with its own
// particles, dp, h, mass, cell grid and time step, advanced through the phase hooks.
#pragma once
#include <cstdint>
#include <vector>

#include "core/BodyLoad.h"
#include "core/ExcludedParticle.h"
#include "core/IdAllocator.h"
#include "core/Phase.h"
#include "core/SubdomainState.h"
#include "physics/SimParams.h"
#include "physics/TimeStep.h"

namespace vrsph {

class Subdomain {
 public:
  virtual ~Subdomain() = default;

  virtual int index() const = 0;
  virtual const SimParams& params() const = 0;
  /// Integrator stages per step: 2 (symplectic: IP PRE IC COR) or 1 (Verlet: IP PRE).
  virtual int stages() const = 0;

  /// IP or IC: neighbour search (IP) and the particle interaction at the current state.
  virtual void interact(Phase phase) = 0;
  /// PRE: symplectic predictor half step, or the whole Verlet step.
  virtual void predict(real dt) = 0;
  /// COR: corrector to the end of the step; particles that left are excluded at time tEnd.
  virtual void correct(real dt, double tEnd) = 0;

  /// Max of the stability data over the interactions since the last reset.
  virtual StabilityCriteria criteria() const = 0;
  virtual void resetCriteria() = 0;

  virtual std::size_t particleCount() const = 0;
  virtual std::size_t fluidCount() const = 0;
  /// Neighbour pairs evaluated by interactions since the last call (both sides counted once each).
  virtual std::uint64_t takePairCount() = 0;
  virtual std::vector<ExcludedParticle> takeExcluded() = 0;

  /// The fluid's force on each body of the case, from the last step (empty without bodies).
  virtual std::vector<BodyLoad> bodyLoads() const = 0;
  /// Particles created and removed by the open boundaries so far.
  virtual std::uint64_t openCreated() const = 0;
  virtual std::uint64_t openRemoved() const = 0;

  /// Where the ids of created particles come from: one allocator per run, so that they stay
  /// unique across subdomains. Without one, a subdomain counts on from its own largest id.
  virtual void setIdAllocator(IdAllocator* ids) = 0;

  virtual SnapshotData snapshot(double time, std::int64_t step) const = 0;
  virtual SubdomainState saveState() const = 0;
  virtual void loadState(const SubdomainState& s) = 0;
};

}  // namespace vrsph
