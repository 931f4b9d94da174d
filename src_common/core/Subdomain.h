// What the driver and the coupler see of a backend's particle system: one subdomain with its own
// particles, dp, h, mass, cell grid and time step, advanced through the phase hooks.
#pragma once
#include <cstdint>
#include <vector>

#include "core/BodyLoad.h"
#include "core/CouplingSource.h"
#include "core/ExcludedParticle.h"
#include "core/IdAllocator.h"
#include "core/Phase.h"
#include "core/SubdomainState.h"
#include "physics/PointInterpolation.h"
#include "physics/SimParams.h"
#include "physics/TimeStep.h"
#include "physics/VresZone.h"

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
  /// This global step's stable step of the subdomain (or DtFixed), set by the driver before its
  /// first phase. A term written per step rather than per unit time (the PST shifting of
  /// delta+-SPH) scales by the step's share of it, so that its rate does not depend on how many
  /// steps the subdomain takes: a coarse level stepping at the finest level's dt (uniform
  /// stepping) or at its own (local time stepping) shifts alike.
  virtual void setReferenceStep(real dt) { refStep_ = dt; }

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

  // Variable-resolution coupling surface (src_mr/VresCoupler): what a coupler reads of a partner
  // and writes into its own buffers. Positions are never written, so a source stays current
  // until its subdomain steps or gains particles.
  /// The fluid as a partner reads it, with a cell grid current for the present positions (the
  /// backend re-sorts when its particles moved or changed since the last sort).
  virtual CouplingSource couplingSource() = 0;
  /// Registers a fixed set of points (an interface's points) to sample at every VR; returns its
  /// handle for sampleFluid. A device backend keeps them there.
  virtual int addSamplePoints(const std::vector<Real3>& points) = 0;
  /// Samples the fluid (role 0 donors) at the points of set `set` as it is now; sampleFluid(set)
  /// returns them. A coupler requests every set a VR needs before it changes any subdomain, so
  /// that a device backend queues the samplings and their copies back and waits once for all.
  virtual void requestSamples(int set) = 0;
  /// The samples of the last requestSamples(set) not yet taken, else of the fluid as it is now, one
  /// per point in the points' order; valid until the next request or sampling of that set.
  virtual const InterfaceSample* sampleFluid(int set) = 0;
  /// Appends buffer particles of interface iface at the given points (values from the next fill).
  virtual void addBufferParticles(const std::vector<Real3>& points, int iface) = 0;
  /// Sets velocity and density of the buffer particles of interface iface by corrected
  /// interpolation of partner's fluid at their positions; those whose Shepard sum is below 0.05
  /// go at the next takeInterfaceEvents(), so that every fill of a VR reads its partners as the VR
  /// found them (and a device backend waits once for all of them). mode.midStep: this subdomain is between
  /// its predictor and corrector; the stored start of the step takes the values too and nothing is removed
  /// (physics/VresZone.h, vresRefillMidStep). mode.weight < 1: the values move that share of the way to the
  /// sample's (the partner is ahead in time: VResMidStepRefill).
  struct FillMode {
    bool midStep = false;
    real weight = 1;
  };
  virtual void fillBuffer(const CouplingSource& partner, int iface, FillMode mode) = 0;
  /// Per interface since the last take: the step ends' conversions and removals (the fills'
  /// removals among them), the buffer and margin particles the fills sampled, and those whose
  /// sample came out below the order asked (vresBufferOrder: an ill-conditioned correction matrix
  /// falls back to Shepard's zeroth order, an empty support to none).
  struct InterfaceEvents {
    std::uint64_t toBuffer = 0, toFluid = 0, removed = 0, sampled = 0, lowered = 0;
  };
  /// Removes what the fills since the last take marked, then returns and resets the events.
  virtual std::vector<InterfaceEvents> takeInterfaceEvents() = 0;
  /// Called once after a VR phase wrote buffers or added particles: drops whatever the backend
  /// cached from the state before (sort order, pressures).
  virtual void couplingWritten() = 0;

  virtual SnapshotData snapshot(double time, std::int64_t step) const = 0;
  virtual SubdomainState saveState() const = 0;
  virtual void loadState(const SubdomainState& s) = 0;
  /// Local time stepping keeps the state at a global step's start so that the step can start
  /// again (src_lts/Driver, the guard): by default a saveState() copy in host memory; a backend
  /// may keep it where its data lives.
  virtual void keepState() { kept_ = saveState(); }
  virtual void restoreKeptState() { loadState(kept_); }
  /// Waits until the work its phases queued has ended. A CPU phase ends when it returns; a GPU
  /// phase returns once its kernels are launched, so a phase clock that must book each
  /// subdomain's own time (Driver::setSynchronousTiming) calls this before reading the clock.
  virtual void finish() {}

 protected:
  /// dt's share of the reference step: 1 (exactly) when they are equal or no reference was set.
  real stepShare(real dt) const { return refStep_ > 0 && dt != refStep_ ? dt / refStep_ : real(1); }

 private:
  real refStep_ = 0;
  SubdomainState kept_;
};

}  // namespace vrsph
