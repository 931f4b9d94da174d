// Two run folders side by side (`vrsph-post compare RUN_A RUN_B`), typically a case with local time
// stepping off (A) and on (B): force statistics, probe statistics, fluid mass drift, particles,
// steps, wall time, and the speed-ups of B over A. The seed paper's Tables I and II are this table.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ForceComparison.h"
#include "ForceOptions.h"

namespace vrsph::post {

struct RunSpeedup {
  double measured = 0;     // solver wall time (output excluded) of A over B's
  double theoretical = 0;  // the seed's N_step(A) / N_step(B), N_step = sum_i Np_i Nstep_i / sum_i Np_i
  // sum_i n_i(A) t_i / sum_i n_i(B) t_i, t_i subdomain i's wall time per local step in A, plus the
  // VR phase: A's, and for B A's scaled by the interfaces' exchanges (each parent-child interface
  // exchanges once per step of its child, all weighted alike): sum over children of n(B) / n(A).
  double achievable = 0;
};

class RunComparison {
 public:
  /// Reads DIR/run.json of each (required), DIR/forces.csv and DIR/probes.csv where both runs have
  /// them. Throws InputError naming the file that is missing or malformed.
  RunComparison(std::array<std::string, 2> dirs, std::array<std::string, 2> labels, const ForceOptions& opt);

  /// Rows by section: "forces", "probes", "run" (quantity names are unique across sections).
  const std::vector<std::pair<std::string, ComparisonRow>>& rows() const { return rows_; }
  const ComparisonRow& row(const std::string& quantity) const;  // std::out_of_range if absent
  const RunSpeedup& speedup() const { return speedup_; }
  /// What was left out and why (e.g. no forces.csv in one run).
  const std::vector<std::string>& notes() const { return notes_; }

  std::string markdown() const;
  nlohmann::ordered_json json() const;

 private:
  std::array<std::string, 2> dirs_, labels_;
  std::vector<std::pair<std::string, ComparisonRow>> rows_;
  RunSpeedup speedup_;
  std::vector<std::string> notes_;
};

}  // namespace vrsph::post
