// Restart checkpoints: the whole state at a global step end, from which a run continues bit for
// bit as if it had never stopped.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/ExcludedParticle.h"
#include "core/SubdomainState.h"
#include "src_lts/Driver.h"

namespace vrsph {

struct CheckpointData {
  std::uint64_t caseHash = 0;  // of the case file's bytes, to warn when it changed
  DriverState driver;
  int nextFrame = 0;
  std::uint64_t excludedTotal = 0;
  std::vector<ExcludedParticle> excludedFirst;
  std::vector<SubdomainState> subdomains;
  std::vector<double> coupler;  // Coupler::saveState (empty for a single resolution)
};

void writeCheckpoint(const std::string& path, const CheckpointData& c);
CheckpointData readCheckpoint(const std::string& path);

/// FNV-1a of a file's bytes.
std::uint64_t hashFile(const std::string& path);

}  // namespace vrsph
