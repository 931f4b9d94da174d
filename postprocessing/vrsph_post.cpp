// vrsph-post: post-processing of VRSPH output files (stands apart from the solver library).
//
//   vrsph-post forces FILE --from T0 [--body MK] [--length L --velocity U] [--nseg N]
//                          [--json OUT.json] [--psd OUT.csv]
//   vrsph-post compare A.csv B.csv --from T0 [--labels A,B] [--body MK] [--length L --velocity U]
//                          [--nseg N] [--json OUT.json] [--csv OUT.csv]
//   vrsph-post compare RUN_A RUN_B --from T0 [the same options] [--md OUT.md]
//   vrsph-post probes FILE --from T0 [--probe NAME] [--csv OUT.csv] [--json OUT.json]
//
// forces prints JSON statistics of the drag and lift coefficients for time >= T0:
//   cd_mean, cd_rms, cl_mean, cl_rms  (rms = root mean square of the fluctuation about the mean)
//   cl_amplitude                      (half the mean peak-to-peak of Cl: (mean of local maxima -
//                                      mean of local minima) / 2)
//   st_frequency                      (Hz: peak of the PSD of Cl, parabolic on the log-PSD; the
//                                      whole window as one zero-padded Hann segment, or Welch with
//                                      --nseg; psd.frequency_resolution beside it)
//   st                                (st_frequency * L / U, only with --length and --velocity)
// compare prints the same quantities of two runs side by side with (B-A)/A in %. Given two run
// folders it compares their forces.csv and probes.csv (where both have them) and their run.json:
// particles, steps, N_step, fluid mass drift, wall time, and the speed-ups of B over A
// (RunComparison.h), as a Markdown table.
// probes prints, per probe, the extremes along it of the time mean and rms of vx, vy, vz, p, rho;
// --csv writes one row per point.
// Exit codes: 0 success, 1 other failure (e.g. unwritable output), 2 bad input (unreadable file,
// missing column, malformed row, too few samples), CLI11's own (e.g. 114) for a bad command line.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ForceComparison.h"
#include "ForceOptions.h"
#include "ForceReport.h"
#include "ProbeSeries.h"
#include "ProbeStats.h"
#include "RunComparison.h"
#include "Spectrum.h"

namespace vrsph::post {
namespace {

// Writes through `write` to `path`, failing loudly rather than leaving a truncated file unnoticed.
template <class Write>
void writeFile(const std::string& path, Write write) {
  std::ofstream out(path);
  write(out);
  if (!out) throw std::runtime_error("cannot write " + path);
}

void writeJson(const std::string& path, const nlohmann::ordered_json& j) {
  writeFile(path, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

struct ForcesCommand {
  std::string file;
  ForceOptions opt;
  std::string jsonOut, psdOut;

  int run() const {
    const ForceAnalysis a = analyseForcesFile(file, opt);
    nlohmann::ordered_json j;
    j["file"] = file;
    if (opt.body) j["body"] = *opt.body;
    j["from"] = opt.from;
    j.update(statsJson(a.stats));
    std::cout << j.dump(2) << "\n";
    if (!jsonOut.empty()) writeJson(jsonOut, j);
    if (!psdOut.empty()) {
      const Psd psd = opt.nseg == 0 ? paddedPeriodogram(resampleUniform(a.kept.time, a.kept.cl))
                                    : welchPsd(a.kept.time, a.kept.cl, opt.nseg);
      writeFile(psdOut, [&](std::ostream& out) { writeNormalisedPsd(out, psd); });
    }
    return 0;
  }
};

struct CompareCommand {
  std::vector<std::string> files;
  std::vector<std::string> labels{"A", "B"};
  ForceOptions opt;
  std::string jsonOut, csvOut, mdOut;

  int run() const {
    const bool dirA = std::filesystem::is_directory(files[0]), dirB = std::filesystem::is_directory(files[1]);
    if (dirA != dirB)
      throw InputError("compare takes two forces CSVs or two run folders, not one of each: " + files[0] +
                       ", " + files[1]);
    if (dirA) return runFolders();
    if (!mdOut.empty()) throw InputError("--md is for two run folders");
    const ForceAnalysis a = analyseForcesFile(files[0], opt);
    const ForceAnalysis b = analyseForcesFile(files[1], opt);
    const ForceComparison cmp({labels[0], labels[1]}, {files[0], files[1]}, {a.stats, b.stats});
    std::cout << cmp.table();
    writeComparisonJson(cmp.json());
    if (!csvOut.empty()) writeFile(csvOut, [&](std::ostream& out) { cmp.writeCsv(out); });
    return 0;
  }

  /// --json: the options' window and body, then the comparison.
  void writeComparisonJson(const nlohmann::ordered_json& body) const {
    if (jsonOut.empty()) return;
    nlohmann::ordered_json j;
    j["from"] = opt.from;
    if (opt.body) j["body"] = *opt.body;
    j.update(body);
    writeJson(jsonOut, j);
  }

  int runFolders() const {
    const RunComparison cmp({files[0], files[1]}, {labels[0], labels[1]}, opt);
    const std::string md = cmp.markdown();
    std::cout << md;
    if (!mdOut.empty()) writeFile(mdOut, [&](std::ostream& out) { out << md; });
    writeComparisonJson(cmp.json());
    if (!csvOut.empty())
      writeFile(csvOut, [&](std::ostream& out) {
        out << "section,quantity," << labels[0] << "," << labels[1] << ",rel_diff_percent\n";
        out.precision(10);
        for (const auto& [section, r] : cmp.rows()) {
          out << section << "," << r.quantity << "," << r.a << "," << r.b << ",";
          if (r.relDiffPercent) out << *r.relDiffPercent;
          out << "\n";
        }
      });
    return 0;
  }
};

struct ProbesCommand {
  std::string file;
  double from = 0.0;
  std::optional<std::string> probe;
  std::string csvOut, jsonOut;

  int run() const {
    const std::vector<ProbePointStats> stats = computeProbeStats(readProbesFile(file, probe), from);
    if (stats.empty()) throw InputError(file + ": no rows with time >= " + std::to_string(from));
    std::cout << probeSummary(stats);
    if (!csvOut.empty()) writeFile(csvOut, [&](std::ostream& out) { writeProbeStatsCsv(out, stats); });
    if (!jsonOut.empty()) {
      nlohmann::ordered_json j;
      j["file"] = file;
      j["from"] = from;
      j.update(probeStatsJson(stats));
      writeJson(jsonOut, j);
    }
    return 0;
  }
};

}  // namespace
}  // namespace vrsph::post

int main(int argc, char** argv) {
  using namespace vrsph::post;
  CLI::App app{"vrsph-post: post-processing of VRSPH output files"};
  app.require_subcommand(1);

  ForcesCommand forces;
  CLI::App* forcesCmd = app.add_subcommand("forces", "Statistics and Strouhal frequency of a forces CSV");
  forcesCmd->add_option("file", forces.file, "Forces CSV (header with time,fx,fy,fz,cd,cl)")->required();
  addForceOptions(*forcesCmd, forces.opt);
  forcesCmd->add_option("--json", forces.jsonOut, "Also write the JSON to this file");
  forcesCmd->add_option("--psd", forces.psdOut, "Write the Cl PSD (frequency, psd / max) as CSV");

  CompareCommand compare;
  CLI::App* compareCmd = app.add_subcommand("compare", "Force statistics of two runs side by side");
  compareCmd->add_option("files", compare.files, "Forces CSVs A and B, or run folders A and B")
      ->required()
      ->expected(2);
  addForceOptions(*compareCmd, compare.opt);
  compareCmd->add_option("--labels", compare.labels, "Column names for A and B (default A,B)")
      ->delimiter(',')
      ->expected(2);
  compareCmd->add_option("--json", compare.jsonOut, "Write the comparison as JSON");
  compareCmd->add_option("--csv", compare.csvOut, "Write the comparison as CSV");
  compareCmd->add_option("--md", compare.mdOut, "Run folders: write the Markdown table to this file");

  ProbesCommand probes;
  CLI::App* probesCmd = app.add_subcommand("probes", "Time mean and rms of each probe point of probes.csv");
  probesCmd->add_option("file", probes.file, "probes.csv (time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard)")
      ->required();
  probesCmd->add_option("--from", probes.from, "Ignore rows with time < T0 (the transient)")->required();
  probesCmd->add_option("--probe", probes.probe, "Only the probe named NAME");
  probesCmd->add_option("--csv", probes.csvOut, "Write the per-point table as CSV");
  probesCmd->add_option("--json", probes.jsonOut, "Write the per-point table as JSON");

  CLI11_PARSE(app, argc, argv);
  try {
    if (forcesCmd->parsed()) return forces.run();
    if (compareCmd->parsed()) return compare.run();
    if (probesCmd->parsed()) return probes.run();
  } catch (const InputError& e) {
    std::cerr << "vrsph-post: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vrsph-post: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
