// Exclusion, periodic wrap, the finiteness check, snapshots and checkpoint state of the GPU
// backend. One pass flags every particle (the symplectic corrector itself without open
// boundaries); only two counts come back to the host, and particle data only when a particle
// leaves (rare) or the state is not finite.
#include <algorithm>
#include <cmath>
#include <cub/device/device_scan.cuh>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/FieldConvert.h"
#include "core/InstabilityError.h"
#include "core/SnapshotAssembly.h"
#include "gpu/DeviceCopyBatch.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuExclusion.cuh"
#include "gpu/GpuKernels.cuh"
#include "gpu/GpuSubdomain.h"
#include "physics/Eos.h"

namespace vrsph::gpu {

namespace {

/// The flag pass (GpuExclusion.cuh); only wrapped positions are written back.
__global__ void flagKernel(int n, SimParams p, bool checkFinite, Real3* __restrict__ pos,
                           const Freal3* __restrict__ vel, const freal* __restrict__ rho, FlagOut f) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  Real3 x = pos[i];
  if (flagParticle(i, p, checkFinite, x, vel[i], rho[i], f)) pos[i] = x;
}

}  // namespace

void GpuSubdomain::prepareFlags(int nf) {
  why_.resize(nf);
  keep_.resize(nf);
  dst_.resize(nf);
  counts_.zero();
}

void GpuSubdomain::excludeAndWrap(double tEnd, const char* finiteCheck, bool flagged) {
  const int nf = static_cast<int>(pos_.size());
  if (nf == 0) return;
  int counts[2] = {0, 0};
  if (flagged) {  // the corrector counted, and wrapped; the flags only when there is something to report
    copyDeviceToHost(counts, counts_.data(), sizeof counts);  // the one host round trip of COR
    if (counts[0] == 0 && counts[1] == 0) return;
  }
  // Flags of the wrapped state are those of the state before the wrap, so this pass may follow it.
  prepareFlags(nf);
  flagKernel<<<blocksFor(nf), kBlock>>>(nf, p_, finiteCheck != nullptr, pos_.data(), vel_.data(), rho_.data(),
                                        FlagOut{why_.data(), keep_.data(), counts_.data()});
  VRSPH_CUDA_LAUNCHED(flagKernel);
  copyDeviceToHost(counts, counts_.data(), sizeof counts);
  if (counts[0] > 0) reportNonFinite(finiteCheck);
  const int nOut = counts[1];
  if (nOut == 0) return;
  reportExcluded(nf, tEnd);
  excludedCount_ += nOut;
  compactFluid(nf, nf - nOut);
}

void GpuSubdomain::reportExcluded(int nf, double tEnd) {
  // In array order, as the CPU does.
  static const char* kReason[] = {"", "position", "rhopmin", "rhopmax"};
  const std::vector<int> why = why_.download();
  const std::vector<Real3> pos = pos_.download();
  const std::vector<Freal3> vel = vel_.download();
  const std::vector<freal> rho = rho_.download();
  const std::vector<std::int32_t> mk = mk_.download();
  const std::vector<ParticleId> id = id_.download();
  for (int i = 0; i < nf; ++i) {
    if (!why[i]) continue;
    excluded_.push_back(
        ExcludedParticle{id[i], mk[i], index_, tEnd, kReason[why[i]], pos[i], toReal3(vel[i]), rho[i]});
  }
}

void GpuSubdomain::compactFluid(int nf, int kept) {
  keysReady_ = false;  // the corrector's keys are those of the particles before
  exclusiveSum(keep_.data(), dst_.data(), nf);
  compact(keep_.data(), dst_.data(), nf, kept, pos_, scratch3_);
  compact(keep_.data(), dst_.data(), nf, kept, vel_, scratchV_);
  compact(keep_.data(), dst_.data(), nf, kept, rho_, scratchR_);
  compact(keep_.data(), dst_.data(), nf, kept, mk_, scratchI_);
  compact(keep_.data(), dst_.data(), nf, kept, id_, scratchU_);
  if (!zone_.empty()) compact(keep_.data(), dst_.data(), nf, kept, zone_, scratchZ_);
  if (opt_.integrator == Integrator::Verlet) {
    compact(keep_.data(), dst_.data(), nf, kept, velM1_, scratchV_);
    compact(keep_.data(), dst_.data(), nf, kept, rhoM1_, scratchR_);
  }
}

void GpuSubdomain::exclusiveSum(const int* in, int* out, int n) {
  std::size_t bytes = 0;
  VRSPH_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(nullptr, bytes, in, out, n));
  if (bytes > temp_.size()) temp_.resize(bytes);
  VRSPH_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(temp_.data(), bytes, in, out, n));
}

void GpuSubdomain::reportNonFinite(const char* where) const {
  const std::vector<Real3> pos = pos_.download();
  const std::vector<Freal3> vel = vel_.download();
  const std::vector<freal> rho = rho_.download();
  const std::vector<ParticleId> id = id_.download();
  std::ostringstream s;
  s << "non-finite particle state after the " << where << " in subdomain " << index_ << " (local step "
    << stepCount_ << ", GPU); particles:";
  int shown = 0;
  for (std::size_t i = 0; i < pos.size() && shown < 5; ++i) {
    if (std::isfinite(pos[i].x + pos[i].y + pos[i].z + vel[i].x + vel[i].y + vel[i].z + rho[i])) continue;
    s << " [id " << id[i] << " pos (" << pos[i].x << "," << pos[i].y << "," << pos[i].z << ") vel ("
      << vel[i].x << "," << vel[i].y << "," << vel[i].z << ") rho " << rho[i] << "]";
    ++shown;
  }
  throw InstabilityError(s.str());
}

std::vector<ExcludedParticle> GpuSubdomain::takeExcluded() {
  std::vector<ExcludedParticle> e;
  e.swap(excluded_);
  return e;
}

SnapshotData GpuSubdomain::snapshot(double time, std::int64_t step) const {
  const auto bPos = bPos_.download(), pos = pos_.download();
  const auto bVel = bVel_.download(), vel = vel_.download();
  const auto bRho = bRho_.download(), rho = rho_.download();
  const auto bMk = bMk_.download(), mk = mk_.download();
  const auto bId = bId_.download(), id = id_.download();
  return assembleSnapshot(index_, time, step, p_, {bPos, bVel, bRho, bMk, bId}, {pos, vel, rho, mk, id},
                          zone_.download());
}

SubdomainState GpuSubdomain::saveState() const {
  SubdomainState st;
  st.particles = snapshot(0, 0);
  if (opt_.integrator == Integrator::Verlet) {
    st.velM1 = convertVector<Real3>(velM1_.download());
    st.rhoM1 = convertVector<real>(bRhoM1_.download());
    const std::vector<real> f = convertVector<real>(rhoM1_.download());
    st.rhoM1.insert(st.rhoM1.end(), f.begin(), f.end());
  }
  st.stepCount = stepCount_;
  st.criteria = criteria();
  st.excludedCount = excludedCount_;
  st.zone = zone_.download();
  st.nextId = ids().next();
  st.time = time_;
  st.created = created_;
  st.removed = removed_;
  return st;
}

void GpuSubdomain::loadState(const SubdomainState& st) {
  const SnapshotData& s = st.particles;
  const std::size_t nb = bPos_.size();
  corrected_ = false;  // a checkpoint holds the state between steps
  if (s.size() < nb) throw std::runtime_error("checkpoint: fewer particles than boundary particles");
  for (std::size_t i = 0; i < nb; ++i)
    if (s.type[i] != 0) throw std::runtime_error("checkpoint: boundary particles do not match the case");
  auto split = [nb](const auto& all, auto& bound, auto& fluid) {  // real to the arrays' precision
    using T = typename std::decay_t<decltype(bound)>::value_type;
    bound.upload(convertRange<T>(all, 0, nb));
    fluid.upload(convertRange<T>(all, nb, all.size()));
  };
  split(s.pos, bPos_, pos_);
  split(s.vel, bVel_, vel_);
  bViscVel_.copyFrom(bVel_);
  split(s.rho, bRho_, rho_);
  split(s.mk, bMk_, mk_);
  mkUniform_ = uniformFluidMk(s.mk.begin() + nb, s.mk.end());
  split(s.id, bId_, id_);
  if (opt_.integrator == Integrator::Verlet) {
    velM1_.upload(convertVector<Freal3>(st.velM1));
    split(st.rhoM1, bRhoM1_, rhoM1_);
  }
  stepCount_ = st.stepCount;
  fluidPressFresh_ = keysReady_ = false;
  sortStale_ = true;
  copyHostToDevice(crit_.data(), &st.criteria, sizeof st.criteria);
  critHostFresh_ = false;
  excludedCount_ = st.excludedCount;
  if (st.zone.size() != (zone_.empty() ? 0 : pos_.size()))
    throw std::runtime_error("checkpoint: open-boundary zones do not match the case");
  zone_.upload(st.zone);
  ids().setNext(std::max(ids().next(), st.nextId));
  time_ = st.time;
  created_ = st.created;
  removed_ = st.removed;
  // The boundary cell table depends only on positions, which the checkpoint restores unchanged
  // (and in cell order): rebuild the table, keep the order.
  sortBoundary(false);
}

template <class F>
void GpuSubdomain::forKeptArrays(F&& f) {
  Kept& k = kept_;
  f(k.pos, pos_);
  f(k.vel, vel_);
  f(k.rho, rho_);
  f(k.mk, mk_);
  f(k.id, id_);
  f(k.zone, zone_);
  f(k.bVel, bVel_);
  f(k.bRho, bRho_);
  if (opt_.integrator == Integrator::Verlet) {
    f(k.velM1, velM1_);
    f(k.rhoM1, rhoM1_);
    f(k.bRhoM1, bRhoM1_);
  }
  f(k.crit, crit_);
  f(k.vresCounts, vresCounts_);  // the fills' counts (zero between VRs: the copy keeps it exact)
}

void GpuSubdomain::keepState() {
  Kept& k = kept_;
  // One launch for all the arrays (a launch each was 27 per global step).
  forKeptArrays([&](auto& kept, const auto& live) { copies_.add(kept, live); });
  copies_.run();
  k.stepCount = stepCount_;
  k.excludedCount = excludedCount_;
  k.created = created_;
  k.removed = removed_;
  k.time = time_;
  k.mkUniform = mkUniform_;
}

void GpuSubdomain::restoreKeptState() {
  const Kept& k = kept_;
  forKeptArrays([&](const auto& kept, auto& live) { copies_.add(live, kept); });
  copies_.add(bViscVel_, k.bVel);  // as loadState: rewritten by the next boundary pass
  copies_.run();
  critHostFresh_ = false;
  fillsQueued_ = fillMarking_ = false;  // (a VR takes its fills' events before it ends)
  stepCount_ = k.stepCount;
  excludedCount_ = k.excludedCount;
  created_ = k.created;
  removed_ = k.removed;
  time_ = k.time;
  mkUniform_ = k.mkUniform;
  corrected_ = false;
  fluidPressFresh_ = keysReady_ = false;
  sortStale_ = true;
}

}  // namespace vrsph::gpu
