#include "RunComparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "InputError.h"
#include "ProbeSeries.h"
#include "ProbeStats.h"

namespace vrsph::post {
namespace {

using Json = nlohmann::json;

Json readRunJson(const std::string& dir) {
  const std::string path = dir + "/run.json";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (is " + dir + " a VRSPH run folder?)");
  try {
    return Json::parse(in);
  } catch (const Json::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
}

/// A number at a path of keys, or an InputError naming the file and the key.
double number(const Json& j, std::initializer_list<const char*> keys, const std::string& file) {
  const Json* at = &j;
  std::string name;
  for (const char* k : keys) {
    name += (name.empty() ? "" : ".") + std::string(k);
    if (!at->is_object() || !at->contains(k)) throw InputError(file + ": no '" + name + "'");
    at = &(*at)[k];
  }
  if (!at->is_number()) throw InputError(file + ": '" + name + "' is not a number");
  return at->get<double>();
}

struct RunFacts {
  std::vector<double> particles, localSteps, wall;  // per subdomain
  std::vector<int> parent;                           // per subdomain; -1 for the root
  double solverSeconds = 0, vrSeconds = 0, globalSteps = 0, particlesFinal = 0;
  std::optional<double> massDrift, repeats;
};

RunFacts facts(const Json& j, const std::string& file) {
  RunFacts f;
  if (!j.contains("wall_seconds") || !j["wall_seconds"].contains("per_phase"))
    throw InputError(file + ": no 'wall_seconds.per_phase'");
  for (const auto& [phase, seconds] : j["wall_seconds"]["per_phase"].items()) {
    if (phase != "output") f.solverSeconds += seconds.get<double>();
    if (phase == "VR") f.vrSeconds = seconds.get<double>();
  }
  f.globalSteps = number(j, {"steps", "global"}, file);
  f.particlesFinal = number(j, {"particles", "final_total"}, file);
  if (j.contains("subdomains")) {
    for (const Json& s : j["subdomains"]) {
      f.particles.push_back(number(s, {"particles"}, file));
      f.localSteps.push_back(number(s, {"local_steps"}, file));
      f.wall.push_back(number(s, {"wall_seconds"}, file));
      f.parent.push_back(s.contains("parent") ? static_cast<int>(number(s, {"parent"}, file)) : -1);
    }
  } else {  // one resolution: one subdomain, its steps the global ones
    f.particles = {f.particlesFinal};
    f.localSteps = {f.globalSteps};
    f.wall = {f.solverSeconds};
    f.parent = {-1};
  }
  if (j.contains("fluid_mass")) f.massDrift = number(j, {"fluid_mass", "relative_drift"}, file);
  if (j.contains("lts") && j["lts"].contains("repeated_global_steps"))
    f.repeats = number(j, {"lts", "repeated_global_steps"}, file);
  return f;
}

double nStep(const RunFacts& f) {
  double np = 0, npSteps = 0;
  for (std::size_t i = 0; i < f.particles.size(); ++i)
    np += f.particles[i], npSteps += f.particles[i] * f.localSteps[i];
  return np > 0 ? npSteps / np : 0;
}

RunSpeedup speedupOf(const RunFacts& a, const RunFacts& b) {
  RunSpeedup s;
  s.measured = b.solverSeconds > 0 ? a.solverSeconds / b.solverSeconds : 0;
  s.theoretical = nStep(b) > 0 ? nStep(a) / nStep(b) : 0;
  const std::size_t n = a.localSteps.size();
  double costA = a.vrSeconds, costB = 0;
  // VR: each parent-child interface exchanges once per step of its finer side (the child), all
  // interfaces weighted alike.
  double exchangesA = 0, exchangesB = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = a.localSteps[i] > 0 ? a.wall[i] / a.localSteps[i] : 0;
    costA += a.localSteps[i] * t;
    costB += b.localSteps[i] * t;
    if (a.parent[i] >= 0) exchangesA += a.localSteps[i], exchangesB += b.localSteps[i];
  }
  if (exchangesA > 0) costB += a.vrSeconds * exchangesB / exchangesA;
  s.achievable = costB > 0 ? costA / costB : 0;
  return s;
}

ComparisonRow makeRow(const std::string& q, double a, double b, bool relative = true) {
  ComparisonRow r{q, a, b, std::nullopt};
  if (relative && a != 0) r.relDiffPercent = 100 * (b - a) / a;
  return r;
}

}  // namespace

RunComparison::RunComparison(std::array<std::string, 2> dirs, std::array<std::string, 2> labels,
                             const ForceOptions& opt)
    : dirs_(std::move(dirs)), labels_(std::move(labels)) {
  const std::array<Json, 2> run{readRunJson(dirs_[0]), readRunJson(dirs_[1])};
  const std::array<RunFacts, 2> f{facts(run[0], dirs_[0] + "/run.json"),
                                  facts(run[1], dirs_[1] + "/run.json")};
  if (f[0].localSteps.size() != f[1].localSteps.size())
    throw InputError(dirs_[0] + " and " + dirs_[1] + ": runs of different cases (" +
                     std::to_string(f[0].localSteps.size()) + " and " +
                     std::to_string(f[1].localSteps.size()) + " subdomains)");
  const auto both = [&](const char* name) {
    const bool a = std::filesystem::exists(dirs_[0] + "/" + name),
               b = std::filesystem::exists(dirs_[1] + "/" + name);
    if (a != b) notes_.push_back(std::string(name) + " in " + (a ? dirs_[0] : dirs_[1]) + " only: left out");
    return a && b;
  };

  if (both("forces.csv")) {
    const std::array<ForceAnalysis, 2> fa{analyseForcesFile(dirs_[0] + "/forces.csv", opt),
                                          analyseForcesFile(dirs_[1] + "/forces.csv", opt)};
    const ForceComparison fc(labels_, {fa[0].file, fa[1].file}, {fa[0].stats, fa[1].stats});
    for (const ComparisonRow& r : fc.rows()) rows_.emplace_back("forces", r);
  }

  if (both("probes.csv")) {
    const std::array<std::vector<ProbePointStats>, 2> ps{
        computeProbeStats(readProbesFile(dirs_[0] + "/probes.csv"), opt.from),
        computeProbeStats(readProbesFile(dirs_[1] + "/probes.csv"), opt.from)};
    // Per probe and field: the mean over its points of the time mean and of the rms.
    std::vector<std::string> names;
    for (const ProbePointStats& p : ps[0])
      if (std::find(names.begin(), names.end(), p.probe) == names.end()) names.push_back(p.probe);
    for (const std::string& name : names) {
      std::array<std::vector<const ProbePointStats*>, 2> pts;
      for (int k = 0; k < 2; ++k)
        for (const ProbePointStats& p : ps[k])
          if (p.probe == name) pts[k].push_back(&p);
      if (pts[0].size() != pts[1].size()) {
        notes_.push_back("probe " + name + ": " + std::to_string(pts[0].size()) + " and " +
                         std::to_string(pts[1].size()) + " points: left out");
        continue;
      }
      for (std::size_t fi = 0; fi < kProbeFields.size(); ++fi) {
        std::array<double, 2> mean{0, 0}, rms{0, 0};
        std::size_t n = 0;
        for (std::size_t i = 0; i < pts[0].size(); ++i) {
          const FieldStats &a = pts[0][i]->fields[fi], &b = pts[1][i]->fields[fi];
          if (!std::isfinite(a.mean) || !std::isfinite(b.mean)) continue;
          mean[0] += a.mean, mean[1] += b.mean, rms[0] += a.rms, rms[1] += b.rms, ++n;
        }
        if (n == 0 || (mean[0] == 0 && mean[1] == 0 && rms[0] == 0 && rms[1] == 0))
          continue;  // e.g. vy in 2D
        const std::string q = "probe " + name + " " + kProbeFields[fi];
        rows_.emplace_back("probes", makeRow(q + " mean", mean[0] / n, mean[1] / n));
        rows_.emplace_back("probes", makeRow(q + " rms", rms[0] / n, rms[1] / n));
      }
    }
  }

  rows_.emplace_back("run", makeRow("particles_final", f[0].particlesFinal, f[1].particlesFinal));
  rows_.emplace_back("run", makeRow("global_steps", f[0].globalSteps, f[1].globalSteps));
  for (std::size_t i = 0; i < f[0].localSteps.size(); ++i)
    rows_.emplace_back("run",
                       makeRow("local_steps_" + std::to_string(i), f[0].localSteps[i], f[1].localSteps[i]));
  rows_.emplace_back("run", makeRow("n_step", nStep(f[0]), nStep(f[1])));
  if (f[0].massDrift && f[1].massDrift)  // a difference of drifts in per cent of a drift says little
    rows_.emplace_back("run", makeRow("fluid_mass_drift", *f[0].massDrift, *f[1].massDrift, false));
  if (f[0].repeats && f[1].repeats)
    rows_.emplace_back("run", makeRow("repeated_global_steps", *f[0].repeats, *f[1].repeats, false));
  rows_.emplace_back("run", makeRow("solver_wall_seconds", f[0].solverSeconds, f[1].solverSeconds));
  rows_.emplace_back("run", makeRow("vr_seconds", f[0].vrSeconds, f[1].vrSeconds));
  speedup_ = speedupOf(f[0], f[1]);
}

const ComparisonRow& RunComparison::row(const std::string& quantity) const {
  for (const auto& [section, r] : rows_)
    if (r.quantity == quantity) return r;
  throw std::out_of_range("no comparison row '" + quantity + "'");
}

std::string RunComparison::markdown() const {
  std::ostringstream out;
  out << "A (" << labels_[0] << "): " << dirs_[0] << "  \nB (" << labels_[1] << "): " << dirs_[1] << "\n";
  std::string section;
  for (const auto& [sec, r] : rows_) {
    if (sec != section) {
      section = sec;
      out << "\n### " << section << "\n\n| quantity | " << labels_[0] << " | " << labels_[1]
          << " | (B-A)/A % |\n|---|---|---|---|\n";
    }
    char diff[32] = "";
    if (r.relDiffPercent) std::snprintf(diff, sizeof diff, "%+.3f", *r.relDiffPercent);
    out << "| " << r.quantity << " | " << formatNumber(r.a) << " | " << formatNumber(r.b) << " | " << diff
        << " |\n";
  }
  const RunSpeedup& s = speedup_;
  char line[300];
  std::snprintf(
      line, sizeof line,
      "\nSpeed-up of B over A: measured %.3f, theoretical (N_step) %.3f, achievable %.3f; measured / "
      "achievable %.3f, measured / theoretical %.3f\n",
      s.measured, s.theoretical, s.achievable, s.achievable > 0 ? s.measured / s.achievable : 0.0,
      s.theoretical > 0 ? s.measured / s.theoretical : 0.0);
  out << line;
  for (const std::string& n : notes_) out << "\nNote: " << n << "\n";
  return out.str();
}

nlohmann::ordered_json RunComparison::json() const {
  nlohmann::ordered_json j;
  j["runs"] = {{{"label", labels_[0]}, {"dir", dirs_[0]}}, {{"label", labels_[1]}, {"dir", dirs_[1]}}};
  nlohmann::ordered_json sections = nlohmann::ordered_json::object();
  for (const auto& [sec, r] : rows_) {
    sections[sec].push_back({{"quantity", r.quantity},
                             {"a", r.a},
                             {"b", r.b},
                             {"rel_diff_percent", r.relDiffPercent ? nlohmann::ordered_json(*r.relDiffPercent)
                                                                   : nlohmann::ordered_json(nullptr)}});
  }
  j["sections"] = sections;
  j["speedup"] = {{"measured", speedup_.measured},
                  {"theoretical", speedup_.theoretical},
                  {"achievable", speedup_.achievable}};
  j["notes"] = notes_;
  return j;
}

}  // namespace vrsph::post
