// Reading of the solver's probes.csv: one row per probe point per sample time.
#pragma once

#include <array>
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "InputError.h"

namespace vrsph::post {

// The sampled fields, in probes.csv's column order; nan where the point lay outside the fluid.
inline constexpr std::array<const char*, 5> kProbeFields = {"vx", "vy", "vz", "p", "rho"};

// Rows in file order, as columns.
struct ProbeSeries {
  std::vector<std::string> names;         // probe names, in order of first appearance
  std::vector<std::size_t> probe, index;  // position in `names`; sample index along the probe
  std::vector<double> time, x, y, z;
  std::array<std::vector<double>, kProbeFields.size()> fields;
  std::size_t size() const { return time.size(); }
};

// Reads a CSV whose header names at least time,probe,index,x,y,z,vx,vy,vz,p,rho (any order,
// case-insensitive; other columns such as shepard ignored; blank and '#' lines skipped). The fields
// may be nan; time, index and coordinates may not. `probe` keeps only that probe's rows (InputError,
// listing the probes present, when it has none). Errors read "NAME:LINE: ...".
ProbeSeries readProbesCsv(std::istream& in, const std::string& name,
                          const std::optional<std::string>& probe = std::nullopt);
ProbeSeries readProbesFile(const std::string& path, const std::optional<std::string>& probe = std::nullopt);

}  // namespace vrsph::post
