// mDBC ghost nodes from the drawing commands (case/BoundaryGeometry.cpp): mirror images across the
// wall surface, dp/2 beyond the innermost layer of face-drawn walls, on the radius of a cylinder;
// and the warning for walls thinner than the kernel support.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "case/ParticleGenerator.h"
#include "case/XmlCaseReader.h"

using namespace vrsph;

namespace {

GeneratedCase tank(int extraLayers, bool cylinder) {
  CaseDef c = readCaseXml(std::string(VRSPH_SOURCE_DIR) + "/examples/hydrostatic2d/hydrostatic2d.xml");
  c.params.boundary = BoundaryMethod::MDBC;
  const real dp = c.dp;
  c.pointMin = c.pointMin - Real3{extraLayers * dp, 0, extraLayers * dp};
  c.pointMax = c.pointMax + Real3{extraLayers * dp, 0, 0};
  for (int k = 2; k < 2 + extraLayers; ++k) {
    GeoCommand box;
    box.kind = GeoCommandKind::DrawBox;
    box.faces = kFaceBottom | kFaceLeft | kFaceRight;
    box.point = Real3{-k * dp, 0, -k * dp};
    box.size = Real3{real(0.4) + 2 * k * dp, 0, real(0.4) + k * dp};
    c.commands.push_back(box);
  }
  if (cylinder) {
    GeoCommand mk, cyl;
    mk.kind = GeoCommandKind::SetMkBound;
    mk.mk = 10;
    cyl.kind = GeoCommandKind::DrawCylinder;
    cyl.point = Real3{0.2, -1, 0.15};
    cyl.point2 = Real3{0.2, 1, 0.15};
    cyl.radius = real(0.05);
    c.commands.push_back(mk);
    c.commands.push_back(cyl);
  }
  return generateCase(c);
}

/// Ghost offset of the boundary particle at (x, z).
Real3 ghostAt(const GeneratedCase& g, real x, real z) {
  const ParticleSet& ps = g.particles;
  for (std::size_t i = 0; i < ps.nBound; ++i)
    if (std::abs(ps.pos[i].x - x) < 1e-9 && std::abs(ps.pos[i].z - z) < 1e-9) return ps.ghost[i];
  ADD_FAILURE() << "no boundary particle at (" << x << ", " << z << ")";
  return {};
}

bool hasWarning(const GeneratedCase& g, const std::string& part) {
  for (const std::string& w : g.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(BoundaryGeometry, FaceWallsMirrorAcrossTheSurfaceHalfASpacingInside) {
  const GeneratedCase g = tank(0, false);  // walls at x = 0, -0.01 (left), z = 0, -0.01 (bottom)
  ASSERT_EQ(g.particles.ghost.size(), g.particles.nBound);
  const double e = 1e-12;
  // Bottom: the surface is z = 0.005, so the ghost of the layer at z = 0 is at z = 0.01.
  EXPECT_NEAR(ghostAt(g, 0.2, 0).z, 0.01, e);
  EXPECT_NEAR(ghostAt(g, 0.2, 0).x, 0.0, e);
  EXPECT_NEAR(ghostAt(g, 0.2, -0.01).z, 0.03, e);  // second layer: mirrored across the same surface
  EXPECT_NEAR(ghostAt(g, 0.0, 0.2).x, 0.01, e);     // left wall
  EXPECT_NEAR(ghostAt(g, 0.4, 0.2).x, -0.01, e);    // right wall, normal -x
  // Corners: mirrored through the corner point (0.005, 0.005).
  EXPECT_NEAR(ghostAt(g, 0, 0).x, 0.01, e);
  EXPECT_NEAR(ghostAt(g, 0, 0).z, 0.01, e);
  EXPECT_NEAR(ghostAt(g, -0.01, -0.01).x, 0.03, e);
  EXPECT_NEAR(ghostAt(g, -0.01, -0.01).z, 0.03, e);
  EXPECT_TRUE(hasWarning(g, "bottom wall of mkbound 0 is 2 layers thick"));
  EXPECT_TRUE(hasWarning(g, "draw 4 layers"));
}

TEST(BoundaryGeometry, FourLayersDoNotWarnAndCylinderMirrorsRadially) {
  const GeneratedCase g = tank(2, true);
  EXPECT_FALSE(hasWarning(g, "layers thick"));
  EXPECT_NEAR(ghostAt(g, 0.2, -0.03).z, 0.07, 1e-12);  // fourth layer: 2 (0.005 + 0.03)
  // Cylinder of radius 0.05 about (0.2, 0.15): a particle at radius r gets 2 (R - r) outwards.
  const ParticleSet& ps = g.particles;
  int checked = 0;
  for (std::size_t i = 0; i < ps.nBound; ++i) {
    if (ps.mk[i] != 10) continue;
    const Real3 d = ps.pos[i] - Real3{0.2, ps.pos[i].y, 0.15};
    const real r = norm(d);
    if (r < 1e-9) continue;  // the axis: no direction (reported as unexplained)
    const Real3 x = ps.pos[i] + ps.ghost[i] - Real3{0.2, ps.pos[i].y, 0.15};
    EXPECT_NEAR(norm(x), 2 * 0.05 - r, 1e-12);
    EXPECT_NEAR(dot(x, d), norm(x) * r, 1e-12);  // same direction
    ++checked;
  }
  EXPECT_GT(checked, 70);
  EXPECT_TRUE(hasWarning(g, "1 boundary particles have no normal"));
}
