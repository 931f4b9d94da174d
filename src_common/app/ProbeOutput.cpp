#include "app/ProbeOutput.h"

#include <algorithm>
#include <cmath>

#include "physics/VresZone.h"

namespace vrsph {

namespace {

constexpr double kDueTolerance = 1e-12;  // FrameOutput::due's: sums of dt land just short of k * interval

}  // namespace

ProbeOutput::ProbeOutput(const std::string& outDir, const CaseDef& c, const GeneratedCase& g,
                         const std::vector<Subdomain*>& sds) {
  if (c.probes.probes.empty() || sds.empty()) return;
  interval_ = c.probes.interval > 0 ? double(c.probes.interval) : double(c.params.timeOut);
  for (Subdomain* s : sds)
    samplers_.push_back(std::make_unique<ProbeSampler>(c.probes, s->params(), c.params.kernel));
  for (const ProbeSampler::Point& pt : samplers_.front()->points()) {
    int owner = 0;
    for (std::size_t k = 0; k < g.subdomains.size() && k < sds.size(); ++k) {
      const SubdomainDef& d = g.subdomains[k];
      const bool fluid =
          vresClassify(d.interfaces.data(), static_cast<int>(d.interfaces.size()), pt.pos, c.dim).kind ==
          kVresFluid;
      if (fluid && d.params.dp <= g.subdomains[static_cast<std::size_t>(owner)].params.dp)
        owner = static_cast<int>(k);
    }
    owner_.push_back(owner);
  }
  csv_ = std::make_unique<CsvLog>(outDir + "/probes.csv", ProbeSampler::csvHeader());
}

bool ProbeOutput::due(double t) const {
  return active() && t >= interval_ * static_cast<double>(next_) * (1 - kDueTolerance);
}

void ProbeOutput::skipPast(double t) {
  // One sample per crossing even when a step spans several intervals, like the frames.
  if (interval_ <= 0) return;
  next_ = static_cast<std::int64_t>(std::floor(t / (interval_ * (1 - kDueTolerance)))) + 1;
  while (next_ > 0 && interval_ * double(next_ - 1) * (1 - kDueTolerance) > t) --next_;
  while (interval_ * double(next_) * (1 - kDueTolerance) <= t) ++next_;
}

void ProbeOutput::sampleIfDue(const std::vector<Subdomain*>& sds, double t, std::int64_t step) {
  if (!due(t)) return;
  std::vector<ProbeSampler::Value> values(owner_.size());
  for (std::size_t k = 0; k < sds.size(); ++k) {
    if (std::find(owner_.begin(), owner_.end(), static_cast<int>(k)) == owner_.end()) continue;
    const ProbeSampler& sampler = *samplers_[k];
    const SnapshotData snap = sds[k]->snapshot(t, step);
    SnapshotData fluid;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.type[i] != 1 || !sampler.near(snap.pos[i])) continue;  // only those that can reach a point
      fluid.pos.push_back(snap.pos[i]);
      fluid.vel.push_back(snap.vel[i]);
      fluid.rho.push_back(snap.rho[i]);
      fluid.press.push_back(snap.press[i]);
      fluid.type.push_back(1);
    }
    const std::vector<ProbeSampler::Value> v = sampler.sample(fluid);
    for (std::size_t q = 0; q < owner_.size(); ++q)
      if (owner_[q] == static_cast<int>(k)) values[q] = v[q];
  }
  csv_->append(samplers_.front()->csvRows(t, values));
  skipPast(t);
}

void ProbeOutput::resume(double t) {
  if (!active()) return;
  csv_->resume(t);
  skipPast(t);
}

void ProbeOutput::flush() {
  if (csv_) csv_->flush();
}

}  // namespace vrsph
