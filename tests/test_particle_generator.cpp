// ParticleGenerator: lattice counts of the draw commands, flood fill, initial density, derived
// constants, simulation domain, and the refusals (no fluid, outside, too large).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "FieldPrecision.h"
#include "case/ParticleGenerator.h"
#include "case/XmlCaseReader.h"

namespace vrsph {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

struct Spec {
  std::string pointMin = R"(x="0" y="0" z="0")";
  std::string pointMax = R"(x="1" y="1" z="1")";
  std::string dp = "0.1";
  std::string mainlist;
  std::string constants;
  std::string params;
  std::string casedefExtra;
};

std::string xml(const Spec& s) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" />
      <rhop0 value="1000" />
      <coefsound value="20" />
)" + s.constants +
         R"(
    </constantsdef>
    <geometry>
      <definition dp=")" +
         s.dp + R"(">
        <pointmin )" +
         s.pointMin + R"( />
        <pointmax )" +
         s.pointMax + R"( />
      </definition>
      <commands><mainlist>
)" + s.mainlist +
         R"(
      </mainlist></commands>
    </geometry>
)" + s.casedefExtra +
         R"(
  </casedef>
  <execution><parameters>
)" + s.params +
         R"(
  </parameters></execution>
</case>
)";
}

std::string box(const std::string& fill, double px, double py, double pz, double sx, double sy, double sz) {
  return "<drawbox><boxfill>" + fill + "</boxfill><point x=\"" + std::to_string(px) + "\" y=\"" +
         std::to_string(py) + "\" z=\"" + std::to_string(pz) + "\"/><size x=\"" + std::to_string(sx) +
         "\" y=\"" + std::to_string(sy) + "\" z=\"" + std::to_string(sz) + "\"/></drawbox>\n";
}

const std::string kFluidCube =
    "<setmkfluid mk=\"0\"/>" + box("solid", 0.2, 0.2, 0.2, 0.3, 0.3, 0.3);  // 4^3 nodes

class GeneratorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vrsph_gen_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CaseDef read(const Spec& s) {
    const fs::path p = dir_ / "Gen_Def.xml";
    std::ofstream(p) << xml(s);
    return readCaseXml(p.string());
  }
  GeneratedCase gen(const Spec& s) { return generateCase(read(s)); }
  std::string errorOf(const Spec& s) {
    try {
      gen(s);
    } catch (const CaseError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no CaseError";
    return "";
  }

  fs::path dir_;
};

TEST_F(GeneratorTest, SolidBoxHasNPlusOneNodesPerSide) {
  Spec s;
  s.mainlist = "<setmkfluid mk=\"2\"/>" + box("solid", 0, 0, 0, 0.5, 0.5, 0.5);
  const GeneratedCase g = gen(s);
  EXPECT_EQ(g.root().particles.size(), 216u);  // 6^3
  EXPECT_EQ(g.root().particles.nBound, 0u);
  EXPECT_EQ(g.root().particles.mk[0], 2);
  EXPECT_EQ(g.root().particles.id.back(), 215u);
}

TEST_F(GeneratorTest, FaceListBoxes) {
  Spec s;
  s.mainlist =
      "<setmkbound mk=\"1\"/>" + box("bottom | left | right | front | back", 0, 0, 0, 1, 1, 1) + kFluidCube;
  GeneratedCase g = gen(s);
  EXPECT_EQ(g.root().particles.nBound, 1331u - 810u);  // 11^3 minus the open-topped interior 9 x 9 x 10
  EXPECT_EQ(g.root().particles.nFluid(), 64u);
  // Boundary first, then fluid, in lattice order with ids 0..N-1.
  EXPECT_EQ(g.root().particles.mk[0], 1);
  EXPECT_EQ(g.root().particles.mk.back(), 0);
  EXPECT_DOUBLE_EQ(g.root().particles.pos[g.root().particles.nBound].x, 0.2);
  EXPECT_EQ(g.root().particles.id[g.root().particles.nBound], g.root().particles.nBound);

  s.pointMax = R"(x="1" y="0" z="1")";  // 2D: front/back do not apply
  s.mainlist = "<setmkbound mk=\"1\"/>" + box("bottom | left | right | front | back", 0, 0, 0, 1, 0, 1) +
               "<setmkfluid mk=\"0\"/>" + box("solid", 0.2, 0, 0.2, 0.3, 0, 0.3);
  g = gen(s);
  EXPECT_EQ(g.root().particles.nBound, 31u);  // 11 + 10 + 10
  EXPECT_EQ(g.root().particles.nFluid(), 16u);
}

TEST_F(GeneratorTest, LaterCommandsOverwriteEarlierOnes) {
  Spec s;
  s.mainlist = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.5, 0.5, 0.5) + "<setmkvoid/>" +
               box("solid", 0, 0, 0, 0.5, 0.5, 0.2) + "<setmkbound mk=\"0\"/>" +
               box("top", 0, 0, 0, 0.5, 0.5, 0.5);
  const GeneratedCase g = gen(s);
  EXPECT_EQ(g.root().particles.nBound, 36u);                  // top layer
  EXPECT_EQ(g.root().particles.nFluid(), 216u - 108u - 36u);  // minus the voided 3 layers and the top
}

TEST_F(GeneratorTest, FillBoxStaysInsideAClosedBox) {
  Spec s;
  s.pointMin = R"(x="-0.2" y="-0.2" z="-0.2")";
  s.pointMax = R"(x="1.2" y="1.2" z="1.2")";
  const std::string fill =
      R"(<setmkfluid mk="0"/><fillbox x="0.5" y="0.5" z="0.5"><modefill>void</modefill>
         <point x="-0.2" y="-0.2" z="-0.2"/><size x="1.4" y="1.4" z="1.4"/></fillbox>)";
  s.mainlist =
      "<setmkbound mk=\"0\"/>" + box("bottom | top | left | right | front | back", 0, 0, 0, 1, 1, 1) + fill;
  GeneratedCase g = gen(s);
  EXPECT_EQ(g.root().particles.nFluid(), 729u);  // 9^3 interior
  // Without a lid the fill leaks out and floods the whole definition box around the walls.
  s.mainlist =
      "<setmkbound mk=\"0\"/>" + box("bottom | left | right | front | back", 0, 0, 0, 1, 1, 1) + fill;
  g = gen(s);
  EXPECT_EQ(g.root().particles.nFluid(), 15u * 15u * 15u - g.root().particles.nBound);
}

TEST_F(GeneratorTest, SphereAndCylinderCounts) {
  Spec s;
  s.mainlist =
      "<setmkfluid mk=\"0\"/><drawsphere radius=\"0.2\"><point x=\"0.5\" y=\"0.5\" z=\"0.5\"/></drawsphere>";
  EXPECT_EQ(gen(s).root().particles.size(), 33u);  // i^2 + j^2 + k^2 <= 4
  s.pointMax = R"(x="1" y="0" z="1")";
  const std::string cylinder =
      R"(<drawcylinder radius="0.2"><point x="0.5" y="-1" z="0.5"/><point x="0.5" y="1" z="0.5"/></drawcylinder>)";
  s.mainlist = "<setmkfluid mk=\"0\"/>" + cylinder;
  EXPECT_EQ(gen(s).root().particles.size(), 13u);  // i^2 + k^2 <= 4
  s.mainlist = "<setmkfluid mk=\"0\"/><setdrawmode mode=\"face\"/>" + cylinder;
  EXPECT_EQ(gen(s).root().particles.size(), 8u);  // within dp of the surface (d > 0.1); no caps in 2D
}

TEST_F(GeneratorTest, HydrostaticDensity) {
  Spec s;
  s.pointMax = R"(x="1" y="0" z="1")";
  s.dp = "0.05";
  s.mainlist = "<setmkbound mk=\"0\"/>" + box("bottom", 0, 0, 0, 1, 0, 1) + "<setmkfluid mk=\"0\"/>" +
               box("solid", 0.05, 0, 0.05, 0.9, 0, 0.6) + box("solid", 0.05, 0, 0.05, 0.2, 0, 0.8);
  const GeneratedCase g = gen(s);
  const SimParams& p = g.root().params;
  const auto rho = [&](double depth) { return 1000 * std::pow(1 + 1000 * 9.81 * depth / p.B, 1 / 7.0); };
  EXPECT_NEAR(g.hswl, 0.8, 1e-12);
  const ParticleSet& ps = g.root().particles;
  // rhopgradient 2 (default): each column from its own top; boundary from the global fluid top.
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Real3 x = ps.pos[i];
    if (i < ps.nBound) {
      EXPECT_NEAR(ps.rho[i], rho(0.85 - x.z), 1e-9);
    } else if (std::abs(x.x - 0.5) < 1e-9) {
      EXPECT_NEAR(ps.rho[i], rho(0.65 - x.z), 1e-9) << x.z;
    } else if (std::abs(x.x - 0.1) < 1e-9) {
      EXPECT_NEAR(ps.rho[i], rho(0.85 - x.z), 1e-9) << x.z;
    }
  }
  s.constants = "<rhopgradient value=\"3\"/>";
  const GeneratedCase g3 = gen(s);
  for (std::size_t i = g3.root().particles.nBound; i < g3.root().particles.size(); ++i)
    EXPECT_NEAR(g3.root().particles.rho[i], rho(0.85 - g3.root().particles.pos[i].z), 1e-9);
  s.constants = "<rhopgradient value=\"1\"/>";
  EXPECT_DOUBLE_EQ(gen(s).root().particles.rho[0], 1000);
}

TEST_F(GeneratorTest, DerivedConstants) {
  Spec s;
  s.mainlist = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.5, 0.5, 0.4);
  s.params = R"(<parameter key="DensityDT" value="1" /><parameter key="DensityDTvalue" value="0.1" />
                <parameter key="Shifting" value="3" /><parameter key="ShiftCoef" value="-2" />)";
  GeneratedCase g = gen(s);
  const SimParams& p = g.root().params;
  const double h = std::sqrt(3.0) * 0.1;  // coefh 1 in 3D
  const double c0 = 20 * std::sqrt(9.81 * 0.4);
  EXPECT_NEAR(p.h, h, 1e-12);
  const double e = test::kFieldEps;  // the constants the pair terms read are freal
  EXPECT_NEAR(p.support, 2 * h, 1e-12 + e * 2 * h);
  EXPECT_NEAR(p.kernelNorm, 21 / (16 * kPi * h * h * h), 1e-9 + e * 21 / (16 * kPi * h * h * h));
  EXPECT_NEAR(g.hswl, 0.4, 1e-12);
  EXPECT_NEAR(p.c0, c0, 1e-9);
  EXPECT_NEAR(p.B, c0 * c0 * 1000 / 7, 1e-6 + e * c0 * c0 * 1000 / 7);
  EXPECT_NEAR(p.massFluid, 1000 * 1e-3, 1e-12 + e);
  EXPECT_NEAR(p.massBound, 1000 * 1e-3, 1e-12 + e);
  EXPECT_NEAR(p.alpha, 0.01, 1e-15 + e * 0.01);
  EXPECT_NEAR(p.eta2, 0.01 * h * h, 1e-15 + e * 0.01 * h * h);
  EXPECT_NEAR(p.ddtCoef, 2 * 0.1 * h * c0, 1e-9 + e * 2 * 0.1 * h * c0);
  EXPECT_DOUBLE_EQ(p.shiftA, 2);
  EXPECT_DOUBLE_EQ(p.shiftTFS, 2.75);
  EXPECT_NEAR(p.shiftCap, 0.01, 1e-15 + e * 0.01);
  // Non-periodic default domain: particle bounding box grown by h; "default + 50%" adds half the size.
  EXPECT_NEAR(p.domainMin.x, -h, 1e-12);
  EXPECT_NEAR(p.domainMax.y, 0.5 + h, 1e-12);

  s.pointMax = R"(x="1" y="0" z="1")";
  s.mainlist = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.5, 0, 0.4);
  s.constants =
      R"(<hdp value="2" /><speedsound value="30" auto="false" /><massfluid value="5" auto="false" />)";
  s.params =
      R"(<parameter key="Kernel" value="1" /><simulationdomain><posmax z="default + 50%" /></simulationdomain>)";
  g = gen(s);
  EXPECT_NEAR(g.root().params.h, 0.2, 1e-12);
  EXPECT_NEAR(g.root().params.kernelNorm, 10 / (7 * kPi * 0.04), 1e-9 + e * 10 / (7 * kPi * 0.04));
  EXPECT_DOUBLE_EQ(g.root().params.c0, 30);
  EXPECT_DOUBLE_EQ(g.root().params.massFluid, 5);
  EXPECT_NEAR(g.root().params.massBound, 1000 * 0.01, 1e-12);
  EXPECT_NEAR(g.root().params.domainMax.z, 0.4 + 0.2 + 0.2, 1e-12);
}

TEST_F(GeneratorTest, PeriodicDomainLengthIsExtentPlusDp) {
  Spec s;
  s.pointMax = R"(x="1" y="0" z="1")";
  s.mainlist = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 0, 1);
  s.constants = R"(<speedsound value="10" auto="false" />)";
  s.params = R"(<parameter key="XPeriodicIncZ" value="0" /><parameter key="ZPeriodicIncX" value="0" />)";
  const GeneratedCase g = gen(s);
  EXPECT_EQ(g.root().params.periodic[0], 1);
  EXPECT_EQ(g.root().params.periodic[2], 1);
  EXPECT_NEAR(g.root().params.domainMax.x - g.root().params.domainMin.x, 1.1, 1e-12);
  EXPECT_NEAR(g.root().params.domainMin.z, -0.05, 1e-12);
  // Too short a period for the kernel: an error naming the axis.
  s.mainlist = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.3, 0, 1);
  const std::string msg = errorOf(s);
  EXPECT_NE(msg.find("periodic length on axis x"), std::string::npos) << msg;
}

TEST_F(GeneratorTest, TaylorGreenInitialField) {
  Spec s;
  s.pointMax = R"(x="1" y="0" z="1")";
  s.mainlist = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.9, 0, 0.9);
  s.constants =
      R"(<gravity x="0" y="0" z="0" /><speedsound value="10" auto="false" /><rhopgradient value="1"/>)";
  s.casedefExtra = R"(<initials><taylorgreen mkfluid="0" u0="1" length="1" /></initials>)";
  const GeneratedCase g = gen(s);
  const double B = 100 * 1000 / 7.0;
  for (std::size_t i = 0; i < g.root().particles.size(); i += 7) {
    const Real3 x = g.root().particles.pos[i];
    EXPECT_NEAR(g.root().particles.vel[i].x, -std::cos(2 * kPi * x.x) * std::sin(2 * kPi * x.z), 1e-12);
    EXPECT_NEAR(g.root().particles.vel[i].z, std::sin(2 * kPi * x.x) * std::cos(2 * kPi * x.z), 1e-12);
    const double press = -(1000 / 4.0) * (std::cos(4 * kPi * x.x) + std::cos(4 * kPi * x.z));
    EXPECT_NEAR(g.root().particles.rho[i], 1000 * std::pow(1 + press / B, 1 / 7.0), 1e-9);
  }
}

TEST_F(GeneratorTest, UniformInitialVelocityPerMk) {
  Spec s;
  s.mainlist = kFluidCube + "<setmkfluid mk=\"1\"/>" + box("solid", 0.7, 0.7, 0.7, 0.1, 0.1, 0.1);
  s.casedefExtra = R"(<initials><velocity mkfluid="1" x="2" y="0" z="0" /></initials>)";
  const GeneratedCase g = gen(s);
  for (std::size_t i = 0; i < g.root().particles.size(); ++i)
    EXPECT_DOUBLE_EQ(g.root().particles.vel[i].x, g.root().particles.mk[i] == 1 ? 2.0 : 0.0);
  s.casedefExtra = R"(<initials><velocity mkfluid="5" x="2" y="0" z="0" /></initials>)";
  EXPECT_NE(errorOf(s).find("no fluid particles with mkfluid=5"), std::string::npos);
}

// DualSPHysics's <onlypos> box and uniform profile (<direction> + <velocity v=>), applied in file
// order: the box's particles take the later velocity, the rest of the mk the earlier one.
TEST_F(GeneratorTest, InitialVelocityInABoxAndAsAProfile) {
  Spec s;
  s.mainlist = kFluidCube;
  s.casedefExtra = R"(<initials><velocity mkfluid="0" x="1" y="0" z="0" />
    <velocity mkfluid="0"><direction x="0" y="0" z="2" /><velocity v="3" />
      <onlypos><posmin x="0" y="0" z="0" /><posmax x="0.25" y="1" z="1" /></onlypos></velocity></initials>)";
  const GeneratedCase g = gen(s);
  std::size_t inside = 0, fluid = 0;
  for (std::size_t i = g.root().particles.nBound; i < g.root().particles.size(); ++i) {
    const Real3 x = g.root().particles.pos[i], v = g.root().particles.vel[i];
    const bool in = x.x <= 0.25;
    inside += in, ++fluid;
    EXPECT_DOUBLE_EQ(v.x, in ? 0.0 : 1.0) << x.x;
    EXPECT_DOUBLE_EQ(v.z, in ? 3.0 : 0.0) << x.x;
  }
  EXPECT_GT(inside, 0u);
  EXPECT_LT(inside, fluid);
}

// <simulationdomain> as DualSPHysics reads it: "default - X" lowers posmin, "default + X" raises
// posmax; the inward signs are refused.
TEST_F(GeneratorTest, SimulationDomainIncrementsGrowTheDomain) {
  Spec s;
  s.mainlist = kFluidCube;
  s.params =
      R"(<simulationdomain><posmin z="default - 0.3" x="default - 50%" /><posmax y="default + 0.2" /></simulationdomain>)";
  const GeneratedCase plain = [&] {
    Spec t = s;
    t.params.clear();
    return gen(t);
  }();
  const GeneratedCase g = gen(s);
  const SimParams &p0 = plain.root().params, &p = g.root().params;
  EXPECT_NEAR(p.domainMin.z, p0.domainMin.z - 0.3, 1e-12);
  EXPECT_LT(p.domainMin.x, p0.domainMin.x - 0.1);  // half the fluid's extent lower
  EXPECT_NEAR(p.domainMax.y, p0.domainMax.y + 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(p.domainMax.z, p0.domainMax.z);
  s.params = R"(<simulationdomain><posmin z="default + 0.3" /></simulationdomain>)";
  EXPECT_NE(errorOf(s).find("would shrink the domain; posmin grows it with 'default - X'"), std::string::npos)
      << errorOf(s);
  s.params = R"(<simulationdomain><posmax z="default - 10%" /></simulationdomain>)";
  EXPECT_NE(errorOf(s).find("posmax grows it with 'default + X'"), std::string::npos) << errorOf(s);
}

TEST_F(GeneratorTest, Refusals) {
  Spec s;
  s.mainlist = "<setmkbound mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 0.1);
  EXPECT_NE(errorOf(s).find("case has no fluid particles"), std::string::npos);

  s.mainlist = kFluidCube + "<setmkbound mk=\"0\"/>\n" + box("solid", 2, 0, 0, 1, 1, 1);
  const std::string outside = errorOf(s);
  EXPECT_NE(outside.find("entirely outside the definition box"), std::string::npos) << outside;
  const std::string text = xml(s);
  const auto at = text.find(R"(x="2.000000")");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_NE(outside.find("Gen_Def.xml:" + std::to_string(line) + ": <drawbox>"), std::string::npos)
      << outside;

  s.mainlist = kFluidCube;
  s.constants = R"(<gravity x="0" y="0" z="0" />)";
  EXPECT_NE(errorOf(s).find("<speedsound value=\"...\" auto=\"false\"/>"), std::string::npos);

  s.constants = "";
  s.params = R"(<simulationdomain><posmax x="0.3" /></simulationdomain>)";
  EXPECT_NE(errorOf(s).find("outside the simulation domain on axis x"), std::string::npos);
}

TEST_F(GeneratorTest, RefusesCasesTooLargeForMemoryBeforeAllocating) {
  Spec s;
  s.pointMax = R"(x="10" y="10" z="10")";
  s.dp = "0.001";
  s.mainlist = kFluidCube;
  const std::string msg = errorOf(s);
  EXPECT_NE(msg.find("1000300030001 lattice nodes"), std::string::npos) << msg;
  EXPECT_EQ(estimateBytesPerParticle(), 200u);
  EXPECT_EQ(latticeNodeCount(read(s)), 1000300030001ull);
}

}  // namespace
}  // namespace vrsph
