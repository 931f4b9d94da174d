// Test helper: a case read from XML, adjusted in code, run in-process on the CPU backend.
#pragma once
#include <cstdlib>
#include <functional>
#include <string>

#include "app/SolverSetup.h"
#include "case/LatticeJitter.h"
#include "case/ParticleGenerator.h"
#include "case/XmlCaseReader.h"
#include "core/SnapshotData.h"

namespace vrsph::test {

/// A file of the source tree. The environment's VRSPH_SOURCE_DIR, where set, replaces the tree the
/// test was built from: programs packed here (tools/pack-device-binaries.sh) run in the copy of the
/// checkout on the GPU machine.
inline std::string sourcePath(const std::string& rel) {
  const char* dir = std::getenv("VRSPH_SOURCE_DIR");
  return std::string(dir != nullptr && *dir != '\0' ? dir : VRSPH_SOURCE_DIR) + "/" + rel;
}

/// VRSPH_TEST_BACKEND=gpu runs the physics tests on the CUDA backend (on the GPU machine):
/// the same assertions, the same tolerances.
inline bool testOnGpu() {
  const char* b = std::getenv("VRSPH_TEST_BACKEND");
  return b != nullptr && std::string(b) == "gpu";
}

struct Sim {
  CaseDef c;
  GeneratedCase g;
  Solver solver;

  Subdomain& sd() { return *solver.subdomains.front(); }
  double time() const { return solver.driver->time(); }
  SnapshotData snap() { return sd().snapshot(time(), solver.driver->globalSteps()); }
  /// Advances to t (the step that crosses t is the last).
  void runTo(double t) {
    while (solver.driver->time() < t) solver.driver->advance();
  }
  /// Calls f after every global step until t.
  void runTo(double t, const std::function<void(Sim&)>& f) {
    while (solver.driver->time() < t) {
      solver.driver->advance();
      f(*this);
    }
  }
};

/// Reads the case, lets adjust() change it (resolution, options), generates, lets generated()
/// change the particles, and builds.
inline Sim makeSim(const std::string& xml, const std::function<void(CaseDef&)>& adjust = {},
                   const std::function<void(GeneratedCase&)>& generated = {}) {
  Sim s;
  s.c = readCaseXml(sourcePath(xml));
  if (adjust) adjust(s.c);
  s.g = generateCase(s.c);
  if (generated) generated(s.g);
  s.solver = testOnGpu() ? makeGpuSolver(s.c, s.g) : makeCpuSolver(s.c, s.g);
  return s;
}

}  // namespace vrsph::test
