// Particle generation of a variable-resolution case (tests/cases/vres_tank2d.xml: a still 2D tank
// at dp 0.02 with one refinement box, dpratio 2): one particle set per subdomain at its own dp,
// each holding exactly its fluid region, buffer and margin; ids unique across subdomains; the
// fluid regions partition the water, so the fluid mass matches the uniform case's.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "SimHarness.h"
#include "app/SolverSetup.h"
#include "case/CaseError.h"
#include "physics/VresZone.h"

using namespace vrsph;

namespace {

const char* kCase = "tests/cases/vres_tank2d.xml";

GeneratedCase generated(const std::function<void(CaseDef&)>& adjust = {}) {
  CaseDef c = readCaseXml(test::sourcePath(kCase));
  if (adjust) adjust(c);
  return generateCase(c);
}

/// Fluid mass of the particles that lie in their subdomain's own fluid region (buffers and
/// margins excluded), over every subdomain.
double fluidRegionMass(const GeneratedCase& g) {
  double m = 0;
  for (const SubdomainDef& sd : g.subdomains) {
    const ParticleSet& ps = sd.particles;
    for (std::size_t i = ps.nBound; i < ps.size(); ++i)
      if (vresClassify(sd.interfaces.data(), int(sd.interfaces.size()), ps.pos[i], 2).kind == kVresFluid)
        m += sd.params.massFluid;
  }
  return m;
}

}  // namespace

TEST(VresGeneration, OneParticleSetPerSubdomainAtItsOwnDp) {
  const GeneratedCase g = generated();
  ASSERT_EQ(g.subdomains.size(), 2u);
  const SubdomainDef &root = g.subdomains[0], &box = g.subdomains[1];
  EXPECT_EQ(box.parent, 0);
  EXPECT_DOUBLE_EQ(box.params.dp, root.params.dp / 2);
  EXPECT_DOUBLE_EQ(box.params.h, root.params.h / 2);
  EXPECT_DOUBLE_EQ(box.params.massFluid, root.params.massFluid / 4);
  // One equation of state for all.
  EXPECT_EQ(box.params.c0, root.params.c0);
  EXPECT_EQ(box.params.B, root.params.B);
  // Every particle lies in its subdomain's fluid, buffer or margin, and on its own lattice.
  for (const SubdomainDef& sd : g.subdomains) {
    const ParticleSet& ps = sd.particles;
    ASSERT_GT(ps.nFluid(), 0u);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const VresPlace at = vresClassify(sd.interfaces.data(), int(sd.interfaces.size()), ps.pos[i], 2);
      ASSERT_NE(at.kind, kVresOut) << "subdomain " << sd.index << " particle " << i;
      const double ix = (ps.pos[i].x - (-0.04)) / sd.params.dp;
      ASSERT_NEAR(ix, std::round(ix), 1e-6);
    }
  }
  // The root keeps a buffer and margin inside the box, and nothing deeper.
  std::size_t rootBuffer = 0, boxBuffer = 0;
  for (std::size_t i = root.particles.nBound; i < root.particles.size(); ++i)
    rootBuffer += vresClassify(root.interfaces.data(), 1, root.particles.pos[i], 2).kind == kVresBuffer;
  for (std::size_t i = box.particles.nBound; i < box.particles.size(); ++i)
    boxBuffer += vresClassify(box.interfaces.data(), 2, box.particles.pos[i], 2).kind == kVresBuffer;
  EXPECT_GT(rootBuffer, 0u);
  EXPECT_GT(boxBuffer, 0u);
}

TEST(VresGeneration, IdsAreUniqueAcrossSubdomains) {
  const GeneratedCase g = generated();
  std::set<ParticleId> ids;
  for (const SubdomainDef& sd : g.subdomains)
    for (ParticleId id : sd.particles.id) EXPECT_TRUE(ids.insert(id).second) << id;
  EXPECT_EQ(ids.size(), g.particleCount());
  EXPECT_EQ(g.nextId, *ids.rbegin() + 1);
}

// The box's fluid and the root's fluid outside it partition the water: the fluid mass equals the
// uniform case's up to the coarse cells the box boundary cuts (it lies on half nodes of the fine
// lattice, a quarter of a coarse cell from the coarse cell faces): at most rho0 * perimeter * dp / 4.
// Here the coarse nodes inside the box cover 0.42 m a side against the box's 0.41 m: 0.1 kg.
TEST(VresGeneration, FluidRegionsPartitionTheWater) {
  const GeneratedCase vres = generated();
  const GeneratedCase uniform = generated([](CaseDef& c) { c.vres = VresDef{}; });
  ASSERT_EQ(uniform.subdomains.size(), 1u);
  const double m0 = double(uniform.root().particles.nFluid()) * uniform.root().params.massFluid;
  const double m = fluidRegionMass(vres);
  const double perimeter = 4 * 0.41, bound = 1000 * perimeter * 0.02 / 4;
  std::printf("fluid mass: uniform %.6f, vres fluid regions %.6f (difference %.3g, bound %.3g)\n", m0, m,
              m - m0, bound);
  EXPECT_LE(std::abs(m - m0), bound);
}

// The fine particles take their hydrostatic density from the root's water column, not from the
// top of the box's lattice.
TEST(VresGeneration, HydrostaticDensityFromTheWholeColumn) {
  const GeneratedCase g = generated();
  const SimParams& p = g.subdomains[1].params;
  const ParticleSet& ps = g.subdomains[1].particles;
  const double zTop = 0.5;  // top fluid node of the coarse lattice: 0 .. 0.5 by 0.02
  double worst = 0;
  for (std::size_t i = ps.nBound; i < ps.size(); ++i) {
    const double depth = std::max(0.0, zTop - double(ps.pos[i].z));
    const double expected = p.rho0 * std::pow(1 + p.rho0 * 9.81 * depth / p.B, 1 / p.gamma);
    worst = std::max(worst, std::abs(double(ps.rho[i]) - expected));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(VresGeneration, RunRefusesUncoupledSubdomains) {
  const CaseDef c = readCaseXml(test::sourcePath(kCase));
  const GeneratedCase g = generateCase(c);
  try {
    makeCpuSolver(c, g);
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("vres_tank2d.xml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not couple"), std::string::npos) << e.what();
  }
}

TEST(VresGeneration, BoxWhoseBufferDoesNotFitIsACaseError) {
  EXPECT_THROW(generated([](CaseDef& c) { c.vres.boxes[0].size.z = real(0.3); }), CaseError);
}
