// Particle generation of a variable-resolution case (examples/vres2d/vres_tank2d.xml: a still 2D tank
// at dp 0.02 with one refinement box, dpratio 2): one particle set per subdomain at its own dp,
// each holding exactly its fluid region, buffer and margin; ids unique across subdomains; the
// fluid regions partition the water, so the fluid mass matches the uniform case's.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "FieldPrecision.h"
#include "SimHarness.h"
#include "case/CaseError.h"
#include "case/VresGeometry.h"
#include "physics/VresZone.h"

using namespace vrsph;

namespace {

const char* kCase = "examples/vres2d/vres_tank2d.xml";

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
  // Every particle lies in its subdomain's fluid, buffer or margin, and on its own lattice: the
  // fine one is half a fine dp off the coarse one (it refines the coarse cells).
  CaseDef c = readCaseXml(test::sourcePath(kCase));
  const std::vector<SubdomainGeometry> geo = decomposeDomain(c, root.params.h);
  EXPECT_NEAR(geo[1].origin.x - geo[0].origin.x, box.params.dp / 2, 1e-12);
  for (const SubdomainDef& sd : g.subdomains) {
    const ParticleSet& ps = sd.particles;
    ASSERT_GT(ps.nFluid(), 0u);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const VresPlace at = vresClassify(sd.interfaces.data(), int(sd.interfaces.size()), ps.pos[i], 2);
      ASSERT_NE(at.kind, kVresOut) << "subdomain " << sd.index << " particle " << i;
      for (int a : {0, 2}) {
        const double ix = (component(ps.pos[i], a) - component(geo[sd.index].origin, a)) / sd.params.dp;
        ASSERT_NEAR(ix, std::round(ix), 1e-6);
      }
    }
  }
  // The root keeps a buffer and margin inside the box, and nothing deeper.
  std::size_t rootBuffer = 0, boxBuffer = 0;
  for (std::size_t i = root.particles.nBound; i < root.particles.size(); ++i)
    rootBuffer +=
        vresClassify(root.interfaces.data(), int(root.interfaces.size()), root.particles.pos[i], 2).kind ==
        kVresBuffer;
  for (std::size_t i = box.particles.nBound; i < box.particles.size(); ++i)
    boxBuffer +=
        vresClassify(box.interfaces.data(), int(box.interfaces.size()), box.particles.pos[i], 2).kind ==
        kVresBuffer;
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

// The box's fluid and the root's fluid outside it tile the water: the box lies on coarse cell
// faces, which the fine cells end on too, so the fluid mass is the uniform case's to rounding.
TEST(VresGeneration, FluidRegionsPartitionTheWater) {
  const GeneratedCase vres = generated();
  const GeneratedCase uniform = generated([](CaseDef& c) { c.vres = VresDef{}; });
  ASSERT_EQ(uniform.subdomains.size(), 1u);
  const double m0 = double(uniform.root().particles.nFluid()) * uniform.root().params.massFluid;
  const double m = fluidRegionMass(vres);
  const double bound = 1e-9 * m0;
  std::printf("fluid mass: uniform %.6f, vres fluid regions %.6f (difference %.3g)\n", m0, m, m - m0);
  EXPECT_LE(std::abs(m - m0), bound);
}

// The fine particles take their hydrostatic density from the root's water column, not from the
// top of the box's lattice.
TEST(VresGeneration, HydrostaticDensityFromTheWholeColumn) {
  const GeneratedCase g = generated();
  const SimParams& p = g.subdomains[1].params;
  const ParticleSet& ps = g.subdomains[1].particles;
  const double zTop = 0.8;  // top fluid node of the coarse lattice: 0 .. 0.8 by 0.02
  double worst = 0;
  for (std::size_t i = ps.nBound; i < ps.size(); ++i) {
    const double depth = std::max(0.0, zTop - double(ps.pos[i].z));
    const double expected = p.rho0 * std::pow(1 + p.rho0 * 9.81 * depth / p.B, 1 / p.gamma);
    worst = std::max(worst, std::abs(double(ps.rho[i]) - expected));
  }
  EXPECT_LT(worst, 1e-9 + p.rho0 * test::kFieldEps);  // p.B is freal: an ulp of it in the mixed build
}

TEST(VresGeneration, BoxWhoseBufferDoesNotFitIsACaseError) {
  EXPECT_THROW(generated([](CaseDef& c) { c.vres.boxes[0].size.z = real(0.25); }), CaseError);
}

// DBC walls crossing an interface are refused (their surface is half a dp off their particles, so
// the resolutions disagree on it); mDBC walls are taken.
TEST(VresGeneration, DbcWallInABufferIsACaseError) {
  const auto throughTheBottom = [](CaseDef& c) {
    c.vres.boxes[0].point.z = real(-0.1);
    c.vres.boxes[0].size.z = real(0.5);
  };
  try {
    generated(throughTheBottom);
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("vres_tank2d.xml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use mDBC"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(generated([&](CaseDef& c) {
    throughTheBottom(c);
    c.params.boundary = BoundaryMethod::MDBC;
  }));
}
