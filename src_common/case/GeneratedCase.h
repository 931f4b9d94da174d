// A case turned into particles plus the constants the solver needs: a list of subdomains, one
// per resolution (docs/design.md, variable resolution). A single-resolution case is a list of one.
#pragma once
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/ParticleSet.h"
#include "core/BoundarySetup.h"
#include "physics/ParticleId.h"
#include "physics/SimParams.h"
#include "physics/VresBox.h"

namespace vrsph {

/// One subdomain as generated: its own dp, h, masses, grid box and particles, and what its
/// backend needs of the bodies, open boundaries and interfaces that lie in it.
struct SubdomainDef {
  int index = 0;
  int parent = -1;  // -1 for the root
  SimParams params;
  ParticleSet particles;
  std::vector<VresBox> interfaces;  // empty without variable resolution
  std::vector<BodySpec> bodies;     // the <forces> bodies whose particles are here
  std::vector<OpenZoneSpec> zones;  // the <inout> zones whose particles are here
};

struct GeneratedCase {
  std::vector<SubdomainDef> subdomains;  // [0] is the root, the coarsest
  real hswl = 0;                         // as used for speedsystem (auto or given)
  real speedSystem = 0;
  ParticleId nextId = 0;  // first id no generated particle has: where the run's allocator starts
  std::vector<std::string> warnings;

  const SubdomainDef& root() const { return subdomains.front(); }
  SubdomainDef& root() { return subdomains.front(); }
  std::size_t particleCount() const {
    std::size_t n = 0;
    for (const SubdomainDef& s : subdomains) n += s.particles.size();
    return n;
  }
  std::size_t boundCount() const {
    std::size_t n = 0;
    for (const SubdomainDef& s : subdomains) n += s.particles.nBound;
    return n;
  }
  std::size_t fluidCount() const { return particleCount() - boundCount(); }
};

}  // namespace vrsph
