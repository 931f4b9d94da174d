#include "app/ForceOutput.h"

#include <cstdio>

namespace vrsph {

ForceOutput::ForceOutput(const std::string& outDir, const CaseDef& c) : bodies_(c.bodies), rho0_(c.constants.rho0) {
  if (!bodies_.empty()) csv_ = std::make_unique<CsvLog>(outDir + "/forces.csv", kHeader);
}

void ForceOutput::record(const std::vector<Subdomain*>& sds) {
  if (!csv_) return;
  std::vector<BodyLoad> sum(bodies_.size());
  double time = -1;
  for (Subdomain* s : sds)
    for (const BodyLoad& l : s->bodyLoads())
      for (std::size_t k = 0; k < bodies_.size(); ++k)
        if (bodies_[k].mkBound == l.mk) {
          sum[k].force += l.force;
          sum[k].moment += l.moment;
          time = l.time;
        }
  if (time <= lastTime_) return;  // no new step (or loads not computed yet)
  lastTime_ = time;
  std::string rows;
  char line[512];
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const BodyDef& b = bodies_[k];
    const double rho = b.refDensity > 0 ? b.refDensity : rho0_;
    const double q = 0.5 * rho * b.refVelocity * b.refVelocity * b.refArea;
    const Real3 f = sum[k].force, m = sum[k].moment;
    std::snprintf(line, sizeof line, "%.15g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", time, b.mkBound, f.x, f.y,
                  f.z, m.x, m.y, m.z, component(f, b.dragAxis) / q, component(f, b.liftAxis) / q);
    rows += line;
  }
  csv_->append(rows);
}

void ForceOutput::resume(double t) {
  if (!csv_) return;
  csv_->resume(t);
  lastTime_ = t;
}

void ForceOutput::flush() {
  if (csv_) csv_->flush();
}

}  // namespace vrsph
