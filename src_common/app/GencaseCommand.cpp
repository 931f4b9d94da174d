// `vrsph gencase`: the initial particles of a case, for inspection before a run.
#include <omp.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/RunCommand.h"
#include "app/SolverSetup.h"
#include "case/CaseError.h"
#include "case/ParticleGenerator.h"
#include "case/XmlCaseReader.h"
#include "core/SnapshotData.h"
#include "io/AtomicFile.h"
#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"
#include "physics/Eos.h"
#include "physics/VresZone.h"

namespace vrsph {

int gencaseCommand(const std::string& caseFile, const std::string& outDir) {
  std::vector<std::string> readerWarnings;  // printed before a generation error too
  try {
    const CaseDef c = readCaseXml(caseFile);
    readerWarnings = c.warnings;
    const GeneratedCase g = generateCase(c);
    for (const std::string& w : g.warnings) std::cerr << "warning: " << w << "\n";
    std::filesystem::create_directories(outDir);
    nlohmann::json subdomains = nlohmann::json::array();
    std::vector<std::string> files;
    for (const SubdomainDef& sd : g.subdomains) {
      const ParticleSet& ps = sd.particles;
      const SimParams& p = sd.params;
      SnapshotData s;
      s.subdomain = sd.index;
      s.pos = ps.pos;
      s.vel = ps.vel;
      s.rho = ps.rho;
      s.mk = ps.mk;
      s.id = ps.id;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        s.type.push_back(static_cast<std::uint8_t>(ps.type(i)));
        s.press.push_back(taitPressure(ps.rho[i], p.rho0, p.B, p.gamma));
      }
      // One file per subdomain; the root keeps the single-resolution name.
      const std::string stem =
          outDir + "/" + c.name + "_gencase" + (sd.index > 0 ? "_sd" + std::to_string(sd.index) : "");
      const std::string file = stem + (vtkAvailable() ? ".vtp" : ".vrs");
      if (vtkAvailable())
        writeVtkParticles(file, s);
      else
        writeSnapshot(file, s);
      files.push_back(file);
      nlohmann::json entry = {
          {"index", sd.index},
          {"parent", sd.parent},
          {"dp", p.dp},
          {"h", p.h},
          {"particles", {{"bound", ps.nBound}, {"fluid", ps.nFluid()}, {"total", ps.size()}}},
          {"grid_min", {p.gridMin.x, p.gridMin.y, p.gridMin.z}},
          {"grid_max", {p.gridMax.x, p.gridMax.y, p.gridMax.z}},
          {"file", file}};
      if (!sd.interfaces.empty()) {
        // What the interfaces cost: the fluid-array particles in the subdomain's own region, in its
        // buffers (interpolated, not integrated) and in their fixed margins, by the run's own rule.
        std::vector<std::uint8_t> roles(ps.nFluid(), 0);
        vresAssignRoles(sd.interfaces.data(), static_cast<int>(sd.interfaces.size()), c.dim,
                        ps.pos.data() + ps.nBound, roles.data(), roles.size());
        std::size_t count[3] = {0, 0, 0};
        for (std::uint8_t r : roles) ++count[r == 0 ? 0 : isVresMarginRole(r) ? 2 : 1];
        entry["vres_roles"] = {{"fluid", count[0]}, {"buffer", count[1]}, {"margin", count[2]}};
      }
      subdomains.push_back(entry);
    }
    const SimParams& p = g.root().params;
    nlohmann::json j = {
        {"case", c.name},
        {"dim", c.dim},
        {"dp", c.dp},
        {"particles", {{"bound", g.boundCount()}, {"fluid", g.fluidCount()}, {"total", g.particleCount()}}},
        {"h", p.h},
        {"speedsound", p.c0},
        {"speedsystem", g.speedSystem},
        {"hswl", g.hswl},
        {"b", p.B},
        {"massfluid", p.massFluid},
        {"massbound", p.massBound},
        {"domain_min", {p.domainMin.x, p.domainMin.y, p.domainMin.z}},
        {"domain_max", {p.domainMax.x, p.domainMax.y, p.domainMax.z}},
        {"periodic", {p.periodic[0] != 0, p.periodic[1] != 0, p.periodic[2] != 0}},
        {"file", files.front()},
        {"warnings", g.warnings}};
    if (g.subdomains.size() > 1) j["subdomains"] = subdomains;
    writeTextAtomically(outDir + "/gencase.json", j.dump(2) + "\n");
    std::cout << j.dump(2) << "\n";
    return 0;
  } catch (const CaseError& e) {
    for (const std::string& w : e.warnings().empty() ? readerWarnings : e.warnings())
      std::cerr << "warning: " << w << "\n";
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  }
}

int infoCommand() {
  std::cout << "VRSPH " << VRSPH_VERSION << "\n"
            << "  precision:      " << kPrecisionName
            << (sizeof(freal) == 8 ? " (fields and pair terms double)"
                                   : " (fields and pair terms float, positions double)")
            << "\n"
            << "  OpenMP threads: " << omp_get_max_threads() << "\n"
            << "  VTK output:     " << (vtkAvailable() ? "yes (.vtp + .pvd)" : "no (own .vrs snapshots)")
            << "\n"
            << "  GPU backend:    " << gpuBackendStatus() << "\n";
  return 0;
}

}  // namespace vrsph
