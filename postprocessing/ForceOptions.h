// Options shared by `vrsph-post forces` and `vrsph-post compare`, and the analysis of one forces file
// with them, so both commands read, trim and reduce a series the same way.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>

#include "ForceSeries.h"

namespace vrsph::post {

struct ForceOptions {
  double from = 0.0;
  std::optional<std::string> body;
  std::optional<double> length, velocity;
  std::size_t nseg = 0;
  bool transverseLift = false;  // Cl = |(fy, fz)| / q (withTransverseLift)
};

// Adds --from (required), --body, --length / --velocity (each needs the other), --nseg and
// --transverse-lift to cmd.
void addForceOptions(CLI::App& cmd, ForceOptions& opt);

struct ForceAnalysis {
  std::string file;
  ForceSeries kept;  // rows with time >= from
  ForceStats stats;
};

// Reads `file`, drops the rows before opt.from and computes the statistics; errors name the file.
ForceAnalysis analyseForcesFile(const std::string& file, const ForceOptions& opt);

}  // namespace vrsph::post
