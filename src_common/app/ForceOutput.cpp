#include "app/ForceOutput.h"

#include <cstdio>

namespace vrsph {

ForceOutput::ForceOutput(const std::string& outDir, const CaseDef& c)
    : bodies_(c.bodies),
      rho0_(c.constants.rho0),
      lastTime_(c.bodies.size(), -1.0),
      committedTime_(lastTime_) {
  if (!bodies_.empty()) csv_ = std::make_unique<CsvLog>(outDir + "/forces.csv", kHeader);
}

void ForceOutput::record(const std::vector<Subdomain*>& sds) {
  if (!csv_) return;
  // A body lies in one subdomain's fluid (the case checks it): its load and that load's time come
  // from there, so that subdomains at other times (local time stepping) do not mix in.
  std::string rows;
  char line[512];
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const BodyDef& b = bodies_[k];
    BodyLoad load;
    bool found = false;
    for (Subdomain* s : sds)
      for (const BodyLoad& l : s->bodyLoads())
        if (l.mk == b.mkBound && !found) load = l, found = true;
    if (!found || load.time <= lastTime_[k]) continue;  // no new step (or loads not computed yet)
    lastTime_[k] = load.time;
    const double rho = b.refDensity > 0 ? b.refDensity : rho0_;
    const double q = 0.5 * rho * b.refVelocity * b.refVelocity * b.refArea;
    const Real3 f = load.force, m = load.moment;
    std::snprintf(line, sizeof line, "%.15g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", load.time,
                  b.mkBound, f.x, f.y, f.z, m.x, m.y, m.z, component(f, b.dragAxis) / q,
                  component(f, b.liftAxis) / q);
    rows += line;
  }
  csv_->stage(rows);
}

void ForceOutput::commit() {
  if (!csv_) return;
  csv_->commit();
  committedTime_ = lastTime_;
}

void ForceOutput::discard() {
  if (csv_) csv_->discard();
  lastTime_ = committedTime_;
}

void ForceOutput::resume(double t) {
  if (!csv_) return;
  csv_->resume(t);
  lastTime_.assign(bodies_.size(), t);
  committedTime_ = lastTime_;
}

void ForceOutput::flush() {
  if (!csv_) return;
  commit();  // a run that stops inside a global step keeps what it reached
  csv_->flush();
}

}  // namespace vrsph
