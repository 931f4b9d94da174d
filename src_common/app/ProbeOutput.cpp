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
  next_.assign(sds.size(), 0);
  committedNext_ = next_;
  csv_ = std::make_unique<CsvLog>(outDir + "/probes.csv", ProbeSampler::csvHeader());
}

bool ProbeOutput::due(int k, double t) const {
  return active() &&
         t >= interval_ * static_cast<double>(next_[static_cast<std::size_t>(k)]) * (1 - kDueTolerance);
}

void ProbeOutput::skipPast(int k, double t) {
  // One sample per crossing even when a step spans several intervals, like the frames.
  if (interval_ <= 0) return;
  std::int64_t& next = next_[static_cast<std::size_t>(k)];
  next = static_cast<std::int64_t>(std::floor(t / (interval_ * (1 - kDueTolerance)))) + 1;
  while (next > 0 && interval_ * double(next - 1) * (1 - kDueTolerance) > t) --next;
  while (interval_ * double(next) * (1 - kDueTolerance) <= t) ++next;
}

void ProbeOutput::sample(const std::vector<Subdomain*>& sds, int k, double t, std::int64_t step) {
  const ProbeSampler& sampler = *samplers_[static_cast<std::size_t>(k)];
  const SnapshotData snap = sds[static_cast<std::size_t>(k)]->snapshot(t, step);
  SnapshotData fluid;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (snap.type[i] != 1 || !sampler.near(snap.pos[i])) continue;  // only those that can reach a point
    fluid.pos.push_back(snap.pos[i]);
    fluid.vel.push_back(snap.vel[i]);
    fluid.rho.push_back(snap.rho[i]);
    fluid.press.push_back(snap.press[i]);
    fluid.type.push_back(1);
  }
  std::vector<char> mine(owner_.size());
  for (std::size_t q = 0; q < owner_.size(); ++q) mine[q] = owner_[q] == k;
  csv_->stage(samplers_.front()->csvRows(t, sampler.sample(fluid), &mine));
  skipPast(k, t);
}

void ProbeOutput::sampleIfDue(const std::vector<Subdomain*>& sds, double t, std::int64_t step) {
  for (std::size_t k = 0; k < sds.size() && active(); ++k)
    sampleSubdomainIfDue(sds, static_cast<int>(k), t, step);
}

void ProbeOutput::sampleSubdomainIfDue(const std::vector<Subdomain*>& sds, int k, double t,
                                       std::int64_t step) {
  if (!active() || std::find(owner_.begin(), owner_.end(), k) == owner_.end() || !due(k, t)) return;
  sample(sds, k, t, step);
}

void ProbeOutput::commit() {
  if (!csv_) return;
  csv_->commit();
  committedNext_ = next_;
}

void ProbeOutput::discard() {
  if (csv_) csv_->discard();
  next_ = committedNext_;
}

void ProbeOutput::resume(double t) {
  if (!active()) return;
  csv_->resume(t);
  for (std::size_t k = 0; k < next_.size(); ++k) skipPast(static_cast<int>(k), t);
  committedNext_ = next_;
}

void ProbeOutput::flush() {
  if (!csv_) return;
  commit();  // a run that stops inside a global step keeps what it reached
  csv_->flush();
}

}  // namespace vrsph
