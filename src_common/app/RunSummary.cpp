#include "app/RunSummary.h"

#include <algorithm>

namespace vrsph {

namespace {
nlohmann::json repeatJson(const StepRepeat& r) {
  return {{"global_step", r.globalStep},     {"time", r.time},
          {"subdomain", r.subdomain},        {"level", r.level},
          {"dt_in_use", r.dtInUse},          {"dt_stable", r.dtStable},
          {"ratio", r.dtInUse / r.dtStable}, {"checked_at", r.reachedTime}};
}

nlohmann::json repeatsJson(const std::vector<StepRepeat>& repeats) {
  nlohmann::json a = nlohmann::json::array();
  for (const StepRepeat& r : repeats) a.push_back(repeatJson(r));
  return a;
}
}  // namespace

nlohmann::json runSummaryJson(const CaseDef& c, const GeneratedCase& g, const DriverState& d,
                              const std::vector<std::size_t>& particlesPerSubdomain, const RunReport& r) {
  using nlohmann::json;
  const SimParams& p = g.root().params;
  json j;
  j["vrsph_version"] = VRSPH_VERSION;
  j["precision"] = kPrecisionName;  // docs/design.md, "Precision"
  j["status"] = r.status;
  if (!r.diagnosis.empty()) j["diagnosis"] = r.diagnosis;
  j["case"] = {{"name", c.name},
               {"file", c.file},
               {"dim", c.dim},
               {"dp", c.dp},
               {"h", p.h},
               {"speedsound", p.c0},
               {"b", p.B},
               {"rhop0", p.rho0},
               {"hswl", g.hswl},
               {"timemax", c.params.timeMax},
               {"timeout", c.params.timeOut}};
  std::size_t total = 0;
  for (std::size_t n : particlesPerSubdomain) total += n;
  j["particles"] = {{"initial_bound", g.boundCount()},
                    {"initial_fluid", g.fluidCount()},
                    {"final_total", total},
                    {"per_subdomain", particlesPerSubdomain}};
  const double meanDt = d.globalSteps > 0 ? d.dtSum / static_cast<double>(d.globalSteps) : 0;
  if (g.subdomains.size() > 1) {
    json sds = json::array();
    const auto at = [](const auto& v, std::size_t i) { return i < v.size() ? v[i] : 0; };
    for (std::size_t i = 0; i < g.subdomains.size(); ++i) {
      const SubdomainDef& s = g.subdomains[i];
      const double levelMean =
          d.globalSteps > 0 ? static_cast<double>(at(d.levelSum, i)) / static_cast<double>(d.globalSteps)
                            : 0.0;
      sds.push_back({{"index", s.index},
                     {"parent", s.parent},
                     {"dp", s.params.dp},
                     {"h", s.params.h},
                     {"particles", at(particlesPerSubdomain, i)},
                     {"local_steps", at(d.localSteps, i)},
                     {"level", {{"min", at(d.levelMin, i)}, {"max", at(d.levelMax, i)}, {"mean", levelMean}}},
                     {"wall_seconds", at(r.subdomainSeconds, i)}});
    }
    j["subdomains"] = sds;
  }
  // The seed's step measure N_step = sum_i Np_i Nstep_i / sum_i Np_i (particles at the end), and
  // the speed-up it promises against a uniform twin, estimated here by letting every subdomain take
  // the most local steps any took (`vrsph-post compare` takes the twin's own count instead).
  double np = 0, npSteps = 0;
  std::int64_t mostSteps = 0;
  for (std::size_t i = 0; i < particlesPerSubdomain.size() && i < d.localSteps.size(); ++i) {
    np += static_cast<double>(particlesPerSubdomain[i]);
    npSteps += static_cast<double>(particlesPerSubdomain[i]) * static_cast<double>(d.localSteps[i]);
    mostSteps = std::max(mostSteps, d.localSteps[i]);
  }
  const double nStep = np > 0 ? npSteps / np : 0.0;
  j["lts"] = {{"active", c.lts.active},
              {"level_rule", c.lts.rule == LevelRule::Round ? "round" : "floor"},
              {"max_level_diff", c.lts.maxLevelDiff},
              {"repeat_margin", c.lts.repeatMargin},
              {"repeated_global_steps", d.repeats},
              {"keep_state_seconds", r.keepSeconds},
              {"repeated_attempt_seconds", r.repeatSeconds},
              {"repeats_first", repeatsJson(r.repeatsFirst)},
              {"guard_peak", r.guardPeak ? repeatJson(*r.guardPeak) : nlohmann::json(nullptr)},
              {"n_step", nStep},
              {"theoretical_speedup_estimate", nStep > 0 ? static_cast<double>(mostSteps) / nStep : 0.0}};
  j["steps"] = {{"global", d.globalSteps}, {"per_subdomain", d.localSteps}, {"simulated_time", d.time}};
  j["dt"] = {{"min", d.globalSteps > 0 ? d.dtMinSeen : 0.0},
             {"max", d.dtMaxSeen},
             {"mean", meanDt},
             {"dtmin_hits", d.dtMinHits}};
  json phases;
  for (int i = 0; i < kPhaseCount; ++i) phases[phaseName(static_cast<Phase>(i))] = r.phaseSeconds[i];
  phases["output"] = r.outputSeconds;
  j["wall_seconds"] = {{"total", r.wallSeconds}, {"per_phase", phases}};
  j["throughput"] = {
      {"particle_steps", r.particleSteps},
      {"particle_steps_per_second", r.wallSeconds > 0 ? r.particleSteps / r.wallSeconds : 0.0}};
  j["frames_written"] = r.framesWritten;
  json ex = {{"total", r.excludedTotal}, {"by_reason", r.excludedByReason}};
  json list = json::array();
  for (const ExcludedParticle& e : r.excludedFirst)
    list.push_back({{"id", e.id},
                    {"mk", e.mk},
                    {"subdomain", e.subdomain},
                    {"time", e.time},
                    {"reason", e.reason},
                    {"pos", {e.pos.x, e.pos.y, e.pos.z}},
                    {"vel", {e.vel.x, e.vel.y, e.vel.z}},
                    {"rhop", e.rho}});
  ex["first"] = list;
  j["excluded"] = ex;
  if (!c.inout.empty()) j["open_boundaries"] = {{"created", r.openCreated}, {"removed", r.openRemoved}};
  if (!r.interfaces.is_null()) {
    j["interfaces"] = r.interfaces;
    j["vres"] = {{"order", c.vres.order}, {"midstep_refill", c.vres.midStepRefill}};
    j["fluid_mass"] = {{"start", r.fluidMassStart},
                       {"end", r.fluidMassEnd},
                       {"relative_drift",
                        r.fluidMassStart > 0 ? (r.fluidMassEnd - r.fluidMassStart) / r.fluidMassStart : 0.0}};
  }
  if (r.jitter > 0) j["start"] = {{"jitter", r.jitter}, {"jitter_seed", r.jitterSeed}};
  j["warnings"] = r.warnings;
  if (r.restartedFromStep >= 0) j["restarted_from_step"] = r.restartedFromStep;
  return j;
}

}  // namespace vrsph
