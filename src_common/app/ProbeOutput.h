// probes.csv of a run: samples the case's probes at t = 0 and at every multiple of the probe
// interval, through a CsvLog so that a restart continues the file. Does nothing for a case
// without probes.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/ProbeSampler.h"
#include "case/CaseDef.h"
#include "case/GeneratedCase.h"
#include "core/Subdomain.h"
#include "io/CsvLog.h"

namespace vrsph {

class ProbeOutput {
 public:
  /// interval: the case's <probes interval>, its TimeOut when that is 0. Each point is sampled
  /// in the finest subdomain whose fluid region holds it (variable resolution), with that
  /// subdomain's mass and h.
  ProbeOutput(const std::string& outDir, const CaseDef& c, const GeneratedCase& g,
              const std::vector<Subdomain*>& sds);

  bool active() const { return !samplers_.empty(); }
  /// Sampling is due when t has reached the next multiple of the interval (as FrameOutput::due).
  bool due(double t) const;
  /// Samples the fluid of every subdomain at t if due, and moves on to the first sample time after t.
  void sampleIfDue(const std::vector<Subdomain*>& sds, double t, std::int64_t step);
  /// After a restart at t: keeps the rows up to t and continues with the first sample after t.
  void resume(double t);
  void flush();

  double interval() const { return interval_; }

 private:
  void skipPast(double t);

  double interval_ = 0;
  std::int64_t next_ = 0;                                // index of the next sample time, next_ * interval_
  std::vector<std::unique_ptr<ProbeSampler>> samplers_;  // one per subdomain
  std::vector<int> owner_;                               // per sample point: its subdomain
  std::unique_ptr<CsvLog> csv_;
};

}  // namespace vrsph
