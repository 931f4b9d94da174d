// probes.csv of a run: samples the case's probes at t = 0 and at every multiple of the probe
// interval, through a CsvLog so that a restart continues the file. Does nothing for a case
// without probes. Each point belongs to one subdomain and is sampled at that subdomain's own step
// ends (under local time stepping a global step holds several), so the interval is not limited to
// the global step; rows wait for commit() at the end of the global step, or go with discard().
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
  /// Sampling is due when t has reached the next multiple of the interval (as FrameOutput::due),
  /// for the points of subdomain k.
  bool due(int k, double t) const;
  /// Samples the points of every subdomain that are due at t (all at the same time: the start,
  /// or a global step end), and moves each on to its first sample time after t.
  void sampleIfDue(const std::vector<Subdomain*>& sds, double t, std::int64_t step);
  /// The same for the points of subdomain k alone, at its step end t.
  void sampleSubdomainIfDue(const std::vector<Subdomain*>& sds, int k, double t, std::int64_t step);
  void commit();
  /// Drops the rows sampled since the last commit and their advance (a global step that starts again).
  void discard();
  /// After a restart at t: keeps the rows up to t and continues with the first sample after t.
  void resume(double t);
  void flush();

  double interval() const { return interval_; }

 private:
  void skipPast(int k, double t);
  void sample(const std::vector<Subdomain*>& sds, int k, double t, std::int64_t step);

  double interval_ = 0;
  std::vector<std::int64_t> next_;  // per subdomain: index of its next sample time, next_ * interval_
  std::vector<std::int64_t> committedNext_;
  std::vector<std::unique_ptr<ProbeSampler>> samplers_;  // one per subdomain
  std::vector<int> owner_;                               // per sample point: its subdomain
  std::unique_ptr<CsvLog> csv_;
};

}  // namespace vrsph
