// Exclusion, periodic wrap, snapshots and checkpoint state of the CPU backend.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "core/SnapshotAssembly.h"
#include "cpu/Compact.h"
#include "cpu/CpuSubdomain.h"
#include "cpu/OmpPolicy.h"
#include "physics/Eos.h"
#include "physics/ParticleFate.h"

namespace vrsph {

void CpuSubdomain::excludeAndWrap(double tEnd) {
  const int nf = static_cast<int>(pos_.size());
  std::vector<char> out(nf, 0);
  int nOut = 0;
#pragma omp parallel for reduction(+ : nOut) schedule(static) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i) {
    bool moved = false;
    const int why = particleFate(p_, pos_[i], rho_[i], &moved);
    out[i] = static_cast<char>(why);
    nOut += why != kKept;
  }
  if (nOut == 0) return;
  static const char* kReason[] = {"", "position", "rhopmin", "rhopmax"};
  for (int i = 0; i < nf; ++i) {
    if (!out[i]) continue;
    excluded_.push_back(ExcludedParticle{id_[i], mk_[i], index_, tEnd, kReason[int(out[i])], pos_[i],
                                         toReal3(vel_[i]), rho_[i]});
  }
  excludedCount_ += nOut;
  compactFluid(out);
}

void CpuSubdomain::compactFluid(const std::vector<char>& out) {
  compactArray(pos_, out);
  compactArray(vel_, out);
  compactArray(rho_, out);
  compactArray(mk_, out);
  compactArray(id_, out);
  if (!zone_.empty()) compactArray(zone_, out);
  if (opt_.integrator == Integrator::Verlet) {
    compactArray(velM1_, out);
    compactArray(rhoM1_, out);
  }
}

std::vector<ExcludedParticle> CpuSubdomain::takeExcluded() {
  std::vector<ExcludedParticle> e;
  e.swap(excluded_);
  return e;
}

std::uint64_t CpuSubdomain::takePairCount() {
  const std::uint64_t n = pairs_;
  pairs_ = 0;
  return n;
}

SnapshotData CpuSubdomain::snapshot(double time, std::int64_t step) const {
  return assembleSnapshot(index_, time, step, p_, {bPos_, bVel_, bRho_, bMk_, bId_},
                          {pos_, vel_, rho_, mk_, id_}, zone_);
}

SubdomainState CpuSubdomain::saveState() const {
  SubdomainState st;
  st.particles = snapshot(0, 0);
  if (opt_.integrator == Integrator::Verlet) {
    st.velM1 = convertVector<Real3>(velM1_);
    st.rhoM1 = convertVector<real>(bRhoM1_);
    const std::vector<real> f = convertVector<real>(rhoM1_);
    st.rhoM1.insert(st.rhoM1.end(), f.begin(), f.end());
  }
  st.stepCount = stepCount_;
  st.criteria = crit_;
  st.excludedCount = excludedCount_;
  st.zone = zone_;
  st.nextId = ids().next();
  st.time = time_;
  st.created = created_;
  st.removed = removed_;
  return st;
}

void CpuSubdomain::loadState(const SubdomainState& st) {
  const SnapshotData& s = st.particles;
  const std::size_t nb = bPos_.size();
  if (s.size() < nb) throw std::runtime_error("checkpoint: fewer particles than boundary particles");
  for (std::size_t i = 0; i < nb; ++i)
    if (s.type[i] != 0) throw std::runtime_error("checkpoint: boundary particles do not match the case");
  auto split = [nb](const auto& all, auto& bound, auto& fluid) {  // real to the arrays' precision
    using T = typename std::decay_t<decltype(bound)>::value_type;
    bound = convertRange<T>(all, 0, nb);
    fluid = convertRange<T>(all, nb, all.size());
  };
  split(s.pos, bPos_, pos_);
  split(s.vel, bVel_, vel_);
  bViscVel_ = bVel_;
  split(s.rho, bRho_, rho_);
  split(s.mk, bMk_, mk_);
  split(s.id, bId_, id_);
  if (opt_.integrator == Integrator::Verlet) {
    velM1_ = convertVector<Freal3>(st.velM1);
    split(st.rhoM1, bRhoM1_, rhoM1_);
  }
  stepCount_ = st.stepCount;
  crit_ = st.criteria;
  excludedCount_ = st.excludedCount;
  if (st.zone.size() != (zone_.empty() ? 0 : pos_.size()))
    throw std::runtime_error("checkpoint: open-boundary zones do not match the case");
  zone_ = st.zone;
  sortStale_ = true;
  ids().setNext(std::max(ids().next(), st.nextId));
  time_ = st.time;
  created_ = st.created;
  removed_ = st.removed;
  // The boundary cell table depends only on positions, which the checkpoint restores unchanged.
  CellSort bsort;
  bsort.build(grid_, bPos_.data(), static_cast<int>(nb));
  bCellStart_ = bsort.cellStart();
}

}  // namespace vrsph
