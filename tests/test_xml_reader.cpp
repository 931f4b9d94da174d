// XmlCaseReader: DualSPHysics layout, strict values, and errors that name file, line and element.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "TestFiles.h"
#include "case/XmlCaseReader.h"

namespace vrsph {
namespace {

namespace fs = std::filesystem;

// A small valid 3D case; the pieces are spliced in so that each test changes one thing.
std::string caseXml(const std::string& mainlist = "", const std::string& params = "",
                    const std::string& casedefExtra = "", const std::string& constants = "",
                    const std::string& executionExtra = "") {
  return R"XML(<?xml version="1.0" encoding="UTF-8" ?>
<case>
  <casedef>
    <constantsdef>
      <lattice bound="1" fluid="1" />
      <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
      <rhop0 value="1000" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0" auto="true" />
      <coefh value="1.0" />
      <cflnumber value="0.2" />
)XML" + constants +
         R"XML(
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="0.1" units_comment="metres (m)">
        <pointmin x="0" y="0" z="0" />
        <pointmax x="1" y="1" z="1" />
      </definition>
      <commands>
        <mainlist>
          <setshapemode>actual | dp | bound</setshapemode>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.5" y="0.5" z="0.5" />
          </drawbox>
)XML" + mainlist +
         R"XML(
        </mainlist>
      </commands>
    </geometry>
)XML" + casedefExtra +
         R"XML(
  </casedef>
  <execution>
)XML" + executionExtra +
         R"XML(
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="1" />
      <parameter key="Visco" value="0.01" />
      <parameter key="TimeMax" value="1.5" units_comment="seconds" />
      <parameter key="TimeOut" value="0.01" />
)XML" + params +
         R"XML(
    </parameters>
  </execution>
</case>
)XML";
}

class XmlReaderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::testTempDir("vrsph_xml_"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text, const std::string& name = "Case_Def.xml") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // The message of the CaseError that reading `text` throws (fails the test when none is thrown).
  std::string errorOf(const std::string& text) {
    path_ = write(text);
    try {
      readCaseXml(path_);
    } catch (const CaseError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no CaseError";
    return "";
  }

  // Asserts that the error names the file and the line of needle.
  void expectAt(const std::string& msg, const std::string& text, const std::string& needle) {
    EXPECT_NE(msg.find(path_ + ":" + std::to_string(test::lineOf(text, needle)) + ":"), std::string::npos)
        << msg;
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(XmlReaderTest, ReadsTheDualSphysicsLayout) {
  const CaseDef def = readCaseXml(write(caseXml()));
  EXPECT_EQ(def.name, "Case_Def");
  EXPECT_EQ(def.dim, 3);
  EXPECT_DOUBLE_EQ(def.dp, 0.1);
  EXPECT_DOUBLE_EQ(def.pointMax.z, 1.0);
  EXPECT_DOUBLE_EQ(def.constants.gravity.z, -9.81);
  EXPECT_TRUE(def.constants.speedSoundAuto);
  ASSERT_EQ(def.commands.size(), 3u);  // setdrawmode, setmkfluid, drawbox
  EXPECT_EQ(def.commands[2].kind, GeoCommandKind::DrawBox);
  EXPECT_EQ(def.commands[2].faces, unsigned(kFaceSolid));
  EXPECT_DOUBLE_EQ(def.commands[2].size.x, 0.5);
  EXPECT_EQ(def.params.kernel, KernelType::Wendland);
  EXPECT_EQ(def.params.viscoType, ViscoType::Artificial);
  EXPECT_DOUBLE_EQ(def.params.timeMax, 1.5);
}

TEST_F(XmlReaderTest, Detects2DFromEqualY) {
  std::string text = caseXml();
  text.replace(text.find(R"(<pointmax x="1" y="1")"), 21, R"(<pointmax x="1" y="0")");
  EXPECT_EQ(readCaseXml(write(text)).dim, 2);
}

TEST_F(XmlReaderTest, MissingAttributeNamesFileAndLine) {
  std::string text = caseXml();
  text.replace(text.find(R"(<definition dp="0.1")"), 20, "<definition");
  const std::string msg = errorOf(text);
  EXPECT_NE(msg.find("missing attribute 'dp'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<definition>"), std::string::npos) << msg;
  expectAt(msg, text, "<definition");
}

TEST_F(XmlReaderTest, BadNumbersAreRejected) {
  for (const std::string bad : {"abc", "1.2.3", "", "1e", "0x1"}) {
    const std::string text =
        caseXml(R"(<drawsphere radius="0.1"><point x=")" + bad + R"(" y="0" z="0"/></drawsphere>)");
    const std::string msg = errorOf(text);
    EXPECT_NE(msg.find("bad number '" + bad + "' for attribute x"), std::string::npos) << msg;
    expectAt(msg, text, "<drawsphere");
  }
}

TEST_F(XmlReaderTest, UnknownElementListsWhatWasExpected) {
  const std::string text = caseXml("<drawbx><point x=\"0\" y=\"0\" z=\"0\"/></drawbx>");
  const std::string msg = errorOf(text);
  EXPECT_NE(msg.find("unknown element <drawbx> in <mainlist>; expected one of:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<drawbox>"), std::string::npos) << msg;
  expectAt(msg, text, "<drawbx>");
}

TEST_F(XmlReaderTest, UnknownParameterKeyIsAnError) {
  const std::string text = caseXml("", R"(<parameter key="Viscoo" value="0.1" />)");
  const std::string msg = errorOf(text);
  EXPECT_NE(msg.find("unknown parameter key 'Viscoo'"), std::string::npos) << msg;
  expectAt(msg, text, "key=\"Viscoo\"");
}

TEST_F(XmlReaderTest, UnknownAttributeIsAnError) {
  const std::string text = caseXml("<setmkbound mk=\"0\" mkk=\"1\" />");
  const std::string msg = errorOf(text);
  EXPECT_NE(msg.find("unknown attribute 'mkk'"), std::string::npos) << msg;
  expectAt(msg, text, "mkk=");
}

TEST_F(XmlReaderTest, UnderscoreElementsAreComments) {
  const std::string text = caseXml(R"(<_drawbx whatever="x"><nonsense/></_drawbx>)",
                                   R"(<_parameter key="Nonsense" value="abc" />)", "<_vres/>");
  const CaseDef def = readCaseXml(write(text));
  EXPECT_EQ(def.commands.size(), 3u);
  EXPECT_TRUE(def.warnings.size() == 1u) << "only setshapemode warns";
}

TEST_F(XmlReaderTest, UnsupportedDualSphysicsPartsWarn) {
  const std::string text = caseXml("<shapeout file=\"\" />",
                                   R"(<parameter key="RigidAlgorithm" value="1" />
                                      <parameter key="SavePosDouble" value="0" />)",
                                   "<normals><distanceh value=\"2\"/></normals><vres/>", "",
                                   "<special><floatings/><_gauges/><damping/></special>");
  const CaseDef def = readCaseXml(write(text));
  const auto has = [&](const std::string& w) {
    for (const std::string& s : def.warnings)
      if (s.rfind(w, 0) == 0) return true;
    return false;
  };
  for (const char* w :
       {"ignored: setshapemode", "<normals> without <geometryfile>", "ignored: vres",
        "ignored: special/floatings", "ignored: special/damping", "ignored: parameter RigidAlgorithm"})
    EXPECT_TRUE(has(w)) << w;
  EXPECT_FALSE(has("ignored: special/_gauges"));
  EXPECT_FALSE(has("ignored: parameter SavePosDouble"));  // harmless: no warning
  EXPECT_EQ(def.warnings.size(), 6u);
}

TEST_F(XmlReaderTest, ReadsParametersAndDomain) {
  const CaseDef def = readCaseXml(write(caseXml("", R"(
      <parameter key="ViscoTreatment" value="3" />
      <parameter key="Visco" value="1e-6" />
      <parameter key="DensityDT" value="2" />
      <parameter key="Shifting" value="3" />
      <parameter key="ShiftCoef" value="-2" />
      <parameter key="ZPeriodicIncX" value="0" />
      <simulationdomain>
        <posmin x="default" y="default - 10%" z="-0.5" />
        <posmax x="default + 50%" y="default + 0.1" />
      </simulationdomain>)")));
  const Parameters& p = def.params;
  EXPECT_EQ(p.viscoType, ViscoType::Laminar);
  EXPECT_DOUBLE_EQ(p.visco, 1e-6);
  EXPECT_EQ(p.densityDT, DensityDiffusionType::Fourtakas);
  EXPECT_EQ(p.shifting, ShiftingMode::Full);
  EXPECT_TRUE(p.periodic[2] && !p.periodic[0] && !p.periodic[1]);
  EXPECT_TRUE(p.domain.posMin[0].useDefault);
  EXPECT_DOUBLE_EQ(p.domain.posMin[0].value, 0);
  EXPECT_TRUE(p.domain.posMin[1].percent);
  EXPECT_DOUBLE_EQ(p.domain.posMin[1].value, -10);
  EXPECT_FALSE(p.domain.posMin[2].useDefault);
  EXPECT_DOUBLE_EQ(p.domain.posMin[2].value, -0.5);
  EXPECT_TRUE(p.domain.posMax[0].percent);
  EXPECT_DOUBLE_EQ(p.domain.posMax[0].value, 50);
  EXPECT_FALSE(p.domain.posMax[1].percent);
  EXPECT_DOUBLE_EQ(p.domain.posMax[1].value, 0.1);
  EXPECT_TRUE(p.domain.posMax[2].useDefault);
}

// DualSPHysics's numbering (JSph::LoadConfigParameters): 1 artificial, 2 laminar + SPS, 3 laminar.
// Without an SPS model, 2 runs laminar and says so; keys this solver does not apply warn.
TEST_F(XmlReaderTest, DualSPHysicsKeysThatDoNotApplyWarn) {
  const CaseDef laminar = readCaseXml(write(caseXml("", R"(<parameter key="ViscoTreatment" value="3" />)")));
  EXPECT_EQ(laminar.params.viscoType, ViscoType::Laminar);
  EXPECT_TRUE(std::none_of(laminar.warnings.begin(), laminar.warnings.end(), [](const std::string& w) {
    return w.find("ViscoTreatment") != std::string::npos;
  }));
  const CaseDef sps = readCaseXml(
      write(caseXml("", R"(<parameter key="ViscoTreatment" value="2" />
      <parameter key="DtIni" value="1e-4" /><parameter key="NoPenetration" value="1" />
      <parameter key="#Shifting" value="oops" />)",
                    R"(<initials><velocity mkfluid="0" x="1" y="0" z="0" active="false" /></initials>)")));
  EXPECT_EQ(sps.params.viscoType, ViscoType::Laminar);
  EXPECT_TRUE(sps.initials.velocities.empty());
  const auto warned = [&](const std::string& what) {
    return std::any_of(sps.warnings.begin(), sps.warnings.end(),
                       [&](const std::string& w) { return w.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(warned("laminar + SPS; VRSPH has no SPS turbulence model"));
  EXPECT_TRUE(warned("DtIni is read but not applied"));
  EXPECT_TRUE(warned("NoPenetration"));
  EXPECT_TRUE(warned("parameter #Shifting (commented out)"));
  const std::string msg = errorOf(caseXml(
      "", "",
      R"(<initials><velocity mkfluid="0"><direction x="1" y="0" z="0" /><velocity2 v="1" v2="3" z="1" z2="2" /></velocity></initials>)"));
  EXPECT_NE(msg.find("<velocity2> (a linear or parabolic velocity profile) is not supported"),
            std::string::npos)
      << msg;
}

// A refused case still shows the warnings gathered before the error (vrsph gencase and run print
// them first), so that a DualSPHysics case's problems do not come one per attempt.
// DualSPHysics defaults StepAlgorithm to Verlet and requires Visco, TimeMax, TimeOut: an absent
// one says what VRSPH uses instead.
TEST_F(XmlReaderTest, AnAbsentKeyWithAnotherDefaultWarns) {
  std::string text = caseXml();
  const std::string step = R"(<parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />)";
  ASSERT_NE(text.find(step), std::string::npos);
  text.erase(text.find(step), step.size());
  const CaseDef def = readCaseXml(write(text));
  EXPECT_EQ(def.params.stepAlgorithm, StepAlgorithm::Symplectic);
  EXPECT_TRUE(std::any_of(def.warnings.begin(), def.warnings.end(), [](const std::string& w) {
    return w.find(
               "parameter StepAlgorithm not given: VRSPH uses 2 (symplectic); DualSPHysics's default is 1") !=
           std::string::npos;
  }));
}

TEST_F(XmlReaderTest, DualSPHysicsInoutFormSaysWhatVrsphReads) {
  const std::string msg = errorOf(caseXml("", "", "", "", R"(<special><inout>
      <memoryresize size0="2" size="4" />
      <inoutzone><layers value="4" /></inoutzone></inout></special>)"));
  EXPECT_NE(msg.find("<memoryresize>: this is DualSPHysics's <inout> form"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<particles mkfluid= direction=>"), std::string::npos) << msg;
}

TEST_F(XmlReaderTest, AnErrorCarriesTheWarningsBeforeIt) {
  path_ = write(caseXml("", R"(<parameter key="NoSuchKey" value="1" />)", "<floatings />"));
  try {
    readCaseXml(path_);
    ADD_FAILURE() << "no CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter key 'NoSuchKey'"), std::string::npos) << e.what();
    EXPECT_TRUE(std::any_of(e.warnings().begin(), e.warnings().end(), [](const std::string& w) {
      return w.find("ignored: floatings") != std::string::npos;
    }));
  }
}

TEST_F(XmlReaderTest, ViscoZeroMeansNone) {
  const CaseDef def = readCaseXml(write(caseXml("", R"(<parameter key="Visco" value="0" />)")));
  EXPECT_EQ(def.params.viscoType, ViscoType::None);
}

TEST_F(XmlReaderTest, RejectsUnsupportedAndOutOfRangeValues) {
  const std::pair<std::string, std::string> cases[] = {
      {caseXml("", R"(<parameter key="SlipMode" value="4" />)"), "[1, 3]"},
      {caseXml("", R"(<parameter key="XPeriodicIncZ" value="0.5" />)"), "periodic increments not supported"},
      {caseXml("", R"(<parameter key="Kernel" value="1.5" />)"), "must be an integer"},
      {caseXml("", R"(<parameter key="TimeMax" value="0" />)"), "TimeMax must be > 0"},
      {caseXml("", "", "", R"(<cflnumber value="1.5" />)"), "cflnumber must be in (0, 1]"},
      {caseXml("", "", "", R"(<lattice bound="2" fluid="1" />)"), "lattice bound=2"},
      {caseXml("", "", "", R"(<rhop0 value="-1" />)"), "value must be > 0"},
      {caseXml(R"(<drawbox><point x="0" y="0" z="0"/><size x="0" y="0" z="0"/></drawbox>)"), "not be zero"},
      {caseXml(R"(<drawbox><point x="0" y="0" z="0"/><size x="-1" y="1" z="1"/></drawbox>)"),
       "size must be >= 0"},
      {caseXml(R"(<drawsphere radius="0"><point x="0" y="0" z="0"/></drawsphere>)"), "radius must be > 0"},
      {caseXml(
           R"(<drawbox><boxfill>botom</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="1"/></drawbox>)"),
       "bad boxfill 'botom'"},
      {caseXml(R"(<fillbox x="0.5" y="0.5" z="0.5"><modefill>full</modefill><point x="0" y="0" z="0"/>
                  <size x="1" y="1" z="1"/></fillbox>)"),
       "modefill 'full' is not supported"},
      {caseXml("<move x=\"1\" y=\"0\" z=\"0\"/>"), "does not support yet"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string msg = errorOf(text);
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
  std::string text = caseXml();
  text.replace(text.find(R"(dp="0.1")"), 8, R"(dp="-0.1")");
  EXPECT_NE(errorOf(text).find("dp must be > 0"), std::string::npos);
}

TEST_F(XmlReaderTest, ReadsGeometryCommands) {
  const CaseDef def = readCaseXml(write(caseXml(R"(
      <setmkbound mk="3" />
      <drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="0" z="0"/><size x="1" y="1" z="1"/></drawbox>
      <setdrawmode mode="face" />
      <drawcylinder radius="0.1"><point x="0.5" y="0" z="0.5"/><point x="0.5" y="1" z="0.5"/></drawcylinder>
      <setmkvoid />
      <fillbox x="0.5" y="0.4" z="0.3"><modefill>void</modefill><point x="0" y="0" z="0"/>
        <size x="1" y="1" z="1"/></fillbox>)")));
  ASSERT_EQ(def.commands.size(), 9u);
  EXPECT_EQ(def.commands[3].kind, GeoCommandKind::SetMkBound);
  EXPECT_EQ(def.commands[3].mk, 3);
  EXPECT_EQ(def.commands[4].faces, unsigned(kFaceBottom | kFaceLeft | kFaceRight));
  EXPECT_EQ(def.commands[5].mode, DrawMode::Face);
  EXPECT_DOUBLE_EQ(def.commands[6].point2.y, 1.0);
  EXPECT_EQ(def.commands[7].kind, GeoCommandKind::SetMkVoid);
  EXPECT_DOUBLE_EQ(def.commands[8].seed.z, 0.3);
  EXPECT_GT(def.commands[8].loc.line, 0);
}

TEST_F(XmlReaderTest, ReadsInitials) {
  const CaseDef def = readCaseXml(write(caseXml("", "",
                                                R"(<initials><velocity mkfluid="0" x="1" y="0" z="-2" />
      <taylorgreen mkfluid="0" u0="0.5" length="2" /></initials>)")));
  ASSERT_EQ(def.initials.velocities.size(), 1u);
  EXPECT_DOUBLE_EQ(def.initials.velocities[0].velocity.z, -2);
  EXPECT_TRUE(def.initials.taylorGreen.enabled);
  EXPECT_DOUBLE_EQ(def.initials.taylorGreen.length, 2);
}

TEST_F(XmlReaderTest, SyntaxErrorAndMissingFile) {
  const std::string msg = errorOf("<case>\n<casedef>\n</case>\n");
  EXPECT_NE(msg.find("XML syntax error"), std::string::npos) << msg;
  try {
    readCaseXml((dir_ / "nope.xml").string());
    ADD_FAILURE();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST_F(XmlReaderTest, LocalTimeSteppingElement) {
  {  // absent: off, with the defaults the driver uses when it is turned on
    const CaseDef c = readCaseXml(write(caseXml()));
    EXPECT_FALSE(c.lts.active);
    EXPECT_EQ(c.lts.rule, LevelRule::Round);
    EXPECT_EQ(c.lts.maxLevelDiff, 1);
  }
  const CaseDef c = readCaseXml(write(
      caseXml("", "", "", "", R"(<lts active="true" levelrule="floor" maxleveldiff="2" maxlevel="4" />)")));
  EXPECT_TRUE(c.lts.active);
  EXPECT_EQ(c.lts.rule, LevelRule::Floor);
  EXPECT_EQ(c.lts.maxLevelDiff, 2);
  EXPECT_EQ(c.lts.maxLevel, 4);
  EXPECT_FALSE(readCaseXml(write(caseXml("", "", "", "", R"(<lts active="false" />)"))).lts.active);
  EXPECT_TRUE(readCaseXml(write(caseXml("", "", "", "", R"(<lts />)"))).lts.active);
}

TEST_F(XmlReaderTest, LocalTimeSteppingErrorsNameFileAndLine) {
  for (const std::string bad :
       {R"(<lts levelrule="ceil" />)", R"(<lts maxleveldiff="0" />)", R"(<lts maxlevel="1.5" />)",
        R"(<lts active="yes" />)", R"(<lts rule="round" />)"}) {
    const std::string text = caseXml("", "", "", "", bad);
    const std::string msg = errorOf(text);
    EXPECT_FALSE(msg.empty()) << bad;
    expectAt(msg, text, "<lts");
  }
  const std::string text = caseXml("", "", "", "", R"(<lts levelrule="ceil" />)");
  const std::string msg = errorOf(text);
  EXPECT_NE(msg.find("bad levelrule 'ceil'; expected round or floor"), std::string::npos) << msg;
}

}  // namespace
}  // namespace vrsph
