// vrsph-post: post-processing of VRSPH output files (stands apart from the solver library).
//
//   vrsph-post forces FILE --from T0 [--body MK] [--length L --velocity U] [--nseg N]
//                          [--json OUT.json] [--psd OUT.csv]
//
// Prints JSON statistics of the drag and lift coefficients for time >= T0:
//   cd_mean, cd_rms, cl_mean, cl_rms  (rms = root mean square of the fluctuation about the mean)
//   cl_amplitude                      (half the mean peak-to-peak of Cl: (mean of local maxima -
//                                      mean of local minima) / 2)
//   st_frequency                      (Hz: peak of the Welch PSD of Cl, parabolic on the log-PSD)
//   st                                (st_frequency * L / U, only with --length and --velocity)
// Exit codes: 0 success, 2 bad input (unreadable file, missing column, malformed row, too few samples).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ForceSeries.h"
#include "Spectrum.h"

namespace vrsph::post {
namespace {

struct ForcesOptions {
  std::string file;
  double from = 0.0;
  std::string body;
  double length = 0.0, velocity = 0.0;
  std::size_t nseg = 0;
  std::string jsonOut, psdOut;
};

int runForces(const ForcesOptions& opt, bool haveBody, bool haveLength, bool haveVelocity) {
  const std::optional<std::string> body = haveBody ? std::optional<std::string>(opt.body) : std::nullopt;
  const ForceSeries all = readForcesFile(opt.file, body);
  const ForceSeries kept = trimBefore(all, opt.from);
  std::optional<double> length, velocity;
  if (haveLength && haveVelocity) {
    length = opt.length;
    velocity = opt.velocity;
  }
  ForceStats st;
  try {
    st = computeStats(kept, length, velocity, opt.nseg);
  } catch (const InputError& e) {
    throw InputError(opt.file + ": " + e.what());
  }

  nlohmann::ordered_json j;
  j["file"] = opt.file;
  if (body) j["body"] = *body;
  j["from"] = opt.from;
  j["samples"] = st.samples;
  j["t_start"] = st.tStart;
  j["t_end"] = st.tEnd;
  j["cd_mean"] = st.cdMean;
  j["cd_rms"] = st.cdRms;
  j["cl_mean"] = st.clMean;
  j["cl_rms"] = st.clRms;
  j["cl_amplitude"] = st.clAmplitude;
  j["st_frequency"] = st.stFrequency;
  if (st.st) j["st"] = *st.st;
  j["psd"] = {{"dt", st.dt}, {"segment_length", st.segmentLength}, {"segments", st.segmentCount}};
  const std::string text = j.dump(2);
  std::cout << text << "\n";
  if (!opt.jsonOut.empty()) {
    std::ofstream out(opt.jsonOut);
    out << text << "\n";
    if (!out) throw std::runtime_error("cannot write " + opt.jsonOut);
  }
  if (!opt.psdOut.empty()) {
    const Psd psd = welchPsd(kept.time, kept.cl, opt.nseg);
    const double peak = *std::max_element(psd.power.begin(), psd.power.end());
    std::ofstream out(opt.psdOut);
    out << "frequency,psd\n" << std::setprecision(10);
    for (std::size_t k = 0; k < psd.power.size(); ++k) {
      out << psd.frequency[k] << "," << (peak > 0.0 ? psd.power[k] / peak : 0.0) << "\n";
    }
    if (!out) throw std::runtime_error("cannot write " + opt.psdOut);
  }
  return 0;
}

}  // namespace
}  // namespace vrsph::post

int main(int argc, char** argv) {
  using namespace vrsph::post;
  CLI::App app{"vrsph-post: post-processing of VRSPH output files"};
  app.require_subcommand(1);

  ForcesOptions opt;
  CLI::App* forces = app.add_subcommand("forces", "Statistics and Strouhal frequency of a forces CSV");
  forces->add_option("file", opt.file, "Forces CSV (header with time,fx,fy,fz,cd,cl)")->required();
  forces->add_option("--from", opt.from, "Ignore rows with time < T0 (the transient)")->required();
  CLI::Option* bodyOpt = forces->add_option("--body", opt.body, "Select rows whose body/mk column equals MK");
  CLI::Option* lengthOpt = forces->add_option("--length", opt.length, "Reference length L for St = f L / U");
  CLI::Option* velocityOpt =
      forces->add_option("--velocity", opt.velocity, "Reference velocity U for St = f L / U");
  forces->add_option("--nseg", opt.nseg,
                     "Welch segment length (default: largest power of two <= n/4, >= 64)");
  forces->add_option("--json", opt.jsonOut, "Also write the JSON to this file");
  forces->add_option("--psd", opt.psdOut, "Write the Cl PSD (frequency, psd / max) as CSV");
  lengthOpt->needs(velocityOpt);
  velocityOpt->needs(lengthOpt);

  CLI11_PARSE(app, argc, argv);
  try {
    if (forces->parsed()) {
      return runForces(opt, bodyOpt->count() > 0, lengthOpt->count() > 0, velocityOpt->count() > 0);
    }
  } catch (const InputError& e) {
    std::cerr << "vrsph-post: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vrsph-post: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
