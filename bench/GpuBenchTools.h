// CUDA runtime helpers of vrsph-bench-gpu behind a plain C++ interface (bench/GpuBenchTools.cu), so
// that the benchmark's main compiles as ordinary C++ with the project's warnings: device
// properties and nominal peaks, free memory, a device-to-device copy bandwidth probe, cudaEvent
// timing of the driver's phases, and a stand-alone timing of the interaction kernels alone.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "core/SolverOptions.h"
#include "core/Subdomain.h"

namespace vrsph::bench::gpu {

struct DeviceProps {
  bool usable = false;
  int count = 0;       // CUDA devices visible
  std::string reason;  // why not usable
  std::string name;
  int major = 0, minor = 0, sms = 0;
  double clockGHz = 0;     // cudaDevAttrClockRate: the peak (boost) SM clock
  double memClockGHz = 0;  // cudaDevAttrMemoryClockRate
  int busWidthBits = 0;    // cudaDevAttrGlobalMemoryBusWidth
  std::size_t totalBytes = 0;
  int fp64LanesPerSm = 0;     // FP64 FMA lanes per SM assumed for this compute capability
  double fp64VectorPeak = 0;  // FLOP/s = sms x lanes x 2 (FMA) x clock
  double fp64TensorPeak = 0;  // FLOP/s of the FP64 tensor cores (DMMA), 0 where there are none
  std::string peakNote;       // how the peaks were obtained
};

/// Device 0. Never throws.
DeviceProps deviceProps();

/// cudaMemGetInfo; throws on error.
void memInfo(std::size_t& freeBytes, std::size_t& totalBytes);

/// cudaDeviceSynchronize; throws on error (a failed kernel shows up here).
void synchronize();

/// Best of `reps` cudaMemcpy device-to-device copies of `bytes`, in bytes/s counting read + write
/// (2 x bytes per copy). Returns 0 (and sets why) when the buffers cannot be allocated.
double copyBandwidth(std::size_t bytes, int reps, std::string& why);

/// cudaEvents recorded around the driver's phases (default stream): GPU-timeline seconds per
/// phase, the host's launch gaps included, read after each step (the step ends with a host read).
class PhaseEvents {
 public:
  PhaseEvents();
  ~PhaseEvents();
  PhaseEvents(const PhaseEvents&) = delete;
  PhaseEvents& operator=(const PhaseEvents&) = delete;
  void begin(int phase);
  void end(int phase);
  /// Waits for the recorded events and adds their intervals to seconds(); forgets them.
  void collect();
  const std::array<double, kPhaseCount>& seconds() const { return sec_; }
  double stepSeconds() const { return stepSec_; }  // first begin to last end, summed per collect

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::array<double, kPhaseCount> sec_{};
  double stepSec_ = 0;
};

/// Seconds per call of the interaction launcher (wall pass + fluid pass kernels only, no sort,
/// pressure or reduction) on a device copy of the subdomain's current particles, timed with
/// cudaEvents over `calls` back-to-back launches after one untimed launch. Allocates its own
/// copy of the fields (freed on return); extraBytes gets the device bytes it took. With
/// fullBlockSeconds set, the same launches are timed again with the row trim of forEachNeighbour
/// off (the whole (2 reach + 1)^dim block of cells scanned), for the A/B ratio in one run.
double timeInteraction(const Subdomain& sd, const SolverOptions& opt, int calls, std::size_t& extraBytes,
                       double* fullBlockSeconds = nullptr);

/// The ceiling of the pair loop in float (docs/results/precision.md): a bare kernel of the solver's
/// shape on the subdomain's fluid (one thread per particle, the same cells and rows; float4
/// position+density and velocity+pressure, Wendland gradient, the symmetric pressure term,
/// artificial viscosity, continuity, the viscous-dt maximum), without what the solver adds
/// (density diffusion, shifting, walls, laminar viscosity, the double offsets). Seconds per launch
/// over `calls` back-to-back launches after an untimed one; pairs gets the pairs within the
/// support it evaluates per launch (counted once, untimed).
double timeBarePairLoop(const Subdomain& sd, int calls, std::uint64_t& pairs);

}  // namespace vrsph::bench::gpu
