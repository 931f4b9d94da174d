// vrsph: command-line entry point.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/RunCommand.h"
#include "app/SolverSetup.h"
#include "app/ToVtkCommand.h"

int main(int argc, char** argv) {
  CLI::App app{"VRSPH: variable-resolution SPH with local time stepping"};
  app.require_subcommand(1);

  vrsph::RunOptions run;
  double timeMax = -1;
  CLI::App* runCmd = app.add_subcommand("run", "Run a case from its XML definition");
  runCmd->add_option("case", run.caseFile, "Case XML file")->required()->check(CLI::ExistingFile);
  runCmd->add_option("-o,--out", run.outDir, "Output folder")->required();
  runCmd->add_option("--threads", run.threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  runCmd->add_option("--timemax", timeMax, "Simulated time to reach (overrides TimeMax)")
      ->check(CLI::PositiveNumber);
  CLI::Option* restartOpt =
      runCmd->add_option("--restart", run.restartDir, "Continue from the checkpoint in this output folder")
          ->check(CLI::ExistingDirectory);
  runCmd->add_option("--checkpoint-every", run.checkpointEvery, "Wall seconds between checkpoints")
      ->check(CLI::PositiveNumber);
  runCmd
      ->add_option(
          "--wall-limit", run.wallLimit,
          "Stop with a checkpoint before this many wall seconds (exit code 5; continue with --restart)")
      ->check(CLI::PositiveNumber);
  runCmd->add_option("--progress-every", run.progressEvery, "Wall seconds between progress lines")
      ->check(CLI::PositiveNumber);
  runCmd->add_flag("-q,--quiet", run.quiet, "No progress on the console (the log still gets it)");
  runCmd->add_flag("--gpu", run.gpu, "Run on the CUDA GPU backend (see vrsph info)");
  runCmd->add_flag("--sync-timing", run.syncTiming,
                   "Each phase's clock waits for the GPU to finish it, so that run.json's per-subdomain wall "
                   "times are each subdomain's own (removes the overlap of host and device work)");
  runCmd
      ->add_option("--jitter", run.jitter,
                   "Start from a disordered lattice: move each fluid particle by a uniform random offset of "
                   "up to this fraction of its dp per axis (not with --restart)")
      ->check(CLI::Range(0.0, 0.5))
      ->excludes(restartOpt);  // a restart continues the checkpoint's particles
  runCmd->add_option("--jitter-seed", run.jitterSeed, "Seed of --jitter's random offsets (default 1)");
  std::string lts;
  runCmd
      ->add_option("--lts", lts,
                   "Local time stepping on or off (overrides <execution><lts active>; nothing else changes)")
      ->check(CLI::IsMember({"on", "off"}));
  std::string midStepRefill;
  runCmd
      ->add_option("--vres-midstep-refill", midStepRefill,
                   "Refill the variable-resolution buffers at every half step, interpolated in time toward a "
                   "partner ahead (overrides the parameter VResMidStepRefill)")
      ->check(CLI::IsMember({"on", "off"}));

  std::string genCase, genOut;
  CLI::App* genCmd = app.add_subcommand("gencase", "Write a case's initial particles for inspection");
  genCmd->add_option("case", genCase, "Case XML file")->required()->check(CLI::ExistingFile);
  genCmd->add_option("-o,--out", genOut, "Output folder")->required();

  std::string tovtkOut;
  CLI::App* tovtkCmd =
      app.add_subcommand("tovtk", "Convert a run's own .vrs snapshots to .vtp and parts.pvd (needs VTK)");
  tovtkCmd->add_option("out", tovtkOut, "Output folder of a run")->required()->check(CLI::ExistingDirectory);

  app.add_subcommand("info", "Build features and version");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help is 0; any command-line error is 1
  }
  if (runCmd->parsed()) {
    if (timeMax > 0) run.timeMax = timeMax;
    if (!lts.empty()) run.lts = lts == "on";
    if (!midStepRefill.empty()) run.midStepRefill = midStepRefill == "on";
    if (run.gpu) {
      const std::string why = vrsph::gpuUnavailableReason();
      if (!why.empty()) {
        std::cerr << "error: --gpu: " << why << "\n";
        return 4;
      }
    }
    return vrsph::runCommand(run);
  }
  if (genCmd->parsed()) return vrsph::gencaseCommand(genCase, genOut);
  if (tovtkCmd->parsed()) return vrsph::tovtkCommand(tovtkOut);
  return vrsph::infoCommand();
}
