// Open boundaries of the CPU backend: buffer values at IP (after the sort, so the cell list is
// current) and, at the end of a step, the zone transitions: buffer to fluid with a new buffer
// particle behind it, fluid to buffer, and removal past the outer edge.
#include "core/FeatureDispatch.h"
#include "cpu/CpuSubdomain.h"
#include "cpu/OmpPolicy.h"
#include "physics/BufferRole.h"

namespace vrsph {

void CpuSubdomain::updateBuffers() {
  for (std::size_t k = 0; k < zones_.size(); ++k) zones_[k].velocity = opt_.zones[k].velocityAt(time_);
  GridView g = grid_;
  g.cellStart = sort_.cellStart().data();
  g.pos = pos_.data();
  const int nf = static_cast<int>(pos_.size());
  dispatchKernel(opt_.kernel, [&](auto kernelTag) {
    constexpr KernelType K = decltype(kernelTag)::value;
#pragma omp parallel for schedule(dynamic, 256) if (nf >= kOmpMinLight)
    for (int i = 0; i < nf; ++i) {
      if (!isOpenRole(zone_[i])) continue;  // reads fluid (role 0) only, writes its buffers only
      openBufferState<K>(zones_[zone_[i] - 1], g, rho_.data(), vel_.data(), zone_.data(), p_, pos_[i],
                         vel_[i], rho_[i]);
    }
  });
}

void CpuSubdomain::applyZoneTransitions(double tEnd) {
  time_ = tEnd;
  const int nf = static_cast<int>(pos_.size());
  const int nz = static_cast<int>(zones_.size());
  std::vector<char> remove(nf, 0);
  std::vector<std::uint8_t> spawn(nf, 0);  // zone of the buffer particle a crossing leaves behind
  int nRemove = 0;
#pragma omp parallel for reduction(+ : nRemove) schedule(static) if (nf >= kOmpMinLight)
  for (int i = 0; i < nf; ++i) {
    if (isVresRole(zone_[i])) continue;  // an interface's buffer: the coupling's rules
    int next = 0;
    const int ev = zoneTransition(zones_.data(), nz, zone_[i], pos_[i], &next);
    if (ev == kZoneToFluid) spawn[i] = zone_[i];
    remove[i] = ev == kZoneRemove;
    nRemove += remove[i];
    zone_[i] = static_cast<std::uint8_t>(next);
  }
  // In index order, so that new particles and their ids are the same on every backend.
  std::vector<std::size_t> parents;
  for (int i = 0; i < nf; ++i)
    if (spawn[i]) parents.push_back(static_cast<std::size_t>(i));
  std::vector<Real3> bornPos(parents.size());
  std::vector<Freal3> bornVel(parents.size());
  std::vector<freal> bornRho(parents.size());
  std::vector<std::int32_t> bornMk(parents.size());
  std::vector<std::uint8_t> bornZone(parents.size());
  for (std::size_t k = 0; k < parents.size(); ++k) {
    const std::size_t i = parents[k];
    const OpenZone& z = zones_[spawn[i] - 1];
    bornPos[k] = zoneSpawnPosition(z, pos_[i]);
    bornVel[k] = vel_[i], bornRho[k] = rho_[i], bornMk[k] = mk_[i], bornZone[k] = spawn[i];
  }
  if (nRemove > 0) {
    compactFluid(remove);
    removed_ += static_cast<std::uint64_t>(nRemove);
  }
  const ParticleId firstId = ids().take(parents.size());
  for (std::size_t k = 0; k < parents.size(); ++k) {
    pos_.push_back(bornPos[k]);
    vel_.push_back(bornVel[k]);
    rho_.push_back(bornRho[k]);
    mk_.push_back(bornMk[k]);
    id_.push_back(firstId + k);
    zone_.push_back(bornZone[k]);
    if (opt_.integrator == Integrator::Verlet) velM1_.push_back(bornVel[k]), rhoM1_.push_back(bornRho[k]);
  }
  created_ += parents.size();
}

}  // namespace vrsph
