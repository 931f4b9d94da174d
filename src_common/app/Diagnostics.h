// diagnostics.csv: one row per output time with the fluid's bulk state (count, energy, velocity
// and density extremes, bounding box), rewritten atomically so a crash never leaves half a row.
#pragma once
#include <string>
#include <vector>

#include "core/SnapshotData.h"

namespace vrsph {

class Diagnostics {
 public:
  explicit Diagnostics(std::string path) : path_(std::move(path)) {}
  /// Adds the row for this snapshot's fluid and rewrites the file.
  void add(const SnapshotData& s, double mass);
  /// After a restart: keep the rows of an existing file up to time t.
  void resume(double t);

 private:
  std::string path_;
  std::vector<std::string> rows_;
  std::vector<double> times_;
};

}  // namespace vrsph
