// The `vrsph run`, `vrsph gencase` and `vrsph info` commands.
#pragma once
#include <optional>
#include <string>

namespace vrsph {

struct RunOptions {
  std::string caseFile;
  std::string outDir;
  std::string restartDir;         // empty: fresh start
  int threads = 0;                // 0: OpenMP default
  std::optional<double> timeMax;  // overrides the case's TimeMax
  std::optional<bool> lts;        // overrides <execution><lts active>: the run's uniform (off) or LTS twin
  std::optional<bool> midStepRefill;  // overrides the parameter VResMidStepRefill
  double checkpointEvery = 600;       // wall seconds between checkpoints (one is always written at the end)
  double wallLimit = 0;               // > 0: stop with a checkpoint before this many wall seconds
  double progressEvery = 5;           // wall seconds between progress lines
  bool quiet = false;
  bool gpu = false;         // the CUDA backend instead of the CPU one
  bool syncTiming = false;  // each phase's clock waits for the device (Driver::setSynchronousTiming)
  // A disordered start (case/LatticeJitter.h): fluid moved by up to jitter dp per axis; not on restart.
  double jitter = 0;
  unsigned jitterSeed = 1;
};

/// Exit codes: 0 done, 2 bad case, 3 unstable run, 4 I/O or internal error (or --gpu without a
/// usable CUDA device), 5 stopped at the wall limit, 128 + N stopped by signal N (SIGINT,
/// SIGTERM). A stopped run has written its checkpoint and run.json (status "stopped"): continue
/// it with --restart.
int runCommand(const RunOptions& o);
int gencaseCommand(const std::string& caseFile, const std::string& outDir);
int infoCommand();

}  // namespace vrsph
