// mDBC ghost nodes from the drawing commands (case/BoundaryGeometry.cpp): mirror images across the
// wall surface, dp/2 beyond the innermost layer of face-drawn walls and beyond the outermost layer
// of a solid box's wetted sides, on the radius of a cylinder;
// the warning for walls thinner than the kernel support; and the same ghosts from a geometry file
// of that surface (<normals><geometryfile>, case/GeometryFileNormals.cpp) in 2D and 3D.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "SimHarness.h"
#include "case/CaseError.h"
#include "case/ParticleGenerator.h"
#include "case/XmlCaseReader.h"
#include "io/VtkParticleWriter.h"

using namespace vrsph;

namespace {

CaseDef tankDef(int extraLayers, bool cylinder) {
  CaseDef c = readCaseXml(vrsph::test::sourcePath("examples/hydrostatic2d/hydrostatic2d.xml"));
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
  return c;
}

GeneratedCase tank(int extraLayers, bool cylinder) {
  return generateCase(tankDef(extraLayers, cylinder));
}

std::filesystem::path scratch(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("vrsph_normals_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p / name;
}

/// A legacy VTK polydata file: points and cells of one kind (LINES or POLYGONS).
struct VtkCells {
  std::string kind;
  std::vector<std::vector<int>> cells;
};
std::string writeVtk(const std::string& name, const std::vector<Real3>& pts,
                     const std::vector<VtkCells>& sets) {
  const std::string path = scratch(name).string();
  std::ofstream f(path);
  f.precision(17);
  f << "# vtk DataFile Version 3.0\nwall surface\nASCII\nDATASET POLYDATA\nPOINTS " << pts.size()
    << " double\n";
  for (const Real3& p : pts) f << p.x << " " << p.y << " " << p.z << "\n";
  for (const VtkCells& s : sets) {
    std::size_t size = 0;
    for (const auto& c : s.cells) size += c.size() + 1;
    f << s.kind << " " << s.cells.size() << " " << size << "\n";
    for (const auto& c : s.cells) {
      f << c.size();
      for (int i : c) f << " " << i;
      f << "\n";
    }
  }
  return path;
}

/// The hydrostatic tank's wall surface (x = 0.005, z = 0.005, x = 0.395) as a polyline and the
/// cylinder's (radius 0.05 about (0.2, 0.15)) as a polygon of n sides in the plane y = 0.
std::string tankSurfaceFile(int n) {
  std::vector<Real3> pts{{0.005, 0, 0.5}, {0.005, 0, 0.005}, {0.395, 0, 0.005}, {0.395, 0, 0.5}};
  VtkCells lines{"LINES", {{0, 1}, {1, 2}, {2, 3}}}, polygon{"POLYGONS", {{}}};
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    pts.push_back(Real3{0.2 + 0.05 * std::cos(a), 0, 0.15 + 0.05 * std::sin(a)});
    polygon.cells[0].push_back(4 + k);
  }
  return writeVtk("tank.vtk", pts, {lines, polygon});
}

/// Largest difference between the ghosts of two generations of the same particles, over the
/// boundary particles of mk (all when mk < 0) at least minRadius from (0.2, 0.15).
double maxGhostDifference(const GeneratedCase& a, const GeneratedCase& b, int mk, double minRadius) {
  EXPECT_EQ(a.root().particles.nBound, b.root().particles.nBound);
  double worst = 0;
  for (std::size_t i = 0; i < a.root().particles.nBound; ++i) {
    if (mk >= 0 && a.root().particles.mk[i] != mk) continue;
    const Real3 x = a.root().particles.pos[i];
    if (norm(x - Real3{0.2, x.y, 0.15}) < minRadius) continue;
    worst = std::max(worst, double(norm(a.root().particles.ghost[i] - b.root().particles.ghost[i])));
  }
  return worst;
}

/// Ghost offset of the boundary particle at (x, z).
Real3 ghostAt(const GeneratedCase& g, real x, real z) {
  const ParticleSet& ps = g.root().particles;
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
  ASSERT_EQ(g.root().particles.ghost.size(), g.root().particles.nBound);
  const double e = 1e-12;
  // Bottom: the surface is z = 0.005, so the ghost of the layer at z = 0 is at z = 0.01.
  EXPECT_NEAR(ghostAt(g, 0.2, 0).z, 0.01, e);
  EXPECT_NEAR(ghostAt(g, 0.2, 0).x, 0.0, e);
  EXPECT_NEAR(ghostAt(g, 0.2, -0.01).z, 0.03, e);  // second layer: mirrored across the same surface
  EXPECT_NEAR(ghostAt(g, 0.0, 0.2).x, 0.01, e);    // left wall
  EXPECT_NEAR(ghostAt(g, 0.4, 0.2).x, -0.01, e);   // right wall, normal -x
  // Corners: mirrored through the corner point (0.005, 0.005).
  EXPECT_NEAR(ghostAt(g, 0, 0).x, 0.01, e);
  EXPECT_NEAR(ghostAt(g, 0, 0).z, 0.01, e);
  EXPECT_NEAR(ghostAt(g, -0.01, -0.01).x, 0.03, e);
  EXPECT_NEAR(ghostAt(g, -0.01, -0.01).z, 0.03, e);
  // Outer layer beside the corner, behind both surfaces: through the corner too, into the fluid.
  EXPECT_NEAR(ghostAt(g, 0, -0.01).x, 0.01, e);
  EXPECT_NEAR(ghostAt(g, 0, -0.01).z, 0.03, e);
  EXPECT_TRUE(hasWarning(g, "bottom wall of mkbound 0 is 2 layers thick"));
  EXPECT_TRUE(hasWarning(g, "draw 4 layers"));
}

TEST(BoundaryGeometry, FourLayersDoNotWarnAndCylinderMirrorsRadially) {
  const GeneratedCase g = tank(2, true);
  EXPECT_FALSE(hasWarning(g, "layers thick"));
  EXPECT_NEAR(ghostAt(g, 0.2, -0.03).z, 0.07, 1e-12);  // fourth layer: 2 (0.005 + 0.03)
  // Cylinder of radius 0.05 about (0.2, 0.15): a particle at radius r gets 2 (R - r) outwards.
  const ParticleSet& ps = g.root().particles;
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

TEST(BoundaryGeometry, GeometryFileOf2DSurfaceGivesTheDrawnGhosts) {
  if (!vtkAvailable()) GTEST_SKIP() << "a geometry file needs the VTK reader; this build has no VTK";
  const GeneratedCase drawn = tank(2, true);
  CaseDef c = tankDef(2, true);
  c.normals.geometryFile = tankSurfaceFile(720);
  c.normals.distanceH =
      0.06 / drawn.root().params.h;  // reaches the outer corner, 0.035 sqrt(2) from the surface
  const GeneratedCase fromFile = generateCase(c);
  // Straight walls, edges and corners: the closest point of the polyline is the drawn mirror point.
  EXPECT_LT(maxGhostDifference(drawn, fromFile, 0, 0), 1e-12);
  // Cylinder: an n-gon's edges lie within R (1 - cos(pi / n)) of the circle and turn by up to pi / n
  // from its tangent, so a ghost offset of length L (at most 2 R) moves by at most
  // 2 R (1 - cos(pi / n)) + L pi / n: 4.4e-4 for n = 720, R = 0.05 (the particles within 0.01 of
  // the axis, where the direction is ill-posed, left out).
  const double bound = 2 * 0.05 * (1 - std::cos(M_PI / 720)) + 2 * 0.05 * M_PI / 720;
  EXPECT_LT(maxGhostDifference(drawn, fromFile, 10, 0.01), bound);
  EXPECT_GT(maxGhostDifference(drawn, fromFile, 10, 0.01), 0.1 * bound);  // the file's facets did decide
  // The 12 particles on the polygon's vertices have no direction from the file (and a zero offset
  // from the drawn radius); the axis particle has one now.
  EXPECT_TRUE(hasWarning(fromFile, "589 boundary particles take their normals from"))
      << fromFile.warnings.back();
  EXPECT_TRUE(hasWarning(fromFile, "0 lie beyond distanceh * h of it and 12 on it"))
      << fromFile.warnings.back();
  EXPECT_FALSE(hasWarning(fromFile, "boundary particles have no normal"));

  // A shorter reach: the outer layers keep the drawn ghosts, and the log says how many.
  c.normals.distanceH = 0.02 / drawn.root().params.h;
  const GeneratedCase partly = generateCase(c);
  EXPECT_LT(maxGhostDifference(drawn, partly, 0, 0), 1e-12);
  EXPECT_TRUE(hasWarning(partly, "lie beyond distanceh * h of it and 12 on it"));
  EXPECT_FALSE(hasWarning(partly, " 0 lie beyond"));
}

TEST(BoundaryGeometry, GeometryFileOf3DTankGivesTheDrawnGhosts) {
  if (!vtkAvailable()) GTEST_SKIP() << "a geometry file needs the VTK reader; this build has no VTK";
  CaseDef c = readCaseXml(vrsph::test::sourcePath("examples/dambreak3d/dambreak3d.xml"));
  c.params.boundary = BoundaryMethod::MDBC;
  const GeneratedCase drawn = generateCase(c);
  // The drawn walls' surface, dp/2 = 0.01 inside the innermost layers: five quads, open at the top.
  const double lo = 0.01, x1 = 0.99, y1 = 0.19, top = 0.7;
  const std::vector<Real3> pts{{lo, lo, lo},  {x1, lo, lo},  {x1, y1, lo},  {lo, y1, lo},
                               {lo, lo, top}, {x1, lo, top}, {x1, y1, top}, {lo, y1, top}};
  c.normals.geometryFile =
      writeVtk("tank3d.vtk", pts,
               {{"POLYGONS", {{0, 1, 2, 3}, {0, 3, 7, 4}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 2, 6, 7}}}});
  c.normals.distanceH = 0.06 / drawn.root().params.h;  // the outer corner is 0.03 sqrt(3) from the surface
  const GeneratedCase fromFile = generateCase(c);
  EXPECT_FALSE(hasWarning(fromFile, "take their normals from")) << fromFile.warnings.back();  // all of them
  EXPECT_LT(maxGhostDifference(drawn, fromFile, -1, 0), 1e-12);  // faces, edges and corners alike
}

TEST(BoundaryGeometry, NormalsElementErrors) {
  std::ifstream in(vrsph::test::sourcePath("examples/hydrostatic2d/hydrostatic2d.xml"));
  std::stringstream text;
  text << in.rdbuf();
  const auto caseWith = [&](const std::string& normals) {
    std::string xml = text.str();
    xml.insert(xml.find("</geometry>") + 11, normals);
    const std::string path = scratch("case_Def.xml").string();
    std::ofstream(path) << xml;
    return path;
  };
  // A missing file: the element's line and the path the reader looked for.
  try {
    readCaseXml(caseWith("<normals><geometryfile file=\"[CaseName]_hdp.vtk\" /></normals>"));
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("case_Def.xml:"), std::string::npos) << w;
    EXPECT_NE(w.find("case_hdp.vtk' not found"), std::string::npos) << w;  // [CaseName] without _Def
  }
  EXPECT_THROW(readCaseXml(caseWith("<normals><distanceh value=\"0\" /></normals>")), CaseError);
  EXPECT_THROW(readCaseXml(caseWith("<normals><distance value=\"2\" /></normals>")), CaseError);
  // A file that is not polydata: the error comes when the ghosts are computed.
  std::ofstream(scratch("case_hdp.vtk")) << "not a vtk file\n";
  CaseDef c = readCaseXml(caseWith("<normals><geometryfile file=\"[CaseName]_hdp.vtk\" /></normals>"));
  c.params.boundary = BoundaryMethod::MDBC;
  if (!vtkAvailable()) GTEST_SKIP() << "reading a geometry file needs VTK; this build has none";
  try {
    generateCase(c);
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("not a legacy VTK polydata"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(scratch("").parent_path());
}

TEST(BoundaryGeometry, AnotherWallOfTheSameMkFacingTheSameWayStaysOut) {
  // A second open box of mk 0 right of the tank: its left wall's surface (x = 1.005) is the
  // tank's left surface for the per-mk bookkeeping, but must not mirror the tank's particles.
  CaseDef c = tankDef(0, false);
  c.pointMax.x = 1.45;
  GeoCommand box;
  box.kind = GeoCommandKind::DrawBox;
  box.faces = kFaceBottom | kFaceLeft | kFaceRight;
  box.point = Real3{1.0, 0, 0};
  box.size = Real3{0.4, 0, 0.4};
  c.commands.push_back(box);
  const GeneratedCase g = generateCase(c);
  const double e = 1e-12;
  EXPECT_NEAR(ghostAt(g, 0.2, 0).x, 0.0, e);  // bottom of the tank: straight up, as without the box
  EXPECT_NEAR(ghostAt(g, 0.2, 0).z, 0.01, e);
  EXPECT_NEAR(ghostAt(g, 1.2, 0).x, 0.0, e);  // bottom of the second box
  EXPECT_NEAR(ghostAt(g, 1.2, 0).z, 0.01, e);
}

// Solid boxes: the surface is dp/2 beyond the outermost particle layer, whether the lattice puts
// the particles on the drawn faces (DualSPHysics' habit) or half a spacing inside them (the
// Poiseuille example: walls below z = 0 and above z = L, particles at -dp/2, -3dp/2, ...).
TEST(BoundaryGeometry, SolidBoxesMirrorHalfASpacingBeyondTheirOutermostLayer) {
  CaseDef c = readCaseXml(vrsph::test::sourcePath("examples/poiseuille2d/poiseuille2d.xml"));
  c.params.boundary = BoundaryMethod::MDBC;
  const real dp = c.dp, L = real(1e-3), e = real(1e-12);
  const GeneratedCase offset = generateCase(c);
  const real x = 0;  // the lattice column on the box's left end: periodic in x, so no wall there
  EXPECT_NEAR(ghostAt(offset, x, -dp / 2).z, dp, e);          // mirrored across z = 0
  EXPECT_NEAR(ghostAt(offset, x, -3 * dp / 2).z, 3 * dp, e);  // the same surface
  EXPECT_NEAR(ghostAt(offset, x, L + dp / 2).z, -dp, e);      // top wall, across z = L
  EXPECT_NEAR(ghostAt(offset, x, -dp / 2).x, 0, e);
  EXPECT_NEAR(ghostAt(offset, 10 * dp, -dp / 2).z, dp, e);

  // The lattice moved by dp/2: the bottom wall's top layer now lies on its drawn face z = 0.
  c.pointMin.z += dp / 2;
  const GeneratedCase onFace = generateCase(c);
  EXPECT_NEAR(ghostAt(onFace, x, 0).z, dp, e);  // surface at z = dp/2
  EXPECT_NEAR(ghostAt(onFace, x, -dp).z, 3 * dp, e);
}

// A wall no fluid touches at the start (the far wall of examples/vres2d/vres_dambreak2d, which the
// surge reaches later) gets its normals all the same, toward the tank: a side facing the inside of
// the walls' extent is wet. Its back (the outside of all the walls), its top (the tank's open top)
// and its foot (on the floor) are not.
TEST(BoundaryGeometry, DryWallOfASolidTankFacesTheTank) {
  CaseDef c = readCaseXml(vrsph::test::sourcePath("examples/vres2d/vres_dambreak2d.xml"));
  c.vres = VresDef{};
  const GeneratedCase g = generateCase(c);
  for (const std::string& w : g.warnings) EXPECT_EQ(w.find("no normal"), std::string::npos) << w;
  const real dp = c.dp, e = real(1e-12);
  // The right wall's layers at x = 1.0 .. 1.03 (the lattice on its drawn face), at mid-height:
  // mirrored across its inner surface x = 1.0 - dp / 2.
  EXPECT_NEAR(ghostAt(g, real(1.0), real(0.3)).x, -dp, e);
  EXPECT_NEAR(ghostAt(g, real(1.03), real(0.3)).x, -7 * dp, e);
  EXPECT_NEAR(ghostAt(g, real(1.0), real(0.3)).z, 0, e);
  // The floor under the dry half of the tank: up, across z = -dp / 2.
  EXPECT_NEAR(ghostAt(g, real(0.8), real(0.0)).z, dp, e);
  EXPECT_NEAR(ghostAt(g, real(0.8), real(0.0)).x, 0, e);
}
