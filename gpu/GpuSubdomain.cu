// Construction, the per-step sort and the integrator phases (PRE, COR) of the GPU backend. The
// per-particle updates call physics/Integrator.h, as the CPU backend does.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/FieldConvert.h"
#include "core/GridGeometry.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuDevice.h"
#include "gpu/GpuExclusion.cuh"
#include "gpu/GpuKernels.cuh"
#include "gpu/GpuSubdomain.h"
#include "physics/Integrator.h"
#include "physics/VresZone.h"

namespace vrsph::gpu {

namespace {

template <class T>
std::vector<T> slice(const std::vector<T>& a, std::size_t from, std::size_t to) {
  return std::vector<T>(a.begin() + from, a.begin() + to);
}

/// The predicted state goes to posP/velP/rhoP (the x^n buffers of the last step), which the caller
/// then swaps in: x^n stays where it was read, no copy of the old state.
__global__ void predictSymplecticKernel(int n, real dt, const Real3* __restrict__ pos,
                                        const Freal3* __restrict__ vel, const freal* __restrict__ rho,
                                        Real3* __restrict__ posP, Freal3* __restrict__ velP,
                                        freal* __restrict__ rhoP, const Freal3* __restrict__ ace,
                                        const freal* __restrict__ drho, PressureOut press) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  Real3 x;
  Freal3 u;
  freal r;
  symplecticPredict(dt, pos[i], vel[i], rho[i], ace[i], drho[i], x, u, r);
  posP[i] = x;
  velP[i] = u;
  rhoP[i] = r;
  press.write(i, r);  // the pressure IC needs, without reading rhoP again
}

/// The fluid state reordered by perm in one pass (perm read once); the pressure of the reordered
/// density too when press is set (without open boundaries: their buffers change rho after this).
struct FluidGather {
  const int* perm;
  const Real3* pos;
  const Freal3* vel;
  const freal* rho;
  const std::int32_t* mk;  // null when every fluid particle has the same mk (nothing to reorder)
  const ParticleId* id;
  const std::uint8_t* zone;  // null without open boundaries
  Real3* posOut;
  Freal3* velOut;
  freal* rhoOut;
  std::int32_t* mkOut;
  ParticleId* idOut;
  std::uint8_t* zoneOut;
  PressureOut press;
};

__global__ void gatherFluidKernel(int n, FluidGather g) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const int j = g.perm[i];
  g.posOut[i] = g.pos[j];
  g.velOut[i] = g.vel[j];
  const freal r = g.rho[j];
  g.rhoOut[i] = r;
  if (g.mk) g.mkOut[i] = g.mk[j];
  g.idOut[i] = g.id[j];
  if (g.zone) g.zoneOut[i] = g.zone[j];
  g.press.write(i, r);
}

/// As predictSymplecticKernel: the prediction goes to rhoP, swapped in by the caller.
__global__ void predictBoundSymplecticKernel(int n, real dt, real rhoMin, const freal* __restrict__ rho,
                                             freal* __restrict__ rhoP, const freal* __restrict__ drho) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) rhoP[i] = wallDensityPredict(dt, rho[i], drho[i], rhoMin);
}

__global__ void verletKernel(int n, real dt, bool euler, Real3* __restrict__ pos, Freal3* __restrict__ vel,
                             freal* __restrict__ rho, Freal3* __restrict__ velM1, freal* __restrict__ rhoM1,
                             const Freal3* __restrict__ ace, const freal* __restrict__ drho) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) verletUpdate(dt, euler, ace[i], drho[i], pos[i], vel[i], rho[i], velM1[i], rhoM1[i]);
}

__global__ void verletBoundKernel(int n, real dt, bool euler, real rhoMin, freal* __restrict__ rho,
                                  freal* __restrict__ rhoM1, const freal* __restrict__ drho) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) wallDensityVerlet(dt, euler, drho[i], rhoMin, rho[i], rhoM1[i]);
}

/// crit is the device's running maximum (velMax scales the PST shifting coefficient).
/// With f.counts set, the new state is flagged and wrapped here (the CPU's checks at the end of
/// the step), so excludeAndWrap need not read it again; with cell set, the cell of the wrapped
/// position goes there too, so the next sort need not read the positions.
/// What the corrector needs of the interfaces: the roles and the boxes (vresShift); zone null
/// without interfaces.
struct VresShiftArgs {
  const std::uint8_t* zone = nullptr;
  KernelTable<VresBox, kMaxVresInterfaces> boxes;
};

template <bool kShift>
__global__ void correctKernel(int n, real dt, real stepShare, SimParams p, VresShiftArgs vres,
                              const StabilityCriteria* __restrict__ crit, Real3* __restrict__ pos,
                              Freal3* __restrict__ vel, freal* __restrict__ rho,
                              const Real3* __restrict__ pos0, const Freal3* __restrict__ vel0,
                              const freal* __restrict__ rho0, const Freal3* __restrict__ ace,
                              const freal* __restrict__ drho, const Freal3* __restrict__ gradC,
                              const freal* __restrict__ divR, FlagOut f, GridView grid,
                              int* __restrict__ cell) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  Freal3 d;
  if constexpr (kShift) {
    const freal D =
        shiftingCoefficient(p.shiftModel, p.shiftA, p.h, dt, stepShare, vel[i], p.cfl, crit->velMax, p.c0);
    d = shiftingDisplacement(D, p.shiftCap, p.shiftTFS, gradC[i], divR[i]);
    if (vres.zone) d = vresShift(vres.boxes.item, vres.zone[i], pos0[i], p.dim, d);
  }
  Real3 x;
  Freal3 u;
  freal r = rho[i];
  correctFluidParticle(i, dt, p, grid, pos0[i], vel0[i], rho0[i], ace[i], drho[i], d, f, cell, x, u, r);
  pos[i] = x;
  vel[i] = u;
  rho[i] = r;
}

__global__ void correctBoundKernel(int n, real dt, real rhoMin, freal* __restrict__ rho,
                                   const freal* __restrict__ rho0, const freal* __restrict__ drho) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) rho[i] = wallDensityCorrect(dt, rho0[i], rho[i], drho[i], rhoMin);
}

}  // namespace

GpuSubdomain::GpuSubdomain(int index, const SimParams& params, const SolverOptions& options,
                           const ParticleSet& particles)
    : index_(index), p_(withReciprocals(params)), opt_(options), grid_(makeGridGeometry(params)) {
  const DeviceInfo dev = queryDevice();
  if (!dev.usable) throw std::runtime_error("GPU backend: no usable CUDA device: " + dev.reason);
  VRSPH_CUDA_CHECK(cudaSetDevice(0));
  if (opt_.zones.size() > kMaxZones)
    throw std::runtime_error("GPU backend: at most " + std::to_string(kMaxZones) + " open-boundary zones");
  launch_ = selectInteraction(opt_);  // throws before any allocation if the combination is missing
  const std::size_t nb = particles.nBound;
  const std::size_t n = particles.size();
  bPos_.upload(slice(particles.pos, 0, nb));
  bVel_.resize(nb);
  bVel_.zero();
  bViscVel_.resize(nb);
  bViscVel_.zero();
  bRho_.upload(convertRange<freal>(particles.rho, 0, nb));  // the fields in their precision
  bMk_.upload(slice(particles.mk, 0, nb));
  bId_.upload(slice(particles.id, 0, nb));
  pos_.upload(slice(particles.pos, nb, n));
  vel_.upload(convertRange<Freal3>(particles.vel, nb, n));
  rho_.upload(convertRange<freal>(particles.rho, nb, n));
  mk_.upload(slice(particles.mk, nb, n));
  id_.upload(slice(particles.id, nb, n));
  p_.shiftBoundFactor = opt_.shiftWithBound ? 1 : 0;
  if (opt_.interfaces.size() > static_cast<std::size_t>(kMaxVresInterfaces))
    throw std::runtime_error("GPU backend: at most " + std::to_string(kMaxVresInterfaces) + " interfaces");
  if (opt_.mdbcSlip > 0) {
    if (particles.ghost.size() != nb)
      throw std::invalid_argument("mDBC needs a ghost offset per boundary particle");
    bGhost_.upload(particles.ghost);
  }

  sortBoundary(true);  // boundary particles do not move: sorted by cell once
  buildBodyIndex();
  for (const OpenZoneSpec& z : opt_.zones) zones_.push_back(z.zone);
  if (!zones_.empty() || !opt_.interfaces.empty()) {
    std::vector<std::uint8_t> zone(n - nb, 0);
    for (std::size_t i = 0; i < zone.size(); ++i)
      for (std::size_t k = 0; k < opt_.zones.size(); ++k)
        if (particles.mk[nb + i] == opt_.zones[k].mk) zone[i] = static_cast<std::uint8_t>(k + 1);
    if (!opt_.interfaces.empty()) assignVresRoles(slice(particles.pos, nb, n), zone);
    if (n > nb) vresMk_ = particles.mk[nb];
    zone_.upload(zone);
  }
  ParticleId next = 0;
  for (ParticleId id : particles.id) next = std::max(next, id + 1);
  ownIds_.setNext(next);
  mkUniform_ = uniformFluidMk(particles.mk.begin() + nb, particles.mk.end());
  bPress_.resize(nb);
  bDrho_.resize(nb);
  bDrho_.zero();
  bRho0_.resize(nb);
  if (opt_.integrator == Integrator::Verlet) {
    velM1_.copyFrom(vel_);
    rhoM1_.copyFrom(rho_);
    bRhoM1_.copyFrom(bRho_);
  }
  crit_.resize(1);
  crit_.zero();
  counts_.resize(2);
  pairCounter_.resize(1);
  pairCounter_.zero();
}

void GpuSubdomain::sortBoundary(bool applyOrder) {
  const int nb = static_cast<int>(bPos_.size());
  GpuCellSort bsort;
  bsort.build(grid_, bPos_.data(), nb);
  if (applyOrder) {
    gather(bsort.permutation(), nb, bPos_, scratch3_);
    gather(bsort.permutation(), nb, bRho_, scratchR_);
    gather(bsort.permutation(), nb, bMk_, scratchI_);
    gather(bsort.permutation(), nb, bId_, scratchU_);
    if (!bGhost_.empty()) gather(bsort.permutation(), nb, bGhost_, scratch3_);
  }
  bCellStart_ = bsort.takeCellStart();
}

void GpuSubdomain::buildBodyIndex() {
  if (opt_.bodies.empty()) return;
  const std::vector<std::int32_t> mk = bMk_.download();  // cell order, as the CPU's lists
  std::vector<int> idx;
  std::vector<Real3> center;
  bodyStart_.assign(1, 0);
  for (const BodySpec& b : opt_.bodies) {
    for (std::size_t i = 0; i < mk.size(); ++i)
      if (mk[i] == b.mk) idx.push_back(static_cast<int>(i)), center.push_back(b.center);
    bodyStart_.push_back(static_cast<int>(idx.size()));
  }
  bodyIdx_.upload(idx);
  bodyCenter_.upload(center);
  bodyTerms_.resize(idx.size());
  bodySums_.resize(opt_.bodies.size());
  bodySums_.zero();
}

void GpuSubdomain::sortFluid() {
  const int n = static_cast<int>(pos_.size());
  if (keysReady_)
    sort_.buildFromKeys(grid_, n);
  else
    sort_.build(grid_, pos_.data(), n);
  keysReady_ = false;
  sortStale_ = false;
  const int* perm = sort_.permutation();
  press_.resize(n);
  scratch3_.resize(n);
  scratchV_.resize(n);
  scratchR_.resize(n);
  scratchI_.resize(mkUniform_ ? 0 : n);
  scratchU_.resize(n);
  scratchZ_.resize(zone_.size());
  if (n > 0) {
    const bool zones = !zone_.empty();
    const FluidGather g{perm,
                        pos_.data(),
                        vel_.data(),
                        rho_.data(),
                        mkUniform_ ? nullptr : mk_.data(),
                        id_.data(),
                        zones ? zone_.data() : nullptr,
                        scratch3_.data(),
                        scratchV_.data(),
                        scratchR_.data(),
                        scratchI_.data(),
                        scratchU_.data(),
                        scratchZ_.data(),
                        pressureOut(p_, zones_.empty() ? press_.data() : nullptr)};
    gatherFluidKernel<<<blocksFor(n), kBlock>>>(n, g);
    VRSPH_CUDA_LAUNCHED(gatherFluidKernel);
    fluidPressFresh_ = zones_.empty();  // open-boundary buffers change rho after the sort
  }
  pos_.swap(scratch3_);
  vel_.swap(scratchV_);
  rho_.swap(scratchR_);
  if (!mkUniform_) mk_.swap(scratchI_);
  id_.swap(scratchU_);
  zone_.swap(scratchZ_);
  if (opt_.integrator == Integrator::Verlet) {
    gather(perm, n, velM1_, scratchV_);
    gather(perm, n, rhoM1_, scratchR_);
  }
  // Per-step work arrays follow the fluid count; only the features in use are allocated.
  ace_.resize(n);
  drho_.resize(n);
  viscDt_.resize(n);
  if (opt_.integrator == Integrator::Symplectic) {
    pos0_.resize(n);
    vel0_.resize(n);
    rho0_.resize(n);
  }
  if (opt_.shifting) {
    gradC_.resize(n);
    divR_.resize(n);
  }
}

void GpuSubdomain::predict(real dt) {
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
  const real rhoMinBound = p_.rho0;  // keeps walls from drawing fluid in (as DualSPHysics)
  dtStep_ = dt;
  // The IP sort stays current for the predictor's half step (CpuSubdomain::predict says why).
  if (opt_.integrator == Integrator::Symplectic) {
    // Predict into the x^n arrays (sized at IP), then swap: pos0_ etc. hold x^n for COR and pos_
    // etc. the prediction, with 144 B per fluid particle moved instead of 200 for a copy.
    if (nf > 0) {
      predictSymplecticKernel<<<blocksFor(nf), kBlock>>>(
          nf, dt, pos_.data(), vel_.data(), rho_.data(), pos0_.data(), vel0_.data(), rho0_.data(),
          ace_.data(), drho_.data(), pressureOut(p_, press_.data()));
      VRSPH_CUDA_LAUNCHED(predictSymplecticKernel);
      fluidPressFresh_ = true;
      pos_.swap(pos0_);
      vel_.swap(vel0_);
      rho_.swap(rho0_);
    }
    if (nb > 0 && opt_.mdbcSlip == 0) {  // mDBC walls take their density from the ghost nodes
      predictBoundSymplecticKernel<<<blocksFor(nb), kBlock>>>(nb, dt, rhoMinBound, bRho_.data(),
                                                              bRho0_.data(), bDrho_.data());
      VRSPH_CUDA_LAUNCHED(predictBoundSymplecticKernel);
      bRho_.swap(bRho0_);
    }
    return;
  }
  // Euler on the first step and every VerletSteps, as the CPU backend.
  const bool euler = stepCount_ == 0 || (stepCount_ + 1) % opt_.verletSteps == 0;
  if (nf > 0) {
    verletKernel<<<blocksFor(nf), kBlock>>>(nf, dt, euler, pos_.data(), vel_.data(), rho_.data(),
                                            velM1_.data(), rhoM1_.data(), ace_.data(), drho_.data());
    VRSPH_CUDA_LAUNCHED(verletKernel);
  }
  if (nb > 0 && opt_.mdbcSlip == 0) {
    verletBoundKernel<<<blocksFor(nb), kBlock>>>(nb, dt, euler, rhoMinBound, bRho_.data(), bRhoM1_.data(),
                                                 bDrho_.data());
    VRSPH_CUDA_LAUNCHED(verletBoundKernel);
  }
  ++stepCount_;
  // The finiteness check of the Verlet update runs with the exclusion pass at COR (nothing runs
  // in between), saving a host round trip.
}

void GpuSubdomain::correct(real dt, double tEnd) {
  // The step's stability maxima are final (only the interactions fold into crit_): their copy
  // goes ahead of the corrector's read-back, which then brings it, and the loads', for free.
  critHost_.resize(1);
  copyDeviceToHostAsync(critHost_.data(), crit_.data(), sizeof(StabilityCriteria));
  critCopied_.record();
  critHostFresh_ = true;
  correctState(dt, tEnd);
  if (loadsPending_) takeBodyLoads(opt_.integrator == Integrator::Verlet ? tEnd - dt : tEnd - dt / 2);
}

void GpuSubdomain::correctState(real dt, double tEnd) {
  sortStale_ = true;
  if (opt_.integrator == Integrator::Verlet) {  // one-stage integrator: the step ended in PRE
    if (!zones_.empty()) applyZoneTransitions(tEnd);
    if (opt_.interfaces.empty())
      excludeAndWrap(tEnd, "Verlet update");
    else
      applyVresTransitionsAndExclude(tEnd, "Verlet update");
    return;
  }
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
  // Without open boundaries or interfaces nothing changes the particles between the corrector and
  // the flags: the corrector flags what it writes (transitions would move them, and use
  // keep_/counts_).
  // It only counts (the flags are written when there is something to report) and writes the next
  // sort's cell keys.
  const bool flagHere = zones_.empty() && opt_.interfaces.empty() && nf > 0;
  if (corrected_) {  // the IC pass wrote x^{n+1} into pos0_/vel0_/rho0_, flagged it and wrote the keys
    corrected_ = false;
    if (dt != dtStep_) throw std::logic_error("GPU backend: the corrector's dt is not the predictor's");
    pos_.swap(pos0_);
    vel_.swap(vel0_);
    rho_.swap(rho0_);
  } else if (nf > 0) {
    FlagOut f{};
    int* keys = nullptr;
    if (flagHere) {
      prepareFlags(nf);
      f = FlagOut{nullptr, nullptr, counts_.data()};
      keys = sort_.keysFor(nf);
    }
    VresShiftArgs vres;
    if (!opt_.interfaces.empty()) {
      vres.zone = zone_.data();
      vres.boxes = kernelTable<kMaxVresInterfaces>(opt_.interfaces);
    }
    if (opt_.shifting) {
      correctKernel<true><<<blocksFor(nf), kBlock>>>(
          nf, dt, stepShare(dt), p_, vres, crit_.data(), pos_.data(), vel_.data(), rho_.data(), pos0_.data(),
          vel0_.data(), rho0_.data(), ace_.data(), drho_.data(), gradC_.data(), divR_.data(), f, grid_, keys);
    } else {
      correctKernel<false><<<blocksFor(nf), kBlock>>>(
          nf, dt, real(1), p_, vres, crit_.data(), pos_.data(), vel_.data(), rho_.data(), pos0_.data(),
          vel0_.data(), rho0_.data(), ace_.data(), drho_.data(), nullptr, nullptr, f, grid_, keys);
    }
    VRSPH_CUDA_LAUNCHED(correctKernel);
  }
  if (nb > 0 && opt_.mdbcSlip == 0) {
    correctBoundKernel<<<blocksFor(nb), kBlock>>>(nb, dt, p_.rho0, bRho_.data(), bRho0_.data(),
                                                  bDrho_.data());
    VRSPH_CUDA_LAUNCHED(correctBoundKernel);
  }
  ++stepCount_;
  if (!zones_.empty()) applyZoneTransitions(tEnd);
  keysReady_ = flagHere;  // excludeAndWrap clears it when it removes particles
  if (opt_.interfaces.empty())
    excludeAndWrap(tEnd, "symplectic corrector", flagHere);
  else
    applyVresTransitionsAndExclude(tEnd, "symplectic corrector");
}

void GpuSubdomain::finish() {
  VRSPH_CUDA_CHECK(cudaDeviceSynchronize());
}

}  // namespace vrsph::gpu
