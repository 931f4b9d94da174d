#include "cpu/CpuSubdomain.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/FieldConvert.h"
#include "core/GridGeometry.h"
#include "core/InstabilityError.h"
#include "cpu/OmpPolicy.h"
#include "physics/Eos.h"
#include "physics/Integrator.h"
#include "physics/VresZone.h"

namespace vrsph {

CpuSubdomain::CpuSubdomain(int index, const SimParams& params, const SolverOptions& options,
                           const ParticleSet& particles)
    : index_(index), p_(withReciprocals(params)), opt_(options), grid_(makeGridGeometry(params)) {
  const std::size_t nb = particles.nBound;
  const std::size_t n = particles.size();
  bPos_.assign(particles.pos.begin(), particles.pos.begin() + nb);
  bVel_.assign(nb, Freal3{});
  bViscVel_ = bVel_;
  bRho_ = convertRange<freal>(particles.rho, 0, nb);
  bMk_.assign(particles.mk.begin(), particles.mk.begin() + nb);
  bId_.assign(particles.id.begin(), particles.id.begin() + nb);
  pos_.assign(particles.pos.begin() + nb, particles.pos.end());
  vel_ = convertRange<Freal3>(particles.vel, nb, n);
  rho_ = convertRange<freal>(particles.rho, nb, n);
  mk_.assign(particles.mk.begin() + nb, particles.mk.end());
  id_.assign(particles.id.begin() + nb, particles.id.end());
  p_.shiftBoundFactor = opt_.shiftWithBound ? 1 : 0;

  // Boundary particles do not move: sort them by cell once.
  CellSort bsort;
  bsort.build(grid_, bPos_.data(), static_cast<int>(nb));
  bsort.apply(bPos_, scratchP_);
  bsort.apply(bRho_, scratchR_);
  bsort.apply(bMk_, scratchI_);
  bsort.apply(bId_, scratchU_);
  if (opt_.mdbcSlip > 0) {
    bGhost_.assign(particles.ghost.begin(), particles.ghost.end());
    if (bGhost_.size() != nb) throw std::invalid_argument("mDBC needs a ghost offset per boundary particle");
    bsort.apply(bGhost_, scratchP_);
  }
  bCellStart_ = bsort.cellStart();
  for (const BodySpec& b : opt_.bodies) {
    bodyIdx_.emplace_back();
    for (std::size_t i = 0; i < nb; ++i)
      if (bMk_[i] == b.mk) bodyIdx_.back().push_back(static_cast<int>(i));
  }
  for (const OpenZoneSpec& z : opt_.zones) zones_.push_back(z.zone);
  if (!zones_.empty() || !opt_.interfaces.empty()) zone_.assign(pos_.size(), 0);
  if (!zones_.empty()) {
    for (std::size_t i = 0; i < pos_.size(); ++i)
      for (std::size_t k = 0; k < opt_.zones.size(); ++k)
        if (mk_[i] == opt_.zones[k].mk) zone_[i] = static_cast<std::uint8_t>(k + 1);
  }
  ParticleId next = 0;
  for (ParticleId id : particles.id) next = std::max(next, id + 1);
  ownIds_.setNext(next);
  bPress_.resize(nb);
  bDrho_.assign(nb, 0);
  bRho0_.resize(nb);
  if (opt_.integrator == Integrator::Verlet) {
    velM1_ = vel_;
    rhoM1_ = rho_;
    bRhoM1_ = bRho_;
  }
  assignVresRoles();
  selectInteraction();
}

void CpuSubdomain::forceAllFeatures() {
  if (opt_.visco == ViscoType::None) opt_.visco = ViscoType::Artificial, p_.alpha = 0;
  if (opt_.ddt == DensityDiffusionType::None) opt_.ddt = DensityDiffusionType::Fourtakas, p_.ddtCoef = 0;
  if (!opt_.shifting) opt_.shifting = true, p_.shiftA = 0;
  selectInteraction();
}

void CpuSubdomain::sortFluid() {
  const int n = static_cast<int>(pos_.size());
  sort_.build(grid_, pos_.data(), n);
  sort_.apply(pos_, scratchP_);
  sort_.apply(vel_, scratch3_);
  sort_.apply(rho_, scratchR_);
  sort_.apply(mk_, scratchI_);
  sort_.apply(id_, scratchU_);
  if (!zone_.empty()) sort_.apply(zone_, scratchZ_);
  if (opt_.integrator == Integrator::Verlet) {
    sort_.apply(velM1_, scratch3_);
    sort_.apply(rhoM1_, scratchR_);
  }
  // Per-step work arrays follow the fluid count; only the features in use are allocated.
  ace_.resize(n);
  drho_.resize(n);
  viscDt_.resize(n);
  press_.resize(n);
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

void CpuSubdomain::computePressure() {
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
#pragma omp parallel for schedule(static) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i) press_[i] = momentumPressure(rho_[i], p_.rho0, p_.B, p_.gamma, p_.pBackground);
#pragma omp parallel for schedule(static) if (nb >= kOmpMinLight)
  for (int i = 0; i < nb; ++i)
    bPress_[i] = momentumPressure(bRho_[i], p_.rho0, p_.B, p_.gamma, p_.pBackground);
}

void CpuSubdomain::predict(real dt) {
  // The cell slack covers the predictor's half step, so the IP sort stays current until the
  // corrector: a partner read at its mid-step (local time stepping) is not re-sorted, which would
  // leave the stored start arrays (pos0_ etc.) in the old order.
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
  const freal rhoMinBound = p_.rho0;  // keeps walls from drawing fluid in (as DualSPHysics)
  if (opt_.integrator == Integrator::Symplectic) {
    // Predict into the x^n arrays of the last step, then swap (as the GPU backend): pos0_ etc.
    // hold x^n for COR and pos_ etc. the prediction, without copying x^n first.
#pragma omp parallel for schedule(static) if (nf >= kOmpMinLight)
    for (int i = 0; i < nf; ++i)
      symplecticPredict(dt, pos_[i], vel_[i], rho_[i], ace_[i], drho_[i], pos0_[i], vel0_[i], rho0_[i]);
    pos_.swap(pos0_);
    vel_.swap(vel0_);
    rho_.swap(rho0_);
    if (opt_.mdbcSlip > 0) return;  // mDBC walls take their density from the ghost nodes
#pragma omp parallel for schedule(static) if (nb >= kOmpMinLight)
    for (int i = 0; i < nb; ++i) bRho0_[i] = wallDensityPredict(dt, bRho_[i], bDrho_[i], rhoMinBound);
    bRho_.swap(bRho0_);
    return;
  }
  // Euler on the first step (no t^{n-1} yet: a leapfrog from v^0 would be first order) and every VerletSteps.
  const bool euler = stepCount_ == 0 || (stepCount_ + 1) % opt_.verletSteps == 0;
#pragma omp parallel for schedule(static) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i)
    verletUpdate(dt, euler, ace_[i], drho_[i], pos_[i], vel_[i], rho_[i], velM1_[i], rhoM1_[i]);
  if (opt_.mdbcSlip == 0) {
#pragma omp parallel for schedule(static) if (nb >= kOmpMinLight)
    for (int i = 0; i < nb; ++i) wallDensityVerlet(dt, euler, bDrho_[i], rhoMinBound, bRho_[i], bRhoM1_[i]);
  }
  ++stepCount_;
  checkFinite("Verlet update");
}

void CpuSubdomain::correct(real dt, double tEnd) {
  sortStale_ = true;
  for (BodyLoad& l : loads_) l.time = opt_.integrator == Integrator::Verlet ? tEnd - dt : tEnd - dt / 2;
  if (opt_.integrator == Integrator::Verlet) {  // one-stage integrator: the step ended in PRE
    if (!zones_.empty()) applyZoneTransitions(tEnd);
    if (!opt_.interfaces.empty()) applyVresTransitions();
    excludeAndWrap(tEnd);
    return;
  }
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
  const bool shift = opt_.shifting;
  const real share = stepShare(dt);
#pragma omp parallel for schedule(static) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i) {
    Freal3 d;
    if (shift) {
      const freal D = shiftingCoefficient(p_.shiftModel, p_.shiftA, p_.h, dt, share, vel_[i], p_.cfl,
                                          crit_.velMax, p_.c0);
      d = shiftingDisplacement(D, p_.shiftCap, p_.shiftTFS, gradC_[i], divR_[i]);
      if (!opt_.interfaces.empty()) d = vresShift(opt_.interfaces.data(), zone_[i], pos0_[i], p_.dim, d);
    }
    symplecticCorrect(dt, pos0_[i], vel0_[i], rho0_[i], ace_[i], drho_[i], d, pos_[i], vel_[i], rho_[i]);
  }
  if (opt_.mdbcSlip == 0) {
#pragma omp parallel for schedule(static) if (nb >= kOmpMinLight)
    for (int i = 0; i < nb; ++i) bRho_[i] = wallDensityCorrect(dt, bRho0_[i], bRho_[i], bDrho_[i], p_.rho0);
  }
  ++stepCount_;
  checkFinite("symplectic corrector");
  if (!zones_.empty()) applyZoneTransitions(tEnd);
  if (!opt_.interfaces.empty()) applyVresTransitions();
  excludeAndWrap(tEnd);
}

void CpuSubdomain::checkFinite(const char* where) const {
  const int nf = static_cast<int>(pos_.size());
  int bad = -1;
#pragma omp parallel for reduction(max : bad) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i) {
    const bool ok = std::isfinite(pos_[i].x) && std::isfinite(pos_[i].y) && std::isfinite(pos_[i].z) &&
                    std::isfinite(vel_[i].x) && std::isfinite(vel_[i].y) && std::isfinite(vel_[i].z) &&
                    std::isfinite(rho_[i]);
    if (!ok) bad = std::max(bad, i);
  }
  if (bad < 0) return;
  std::ostringstream s;
  s << "non-finite particle state after the " << where << " in subdomain " << index_ << " (local step "
    << stepCount_ << "); particles:";
  int shown = 0;
  for (int i = 0; i < nf && shown < 5; ++i) {
    if (std::isfinite(pos_[i].x + pos_[i].y + pos_[i].z + vel_[i].x + vel_[i].y + vel_[i].z + rho_[i]))
      continue;
    s << " [id " << id_[i] << " pos (" << pos_[i].x << "," << pos_[i].y << "," << pos_[i].z << ") vel ("
      << vel_[i].x << "," << vel_[i].y << "," << vel_[i].z << ") rho " << rho_[i] << "]";
    ++shown;
  }
  throw InstabilityError(s.str());
}

}  // namespace vrsph
