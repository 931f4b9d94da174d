// Restart checkpoints: the whole state at a global step end, from which a run continues bit for
// bit as if it had never stopped.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/ExcludedParticle.h"
#include "core/SubdomainState.h"
#include "physics/Real3.h"
#include "src_lts/Driver.h"

namespace vrsph {

struct CheckpointData {
  std::uint64_t caseHash = 0;  // of the case file's bytes, to warn when it changed
  // The build's precision (physics/Real3.h): a checkpoint restarts only in the precision it was
  // written in, since the fields' rounding is part of the state that continues bit for bit.
  std::string precision = kPrecisionName;
  DriverState driver;
  int nextFrame = 0;
  std::uint64_t excludedTotal = 0;
  std::vector<ExcludedParticle> excludedFirst;
  std::vector<SubdomainState> subdomains;
  std::vector<double> coupler;  // Coupler::saveState (empty for a single resolution)
  // The fluid mass (buffers excluded) at the run's start, so that run.json's drift spans the whole
  // run across restarts; 0 where unknown (a single resolution, or a checkpoint before version 9).
  double fluidMassStart = 0;
};

/// 9: the start's fluid mass; 8: checksums (docs/design.md, "Output files and faults"); 7, the layout
/// without them, still loads.
inline constexpr std::uint32_t kCheckpointVersion = 9;

/// Written atomically. A version other than the current one writes that version's layout (7: no
/// checksums), for tests of reading old files.
void writeCheckpoint(const std::string& path, const CheckpointData& c,
                     std::uint32_t version = kCheckpointVersion);
/// Throws std::runtime_error naming the file for a bad or foreign file, a corrupt one (checksum
/// mismatch, naming the section or array), or one written by a build of another precision.
CheckpointData readCheckpoint(const std::string& path);

/// FNV-1a of a file's bytes.
std::uint64_t hashFile(const std::string& path);

}  // namespace vrsph
