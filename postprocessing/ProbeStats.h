// Time statistics of each probe point: mean and rms about the mean of the sampled fields.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "ProbeSeries.h"

namespace vrsph::post {

struct FieldStats {
  std::size_t samples = 0;  // finite values used
  double mean = std::numeric_limits<double>::quiet_NaN();
  double rms = std::numeric_limits<double>::quiet_NaN();  // of the fluctuation about the mean
};

struct ProbePointStats {
  std::string probe;
  std::size_t index = 0;
  double x = 0.0, y = 0.0, z = 0.0;  // of the point's first row
  std::size_t samples = 0;           // sample times with at least one finite field
  std::array<FieldStats, kProbeFields.size()> fields;
};

// One entry per (probe, index) with rows at time >= t0, ordered by probe (file order) then index.
// nan values are left out of their field's statistics; of rows repeating a point's time (a restart
// overlap) the one written last counts.
std::vector<ProbePointStats> computeProbeStats(const ProbeSeries& series, double t0);

// Header probe,index,x,y,z,samples,vx_mean,vx_rms,...,rho_mean,rho_rms; `nan` for a field never sampled.
void writeProbeStatsCsv(std::ostream& out, const std::vector<ProbePointStats>& stats);

// Per probe: points, sample counts, extent, and for each field the min / max of the mean and the
// max rms along it, with the index where they occur.
std::string probeSummary(const std::vector<ProbePointStats>& stats);

// {"probes": [{"name", "points": [{index, x, y, z, samples, vx: {mean, rms, samples}, ...}]}]};
// nan as null.
nlohmann::ordered_json probeStatsJson(const std::vector<ProbePointStats>& stats);

}  // namespace vrsph::post
