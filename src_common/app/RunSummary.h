// run.json: what a run did, for the user and for scripts.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/GeneratedCase.h"
#include "core/ExcludedParticle.h"
#include "core/Phase.h"
#include "src_lts/Driver.h"

namespace vrsph {

struct RunReport {
  std::string status = "running";  // running, done, unstable, stopped (wall limit or signal)
  std::string diagnosis;
  double wallSeconds = 0;
  std::array<double, kPhaseCount> phaseSeconds{};
  std::vector<double> subdomainSeconds;       // each subdomain's own phases (VR and output apart)
  double keepSeconds = 0, repeatSeconds = 0;  // local time stepping's guard (src_lts/Driver)
  std::vector<StepRepeat> repeatsFirst;       // the first kRepeatsKept repeated global steps
  std::optional<StepRepeat> guardPeak;        // Driver::guardPeak
  static constexpr std::size_t kRepeatsKept = 100;
  double outputSeconds = 0;
  int framesWritten = 0;
  std::uint64_t excludedTotal = 0;
  std::map<std::string, std::uint64_t> excludedByReason;
  std::vector<ExcludedParticle> excludedFirst;  // the first ones, with details
  std::vector<std::string> warnings;
  std::int64_t restartedFromStep = -1;
  double particleSteps = 0;  // this run's, not those before the checkpoint it restarted from
  std::uint64_t openCreated = 0, openRemoved = 0;  // by the open-boundary zones, all subdomains
  // Variable resolution: the interfaces' counters and the fluid mass (buffers excluded) at this
  // run's start and end (null and 0 for a single resolution).
  nlohmann::json interfaces;
  double fluidMassStart = 0, fluidMassEnd = 0;
  double jitter = 0;  // --jitter of a fresh start (0: the lattice as generated)
  unsigned jitterSeed = 0;
};

nlohmann::json runSummaryJson(const CaseDef& c, const GeneratedCase& g, const DriverState& d,
                              const std::vector<std::size_t>& particlesPerSubdomain, const RunReport& r);

}  // namespace vrsph
