#include "ForceOptions.h"

namespace vrsph::post {

void addForceOptions(CLI::App& cmd, ForceOptions& opt) {
  cmd.add_option("--from", opt.from, "Ignore rows with time < T0 (the transient)")->required();
  cmd.add_option("--body", opt.body, "Select rows whose body/mk column equals MK");
  CLI::Option* length = cmd.add_option("--length", opt.length, "Reference length L for St = f L / U");
  CLI::Option* velocity = cmd.add_option("--velocity", opt.velocity, "Reference velocity U for St = f L / U");
  length->needs(velocity);
  velocity->needs(length);
  cmd.add_option("--nseg", opt.nseg,
                 "Welch segment length (default: the whole window as one zero-padded Hann segment)");
  cmd.add_flag("--transverse-lift", opt.transverseLift,
               "Cl is the magnitude of the force across x, |(fy, fz)| / q (a sphere, whose wake plane has no "
               "fixed orientation); q from the fx and cd columns");
}

ForceAnalysis analyseForcesFile(const std::string& file, const ForceOptions& opt) {
  ForceAnalysis a;
  a.file = file;
  a.kept = trimBefore(readForcesFile(file, opt.body), opt.from);
  try {
    if (opt.transverseLift) a.kept = withTransverseLift(a.kept);
    a.stats = computeStats(a.kept, opt.length, opt.velocity, opt.nseg);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
  return a;
}

}  // namespace vrsph::post
