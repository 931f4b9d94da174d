// The CUDA backend of one subdomain, the GPU twin of cpu/CpuSubdomain: the same phases calling
// the same host-device physics, one thread per particle. Particle data stays on the device between
// steps; within a step only a few scalars cross to the host (the exclusion count at COR, with the
// stability maxima and the body loads queued ahead of it so that they need no round trip of their
// own, and the open-boundary event counts). snapshot/saveState/loadState copy
// to and from the host, so writers and checkpoints are those of the CPU backend.
// Plain C++ header (no CUDA types): the app includes it without nvcc.
#pragma once
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "case/ParticleSet.h"
#include "core/SolverOptions.h"
#include "core/Subdomain.h"
#include "gpu/DeviceArray.h"
#include "gpu/DeviceCopyBatch.h"
#include "gpu/DeviceEvent.h"
#include "gpu/GpuCellSort.h"
#include "gpu/GpuInteraction.h"
#include "gpu/PinnedVector.h"

namespace vrsph::gpu {

/// Open-boundary zones the kernels take by value.
constexpr std::size_t kMaxZones = 8;

class GpuSubdomain : public Subdomain {
 public:
  /// Throws std::runtime_error when no usable CUDA device is found or the feature combination
  /// is not compiled in.
  GpuSubdomain(int index, const SimParams& params, const SolverOptions& options,
               const ParticleSet& particles);

  int index() const override { return index_; }
  const SimParams& params() const override { return p_; }
  int stages() const override { return opt_.integrator == Integrator::Symplectic ? 2 : 1; }

  void interact(Phase phase) override;
  void predict(real dt) override;
  void correct(real dt, double tEnd) override;

  StabilityCriteria criteria() const override;
  void resetCriteria() override;

  std::size_t particleCount() const override { return bPos_.size() + pos_.size(); }
  std::size_t fluidCount() const override { return pos_.size(); }
  std::uint64_t takePairCount() override;
  std::vector<ExcludedParticle> takeExcluded() override;
  std::vector<BodyLoad> bodyLoads() const override { return loads_; }
  std::uint64_t openCreated() const override { return created_; }
  std::uint64_t openRemoved() const override { return removed_; }

  void setIdAllocator(IdAllocator* ids) override { ids_ = ids; }

  // Variable resolution (gpu/GpuVres.cu): the partner's view holds device pointers, so the
  // coupler's interpolations run in kernels on the device arrays; only interface points and
  // per-interface counts cross to the host.
  CouplingSource couplingSource() override;
  int addSamplePoints(const std::vector<Real3>& points) override;
  void requestSamples(int set) override;
  const InterfaceSample* sampleFluid(int set) override;
  void addBufferParticles(const std::vector<Real3>& points, int iface) override;
  void fillBuffer(const CouplingSource& partner, int iface, FillMode mode) override;
  std::vector<InterfaceEvents> takeInterfaceEvents() override;
  void couplingWritten() override;

  SnapshotData snapshot(double time, std::int64_t step) const override;
  SubdomainState saveState() const override;
  void loadState(const SubdomainState& s) override;
  /// The LTS guard's copy of the state at a global step's start, kept on the device (copies
  /// between device arrays; the host copy of Subdomain's default would cross PCIe twice per step).
  void keepState() override;
  void restoreKeptState() override;
  void finish() override;

  /// Count neighbour pairs at each interaction (a separate pass; for benchmarks).
  void setPairCounting(bool on) { countPairs_ = on; }
  /// Whether the IC fluid pass runs the symplectic corrector itself (FusedCorrector), where the
  /// case allows it (symplectic, no shifting, no open boundaries). Off: the separate corrector
  /// pass at COR, with the same results (bit-identical: FusedCorrectorEqualsTheSeparatePass). On by
  /// default: 1.7% faster per step at 1e7 TG2D on an H200 (docs/results/gpu-throughput.md).
  void setFusedCorrector(bool on) { fuseWanted_ = on; }
  bool fusedCorrector() const {
    return fuseWanted_ && opt_.integrator == Integrator::Symplectic && !opt_.shifting && opt_.zones.empty() &&
           opt_.interfaces.empty();
  }

 private:
  void sortFluid();
  void computePressure();  // the fluid's unless fluidPressFresh_, the walls'; clears the flag
  // Flags every fluid particle (exclusion, wrap, finiteness) unless flagged (done by the corrector
  // after prepareFlags), then reports and removes the excluded ones.
  void excludeAndWrap(double tEnd, const char* finiteCheck, bool flagged = false);
  void prepareFlags(int nf);  // sizes why_/keep_/dst_, zeroes counts_
  [[noreturn]] void reportNonFinite(const char* where) const;
  void sortBoundary(bool applyOrder);
  void buildBodyIndex();
  void sumBodyLoads();                      // queues the sums' copy to bodySumsHost_
  void takeBodyLoads(double time);          // loads_ from that copy, once it has completed
  void correctState(real dt, double tEnd);  // correct() less the read-backs it gathers
  void updateBuffers();
  void applyZoneTransitions(double tEnd);
  void assignVresRoles(const std::vector<Real3>& pos, std::vector<std::uint8_t>& zone);
  // The interfaces' step-end rule and the exclusion flags in one pass with one read-back: the
  // CPU's two (transitions, then excludeAndWrap), whose compactions one compaction replaces.
  void applyVresTransitionsAndExclude(double tEnd, const char* finiteCheck);
  void reportExcluded(int nf, double tEnd);  // the flagged particles (why_) into excluded_
  void sortIfStale();
  void compactFluid(int nf, int kept);  // keeps the fluid particles with keep_[i] != 0, in order
  void appendBorn();                    // appends the particles staged in born*_ to the fluid arrays
  void exclusiveSum(const int* in, int* out, int n);  // CUB, in temp_
  InteractionView view() const;

  int index_;
  SimParams p_;
  SolverOptions opt_;
  GridView grid_;  // geometry only; device pointers are set per interaction
  InteractionLauncher launch_ = nullptr;

  // Boundary particles: fixed, sorted by cell once.
  DeviceArray<Real3> bPos_;
  DeviceArray<Freal3> bVel_, bViscVel_;
  DeviceArray<freal> bRho_, bRho0_, bPress_, bDrho_, bRhoM1_;
  DeviceArray<std::int32_t> bMk_;
  DeviceArray<ParticleId> bId_;
  DeviceArray<int> bCellStart_;
  DeviceArray<Real3> bGhost_;  // mDBC: offset to the ghost node
  // Body loads: the boundary particles of every body (cell order, ascending within a body),
  // concatenated; each entry's moment centre; the per-entry terms and the per-body sums.
  std::vector<int> bodyStart_;  // body k holds entries [bodyStart_[k], bodyStart_[k + 1])
  DeviceArray<int> bodyIdx_;
  DeviceArray<Real3> bodyCenter_;
  DeviceArray<BodyTerm> bodyTerms_, bodySums_;

  // Fluid particles, re-sorted by cell at every IP. Symplectic: PRE writes the prediction into
  // pos0_/vel0_/rho0_ and swaps them with pos_/vel_/rho_, so from PRE to COR they hold x^n (the
  // walls' bRho0_ likewise); no pointer to either outlives a phase.
  DeviceArray<Real3> pos_, pos0_;
  DeviceArray<Freal3> vel_, vel0_, ace_, velM1_;
  DeviceArray<freal> rho_, rho0_, press_, drho_, viscDt_, rhoM1_;
  DeviceArray<Freal3> gradC_;  // shifting only
  DeviceArray<freal> divR_;    // shifting only
  DeviceArray<std::int32_t> mk_;
  DeviceArray<ParticleId> id_;
  DeviceArray<std::uint8_t> zone_;  // open boundaries: 0 fluid, k buffer of zone k (empty without)
  std::vector<OpenZone> zones_;
  GpuCellSort sort_;
  DeviceArray<Real3> scratch3_;
  DeviceArray<Freal3> scratchV_;
  DeviceArray<freal> scratchR_;
  DeviceArray<std::int32_t> scratchI_;
  DeviceArray<ParticleId> scratchU_;
  DeviceArray<std::uint8_t> scratchZ_;
  // Zone transitions: the zone each particle's crossing leaves a new buffer particle of, the
  // spawn flags and their exclusive sum (the new particle's rank), the counts {removed, spawned},
  // and the new particles before they are appended.
  DeviceArray<std::uint8_t> spawnZone_;
  DeviceArray<int> spawn_, rank_;
  DeviceArray<Real3> bornPos_;
  DeviceArray<Freal3> bornVel_;
  DeviceArray<freal> bornRho_;
  DeviceArray<std::int32_t> bornMk_;
  DeviceArray<ParticleId> bornId_;
  DeviceArray<std::uint8_t> bornZone_;
  // Variable resolution: per-interface transition counts {toBuffer, toFluid, removed} and the
  // removal count of a refill, read back once per call, and the fills' counts since the last step
  // end (gpu/GpuVres.cu says the layout); the points a coupler samples.
  DeviceArray<int> vresCounts_;
  DeviceArray<int> fillList_;                     // fillBuffer: the margin's particles when its order differs
  std::vector<DeviceArray<Real3>> samplePoints_;  // addSamplePoints' sets, uploaded once
  DeviceArray<InterfaceSample> samples_;          // the latest request's (the copies follow in stream order)
  // Per set: its last samples, copied back behind samplesCopied_, and whether they are not yet taken.
  std::vector<std::unique_ptr<PinnedVector<InterfaceSample>>> hostSamples_;
  std::vector<char> requested_;
  DeviceEvent samplesCopied_;  // after the latest request's copy
  // The fills' counts since the last takeInterfaceEvents, copied back behind each fill; whether a
  // fill ran since (fillsQueued_) and a step-end fill has marked keep_ (fillMarking_).
  PinnedVector<int> fillCounts_;
  DeviceEvent fillCountsCopied_;
  bool fillsQueued_ = false, fillMarking_ = false;
  std::vector<InterfaceEvents> ifaceEvents_;  // per interface, since the last take
  std::int32_t vresMk_ = 0;                   // mk given to particles created at interfaces
  bool sortStale_ = true;                     // positions or particles changed since the last sort

  // Stability maxima since the last reset: the fluid pass's blocks fold theirs in atomically.
  DeviceArray<StabilityCriteria> crit_;
  // Their copy queued by the corrector ahead of its own read-back (the LTS guard asks after every
  // local step, the driver for the next step: no round trip of their own); fresh until an
  // interaction, a reset or a restore changes crit_.
  PinnedVector<StabilityCriteria> critHost_;
  DeviceEvent critCopied_;
  bool critHostFresh_ = false;
  // Exclusion: per-particle reason, keep flags and their exclusive sum, and the counts
  // {non-finite, excluded} read back at COR.
  DeviceArray<int> why_, keep_, dst_, counts_;
  DeviceArray<unsigned long long> pairCounter_;
  DeviceArray<unsigned char> temp_;  // CUB temporary storage

  std::vector<BodyLoad> loads_;
  PinnedVector<BodyTerm> bodySumsHost_;  // the force phase's sums, read at COR (takeBodyLoads)
  DeviceEvent bodySumsCopied_;
  bool loadsPending_ = false;
  DeviceCopyBatch copies_;  // keepState's and restoreKeptState's
  template <class F>
  void forKeptArrays(F&& f);  // f(kept_'s array, the live one) for each array the guard keeps
  Phase phase_ = Phase::IP;
  IdAllocator ownIds_;  // used until setIdAllocator
  IdAllocator* ids_ = nullptr;
  IdAllocator& ids() { return ids_ ? *ids_ : ownIds_; }
  const IdAllocator& ids() const { return ids_ ? *ids_ : ownIds_; }
  double time_ = 0;  // end of the last step (open boundaries)
  std::uint64_t created_ = 0, removed_ = 0;
  std::int64_t stepCount_ = 0;
  bool countPairs_ = false, pairsCounted_ = false;
  bool fuseWanted_ = true;
  // The IC pass of this step already corrected the fluid into pos0_/vel0_/rho0_, with the dt of
  // the predictor (dtStep_); COR swaps them in.
  bool corrected_ = false;
  real dtStep_ = 0;
  // press_ already holds the pressure of rho_ (written by the IP gather or the predictor);
  // sort_'s keys already hold the cells of pos_ (written by the corrector; cleared when the
  // fluid set changes after it).
  bool fluidPressFresh_ = false, keysReady_ = false;
  // Every fluid particle has the same mk and none is created (no open boundaries): the sort
  // leaves mk_ as it is.
  bool mkUniform_ = false;
  template <class It>
  bool uniformFluidMk(It from, It to) const {
    return zones_.empty() && opt_.zones.empty() && std::adjacent_find(from, to, std::not_equal_to<>()) == to;
  }
  std::uint64_t excludedCount_ = 0;
  std::vector<ExcludedParticle> excluded_;

  // keepState's copy: what loadState restores, less the fixed boundary positions and ids.
  struct Kept {
    DeviceArray<Real3> pos;
    DeviceArray<Freal3> vel, velM1, bVel;
    DeviceArray<freal> rho, rhoM1, bRho, bRhoM1;
    DeviceArray<std::int32_t> mk;
    DeviceArray<ParticleId> id;
    DeviceArray<std::uint8_t> zone;
    DeviceArray<StabilityCriteria> crit;
    DeviceArray<int> vresCounts;
    std::int64_t stepCount = 0;
    std::uint64_t excludedCount = 0, created = 0, removed = 0;
    double time = 0;
    bool mkUniform = false;
  } kept_;
};

}  // namespace vrsph::gpu
