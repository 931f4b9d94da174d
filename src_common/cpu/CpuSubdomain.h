// The CPU (OpenMP) backend of one subdomain. Loops over particles call the shared host-device
// physics; each particle gathers from its neighbours, so the force loop needs no atomics.
#pragma once
#include <cstdint>
#include <vector>

#include "case/ParticleSet.h"
#include "core/SolverOptions.h"
#include "core/Subdomain.h"
#include "cpu/CellSort.h"
#include "physics/ParticleInteraction.h"

namespace vrsph {

class CpuSubdomain : public Subdomain {
 public:
  CpuSubdomain(int index, const SimParams& params, const SolverOptions& options,
               const ParticleSet& particles);

  int index() const override { return index_; }
  const SimParams& params() const override { return p_; }
  int stages() const override { return opt_.integrator == Integrator::Symplectic ? 2 : 1; }

  void interact(Phase phase) override;
  void predict(real dt) override;
  void correct(real dt, double tEnd) override;

  StabilityCriteria criteria() const override { return crit_; }
  void resetCriteria() override { crit_ = StabilityCriteria{}; }

  std::size_t particleCount() const override { return bPos_.size() + pos_.size(); }
  std::size_t fluidCount() const override { return pos_.size(); }
  std::uint64_t takePairCount() override;
  std::vector<ExcludedParticle> takeExcluded() override;
  std::vector<BodyLoad> bodyLoads() const override { return loads_; }
  std::uint64_t openCreated() const override { return created_; }
  std::uint64_t openRemoved() const override { return removed_; }

  void setIdAllocator(IdAllocator* ids) override { ids_ = ids; }

  CouplingSource couplingSource() override;
  int addSamplePoints(const std::vector<Real3>& points) override;
  void requestSamples(int set) override;
  const InterfaceSample* sampleFluid(int set) override;
  void addBufferParticles(const std::vector<Real3>& points, int iface) override;
  void fillBuffer(const CouplingSource& partner, int iface, FillMode mode) override;
  std::vector<InterfaceEvents> takeInterfaceEvents() override;
  /// Nothing to invalidate: the pressure is computed at every interaction and sortStale_ follows
  /// the positions and the particle set, which the coupling's writes mark themselves.
  void couplingWritten() override {}

  SnapshotData snapshot(double time, std::int64_t step) const override;
  SubdomainState saveState() const override;
  void loadState(const SubdomainState& s) override;

  /// Count neighbour pairs at each interaction (a separate pass; for benchmarks).
  void setPairCounting(bool on) { countPairs_ = on; }
  /// Force every optional inner-loop feature on (benchmark of what the skipping saves).
  void forceAllFeatures();

 private:
  template <class F>
  void interactWith();
  void selectInteraction();
  void sortFluid();
  void computePressure();
  void countPairs(const InteractionView& v);
  void excludeAndWrap(double tEnd);
  void boundaryPass(const InteractionView& v);
  template <class F>
  void sumBodyLoads(const InteractionView& v);
  void updateBuffers();
  void applyZoneTransitions(double tEnd);
  void assignVresRoles();
  void applyVresTransitions();
  void sortIfStale();
  void compactFluid(const std::vector<char>& out);
  void checkFinite(const char* where) const;
  InteractionView view() const;

  int index_;
  SimParams p_;
  SolverOptions opt_;
  GridView grid_;  // geometry only; particle pointers are set per interaction
  void (CpuSubdomain::*interactFn_)() = nullptr;

  // Boundary particles: fixed, sorted by cell once.
  std::vector<Real3> bPos_;
  std::vector<Freal3> bVel_, bViscVel_;
  std::vector<freal> bRho_, bRho0_, bPress_, bDrho_, bRhoM1_;
  std::vector<std::int32_t> bMk_;
  std::vector<ParticleId> bId_;
  std::vector<int> bCellStart_;
  std::vector<Real3> bGhost_;              // mDBC: offset to the ghost node
  std::vector<std::vector<int>> bodyIdx_;  // boundary particles of each body (cell order)
  std::vector<BodyLoad> loads_;

  // Fluid particles, re-sorted by cell at every IP.
  std::vector<Real3> pos_, pos0_;
  std::vector<Freal3> vel_, vel0_, ace_, velM1_;
  std::vector<freal> rho_, rho0_, press_, drho_, viscDt_, rhoM1_;
  std::vector<Freal3> gradC_;  // shifting only
  std::vector<freal> divR_;    // shifting only
  std::vector<std::int32_t> mk_;
  std::vector<ParticleId> id_;
  // Role of each fluid-array particle (physics/BufferRole.h): open-boundary and variable-resolution
  // buffers; empty without either.
  std::vector<std::uint8_t> zone_;
  std::vector<InterfaceEvents> ifaceEvents_;           // per interface, since the last take
  std::vector<std::vector<Real3>> samplePoints_;       // addSamplePoints' sets
  std::vector<std::vector<InterfaceSample>> samples_;  // per set: its last samples
  std::vector<char> requested_;                        // per set: requested, not yet taken
  std::vector<char> fillOut_;  // the fills' removals since the last takeInterfaceEvents (empty: none marked)
  int fillOutCount_ = 0;       // how many of them
  std::int32_t vresMk_ = 0;    // mk given to particles created at interfaces
  bool sortStale_ = true;      // positions or particles changed since the last sort
  std::vector<OpenZone> zones_;
  CellSort sort_;
  std::vector<Real3> scratchP_;
  std::vector<Freal3> scratch3_;
  std::vector<freal> scratchR_;
  std::vector<std::int32_t> scratchI_;
  std::vector<ParticleId> scratchU_;

  std::vector<std::uint8_t> scratchZ_;

  StabilityCriteria crit_;
  Phase phase_ = Phase::IP;
  IdAllocator ownIds_;  // used until setIdAllocator
  IdAllocator* ids_ = nullptr;
  IdAllocator& ids() { return ids_ ? *ids_ : ownIds_; }
  const IdAllocator& ids() const { return ids_ ? *ids_ : ownIds_; }
  double time_ = 0;  // end of the last step
  std::uint64_t created_ = 0, removed_ = 0;
  std::int64_t stepCount_ = 0;
  bool countPairs_ = false;
  std::uint64_t pairs_ = 0;
  std::uint64_t excludedCount_ = 0;
  std::vector<ExcludedParticle> excluded_;
};

}  // namespace vrsph
