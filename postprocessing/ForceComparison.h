// Side-by-side force statistics of two runs (e.g. uniform time step vs local time stepping) with the
// relative difference of each quantity: `vrsph-post compare`.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ForceSeries.h"

namespace vrsph::post {

struct ComparisonRow {
  std::string quantity;
  double a = 0.0, b = 0.0;
  std::optional<double> relDiffPercent;  // 100 (b - a) / a; none when a == 0
};

/// A table cell: %.6g.
std::string formatNumber(double v);

class ForceComparison {
 public:
  // Rows cd_mean, cd_rms, cl_mean, cl_rms, cl_amplitude, st_frequency, then st when both runs have it.
  ForceComparison(std::array<std::string, 2> labels, std::array<std::string, 2> files,
                  std::array<ForceStats, 2> stats);

  const std::vector<ComparisonRow>& rows() const { return rows_; }
  const ComparisonRow& row(const std::string& quantity) const;  // std::out_of_range if absent

  // Aligned text: one line per run (label, file, time range, samples), then the table.
  std::string table() const;
  // {"runs": [{label, file, <statsJson>} x2], "rows": [{quantity, a, b, rel_diff_percent}]}.
  nlohmann::ordered_json json() const;
  // Header "quantity,LABEL_A,LABEL_B,rel_diff_percent"; an empty rel_diff_percent where A is 0.
  void writeCsv(std::ostream& out) const;

 private:
  std::array<std::string, 2> labels_, files_;
  std::array<ForceStats, 2> stats_;
  std::vector<ComparisonRow> rows_;
};

}  // namespace vrsph::post
