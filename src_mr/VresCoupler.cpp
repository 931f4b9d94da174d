#include "src_mr/VresCoupler.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/VresZone.h"

namespace vrsph {

namespace {
// Per interface in the saved state: 4 counts, 2 masses, 2 momenta, the fill's 2 sample counts.
// Checkpoints written before the momenta (6 values) or the sample counts (12) were kept still load.
constexpr std::size_t kCounters = 14;
constexpr std::size_t kCountersEarlier[] = {6, 12};
}  // namespace

VresCoupler::VresCoupler(std::vector<Subdomain*> subdomains, const GeneratedCase& g)
    : sd_(std::move(subdomains)), lastTime_(sd_.size(), 0.0) {
  for (std::size_t s = 0; s < g.subdomains.size(); ++s) {
    const SubdomainDef& d = g.subdomains[s];
    for (std::size_t j = 0; j < d.interfaces.size(); ++j) {
      Interface f;
      f.sd = static_cast<int>(s);
      f.j = static_cast<int>(j);
      f.partner = d.interfaces[j].partner;
      f.dp = d.params.dp;
      f.particleMass = d.params.massFluid;
      // New particles enter where the buffer's outer layer (the fixed margin) ends.
      VresBox outer = d.interfaces[j];
      outer.width += outer.margin;
      // The case's periodic axes are the root's (a refinement box itself never wraps).
      f.points = interfacePoints(outer, f.j, f.dp, d.params.dim, d.params.domainMin, d.params.domainMax,
                                 g.root().params.periodic);
      for (const InterfacePoint& p : f.points) f.pos.push_back(p.pos);
      f.mass.assign(f.points.size(), 0);
      InterfaceStats st;
      st.subdomain = f.sd, st.iface = f.j, st.partner = f.partner;
      stats_.push_back(st);
      ifaces_.push_back(std::move(f));
    }
  }
}

void VresCoupler::prime(double t0) {
  lastTime_.assign(sd_.size(), t0);
  fill(std::vector<int>(sd_.size(), 1), std::vector<int>(sd_.size(), 0));
}

void VresCoupler::fill(const std::vector<int>& atTick, const std::vector<int>& predicted) {
  for (std::size_t k = 0; k < ifaces_.size(); ++k) {
    const Interface& f = ifaces_[k];
    if (!atTick[f.sd] || !atTick[f.partner]) continue;
    const Subdomain::BufferFill b =
        sd_[f.sd]->fillBuffer(sd_[f.partner]->couplingSource(), f.j, predicted[f.sd] != 0);
    stats_[k].removed += b.removed, stats_[k].sampled += b.sampled, stats_[k].lowered += b.lowered;
  }
  for (std::size_t s = 0; s < sd_.size(); ++s) {
    if (!atTick[s]) continue;
    const std::vector<Subdomain::InterfaceEvents> ev = sd_[s]->takeInterfaceEvents();
    for (std::size_t k = 0; k < ifaces_.size(); ++k) {
      if (ifaces_[k].sd != static_cast<int>(s) || ifaces_[k].j >= static_cast<int>(ev.size())) continue;
      const Subdomain::InterfaceEvents& e = ev[static_cast<std::size_t>(ifaces_[k].j)];
      stats_[k].toBuffer += e.toBuffer, stats_[k].toFluid += e.toFluid, stats_[k].removed += e.removed;
    }
    sd_[s]->couplingWritten();
  }
}

void VresCoupler::couple(const CouplingEvent& e) {
  for (std::size_t k = 0; k < ifaces_.size(); ++k) {
    Interface& f = ifaces_[k];
    if (!e.atTick[f.sd] || e.predicted[f.sd] || !e.atTick[f.partner]) continue;
    const double dt = e.time - lastTime_[f.sd];
    const std::vector<PointSample> at = sd_[f.partner]->sampleFluid(f.pos);
    std::vector<Real3> born;
    for (std::size_t q = 0; q < f.points.size(); ++q) {
      const PointSample& s = at[q];
      if (!vresSampleUsable(s)) continue;  // no inflow is counted where the partner has no fluid
      const InterfacePoint& p = f.points[q];
      const real dm = interfaceMassFlux(s.value[0], s.vel(), Real3{}, p.normal, vresWettedShare(s) * p.area,
                                        static_cast<real>(dt));
      (dm > 0 ? stats_[k].massIn : stats_[k].massOut) += std::abs(double(dm));
      (dm > 0 ? stats_[k].momentumIn : stats_[k].momentumOut) += std::abs(dm) * s.vel();
      f.mass[q] += dm;
      if (interfaceSpawn(f.mass[q], f.particleMass))
        born.push_back(interfaceSpawnPosition(p.pos, p.normal, f.dp));
    }
    stats_[k].created += born.size();
    sd_[f.sd]->addBufferParticles(born, f.j);
  }
  for (std::size_t s = 0; s < sd_.size(); ++s)
    if (e.atTick[s] && !e.predicted[s]) lastTime_[s] = e.time;
  fill(e.atTick, e.predicted);
}

std::vector<double> VresCoupler::saveState() const {
  std::vector<double> s(lastTime_);
  for (std::size_t k = 0; k < ifaces_.size(); ++k) {
    const InterfaceStats& st = stats_[k];
    s.insert(s.end(), {double(st.created), double(st.removed), double(st.toBuffer), double(st.toFluid),
                       st.massIn, st.massOut});
    for (const Real3& m : {st.momentumIn, st.momentumOut}) s.insert(s.end(), {m.x, m.y, m.z});
    s.insert(s.end(), {double(st.sampled), double(st.lowered)});
    s.insert(s.end(), ifaces_[k].mass.begin(), ifaces_[k].mass.end());
  }
  return s;
}

void VresCoupler::loadState(const std::vector<double>& s) {
  std::size_t points = 0;
  for (const Interface& f : ifaces_) points += f.mass.size();
  const auto sizeWith = [&](std::size_t counters) { return sd_.size() + ifaces_.size() * counters + points; };
  std::size_t counters = kCounters;
  for (std::size_t c : kCountersEarlier)
    if (s.size() == sizeWith(c)) counters = c;
  if (s.size() != sizeWith(counters))
    throw std::runtime_error("checkpoint: the variable-resolution interfaces do not match the case (" +
                             std::to_string(s.size()) + " values, " + std::to_string(sizeWith(kCounters)) +
                             " expected)");
  std::size_t at = 0;
  for (double& t : lastTime_) t = s[at++];
  for (std::size_t k = 0; k < ifaces_.size(); ++k) {
    InterfaceStats& st = stats_[k];
    const InterfaceStats ids = st;
    st = InterfaceStats{};  // what an earlier layout lacks is 0
    st.subdomain = ids.subdomain, st.iface = ids.iface, st.partner = ids.partner;
    st.created = static_cast<std::uint64_t>(s[at]), st.removed = static_cast<std::uint64_t>(s[at + 1]);
    st.toBuffer = static_cast<std::uint64_t>(s[at + 2]), st.toFluid = static_cast<std::uint64_t>(s[at + 3]);
    st.massIn = s[at + 4], st.massOut = s[at + 5];
    at += 6;
    if (counters >= 12) {
      st.momentumIn = Real3{s[at], s[at + 1], s[at + 2]};
      st.momentumOut = Real3{s[at + 3], s[at + 4], s[at + 5]};
      at += 6;
    }
    if (counters >= 14) {
      st.sampled = static_cast<std::uint64_t>(s[at]), st.lowered = static_cast<std::uint64_t>(s[at + 1]);
      at += 2;
    }
    for (real& m : ifaces_[k].mass) m = static_cast<real>(s[at++]);
  }
}

}  // namespace vrsph
