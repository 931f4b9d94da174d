#include "src_mr/VresCoupler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/VresZone.h"

namespace vrsph {

namespace {
/// Interface points per chunk of the inflow loop, and what a chunk adds up.
constexpr std::size_t kChunk = 4096;
struct InflowChunk {
  double massIn = 0, massOut = 0;
  Real3 momentumIn, momentumOut;
  std::vector<Real3> born;
};

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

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
      std::vector<Real3> pos;
      for (const InterfacePoint& p : f.points) pos.push_back(p.pos);
      f.pointSet = sd_.at(static_cast<std::size_t>(f.partner))->addSamplePoints(pos);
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
  CouplingEvent all;
  all.time = t0;
  all.atTick.assign(sd_.size(), 1);
  all.predicted.assign(sd_.size(), 0);
  all.stateTick.assign(sd_.size(), 0);
  all.level.assign(sd_.size(), 0);
  fill(all);
}

void VresCoupler::fill(const CouplingEvent& e) {
  for (std::size_t k = 0; k < ifaces_.size(); ++k) {
    const Interface& f = ifaces_[k];
    if (!e.atTick[f.sd]) continue;
    Subdomain::FillMode mode{e.predicted[f.sd] != 0, 1};
    if (!e.atTick[f.partner]) {
      // The partner is ahead, at stateTick; this buffer's last refill was half a step of its own
      // level ago (every level meets a VR at each of its half steps): the share of the way there.
      if (!e.everyHalfStep || e.stateTick[f.partner] <= e.tick) continue;
      const std::int64_t half = std::int64_t(1) << e.level[f.sd];
      mode.weight = static_cast<real>(half) / static_cast<real>(e.stateTick[f.partner] - e.tick + half);
    }
    sd_[f.sd]->fillBuffer(sd_[f.partner]->couplingSource(), f.j, mode);
  }
  for (std::size_t s = 0; s < sd_.size(); ++s) {
    if (!e.atTick[s]) continue;
    const std::vector<Subdomain::InterfaceEvents> ev = sd_[s]->takeInterfaceEvents();
    for (std::size_t k = 0; k < ifaces_.size(); ++k) {
      if (ifaces_[k].sd != static_cast<int>(s) || ifaces_[k].j >= static_cast<int>(ev.size())) continue;
      const Subdomain::InterfaceEvents& c = ev[static_cast<std::size_t>(ifaces_[k].j)];
      stats_[k].toBuffer += c.toBuffer, stats_[k].toFluid += c.toFluid, stats_[k].removed += c.removed;
      stats_[k].sampled += c.sampled, stats_[k].lowered += c.lowered;
    }
    sd_[s]->couplingWritten();
  }
}

void VresCoupler::couple(const CouplingEvent& e) {
  const auto inflows = [&](const Interface& f) {
    return e.atTick[f.sd] && !e.predicted[f.sd] && e.atTick[f.partner];
  };
  // Every interface's points are sampled from the state at the VR's start, all before any new
  // particle: a device backend queues them and waits once.
  const double tRequest = wallSeconds();
  for (const Interface& f : ifaces_)
    if (inflows(f)) sd_[f.partner]->requestSamples(f.pointSet);
  profile_.sample += wallSeconds() - tRequest;
  for (std::size_t k = 0; k < ifaces_.size(); ++k) {
    Interface& f = ifaces_[k];
    if (!inflows(f)) continue;
    const double dt = e.time - lastTime_[f.sd];
    const double t0 = wallSeconds();
    const InterfaceSample* at = sd_[f.partner]->sampleFluid(f.pointSet);
    const double t1 = wallSeconds();
    profile_.sample += t1 - t0;
    // Threads over fixed chunks of points, combined in chunk order: the same sums and the same
    // new particles in the same order for any thread count (a 3D interface has 1e5 points and up).
    const int nChunks = static_cast<int>((f.points.size() + kChunk - 1) / kChunk);
    std::vector<InflowChunk> part(static_cast<std::size_t>(nChunks));
#pragma omp parallel for schedule(static) if (nChunks > 1)
    for (int c = 0; c < nChunks; ++c) {
      InflowChunk& u = part[static_cast<std::size_t>(c)];
      const std::size_t end = std::min(f.points.size(), (c + 1) * kChunk);
      for (std::size_t q = c * kChunk; q < end; ++q) {
        const InterfaceSample& s = at[q];
        if (!s.usable) continue;  // no inflow is counted where the partner has no fluid
        const InterfacePoint& p = f.points[q];
        const real dm =
            interfaceMassFlux(s.rho, s.vel, Real3{}, p.normal, s.share * p.area, static_cast<real>(dt));
        (dm > 0 ? u.massIn : u.massOut) += std::abs(double(dm));
        (dm > 0 ? u.momentumIn : u.momentumOut) += std::abs(dm) * s.vel;
        f.mass[q] += dm;
        if (interfaceSpawn(f.mass[q], f.particleMass))
          u.born.push_back(interfaceSpawnPosition(p.pos, p.normal, f.dp));
      }
    }
    std::vector<Real3> born;
    for (const InflowChunk& u : part) {
      stats_[k].massIn += u.massIn, stats_[k].massOut += u.massOut;
      stats_[k].momentumIn += u.momentumIn, stats_[k].momentumOut += u.momentumOut;
      born.insert(born.end(), u.born.begin(), u.born.end());
    }
    stats_[k].created += born.size();
    sd_[f.sd]->addBufferParticles(born, f.j);
    profile_.spawn += wallSeconds() - t1;
  }
  for (std::size_t s = 0; s < sd_.size(); ++s)
    if (e.atTick[s] && !e.predicted[s]) lastTime_[s] = e.time;
  const double t2 = wallSeconds();
  fill(e);
  profile_.fill += wallSeconds() - t2;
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
