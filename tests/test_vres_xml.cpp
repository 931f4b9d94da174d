// <casedef><vres>: the DualSPHysics v5.4 bufferbox syntax, defaults, skipped and unsupported parts,
// and errors that name file and line.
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

// A small 2D case (x-z plane) with `vres` spliced into <casedef> and `params` into <parameters>.
std::string caseXml(const std::string& vres, const std::string& params = "") {
  return R"XML(<?xml version="1.0" encoding="UTF-8" ?>
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" />
      <rhop0 value="1000" />
      <coefh value="1.0" />
    </constantsdef>
    <geometry>
      <definition dp="0.02">
        <pointmin x="-1" y="0" z="-1" />
        <pointmax x="6" y="0" z="1" />
      </definition>
      <commands>
        <mainlist>
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.5" y="0" z="0.5" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
)XML" + vres +
         R"XML(
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Visco" value="0.01" />
      <parameter key="TimeMax" value="1" />
      <parameter key="TimeOut" value="0.1" />
)XML" + params +
         R"XML(
    </parameters>
  </execution>
</case>
)XML";
}

class VresXmlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::testTempDir("vrsph_vres_");
    path_ = (dir_ / "Case_Def.xml").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  CaseDef read(const std::string& text) {
    std::ofstream(path_) << text;
    return readCaseXml(path_);
  }

  // Asserts that reading text throws a CaseError at the line of needle whose message holds what.
  void expectError(const std::string& text, const std::string& needle, const std::string& what) {
    try {
      read(text);
      ADD_FAILURE() << "no CaseError for " << what;
    } catch (const CaseError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path_ + ":" + std::to_string(test::lineOf(text, needle)) + ":"), std::string::npos)
          << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  }

  static bool warned(const CaseDef& def, const std::string& prefix) {
    return std::any_of(def.warnings.begin(), def.warnings.end(),
                       [&](const std::string& w) { return w.rfind(prefix, 0) == 0; });
  }

  fs::path dir_;
  std::string path_;
};

// The first example of DualSPHysics's doc/xml_format/_FmtXML__VRes.xml.
TEST_F(VresXmlTest, ReadsTheDualSphysicsTemplate) {
  const std::string text = caseXml(R"XML(
    <vres active="true">
      <buffsizeh v="2.5" comment="Buffer size according to H (H*v) (default v=2)" />
      <bufferbox active="true">
        <point x="3" y="0" z="-0.25" />
        <size x="1.5" y="0" z="0.75" />
        <dpratio v="2.0" comment="Refinement ratio" />
      </bufferbox>
      <bufferbox>
        <point x="3" y="0" z="-0.25" />
        <endpoint x="4.5" y="0" z="0.5" />
        <dpratio v="4" comment="Refinement ratio" />
        <buffsizeh v="3" comment="Buffer size according to H (H*v) (default v=2)" />
        <overlappingh v="2.5" comment="Overlapping size according to H (H*v) (default v=0)" />
      </bufferbox>
    </vres>)XML");
  const CaseDef def = read(text);
  const VresDef& v = def.vres;
  EXPECT_TRUE(v.present);
  EXPECT_EQ(v.loc.line, test::lineOf(text, "<vres"));
  EXPECT_DOUBLE_EQ(v.buffSizeH, 2.5);
  ASSERT_EQ(v.boxes.size(), 2u);
  const VresBoxDef& a = v.boxes[0];
  EXPECT_DOUBLE_EQ(a.dpRatio, 2);
  EXPECT_DOUBLE_EQ(a.point.x, 3);
  EXPECT_DOUBLE_EQ(a.point.z, -0.25);
  EXPECT_DOUBLE_EQ(a.size.x, 1.5);
  EXPECT_DOUBLE_EQ(a.size.z, 0.75);
  EXPECT_EQ(a.loc.line, test::lineOf(text, "<bufferbox active"));
  EXPECT_EQ(a.loc.file, path_);
  const VresBoxDef& b = v.boxes[1];
  EXPECT_DOUBLE_EQ(b.dpRatio, 4);
  EXPECT_DOUBLE_EQ(b.size.x, 1.5);  // from <endpoint>
  EXPECT_DOUBLE_EQ(b.size.z, 0.75);
  EXPECT_DOUBLE_EQ(b.buffSizeH, 3);
  EXPECT_DOUBLE_EQ(b.overlappingH, 2.5);
  EXPECT_TRUE(def.warnings.empty()) << def.warnings.front();
}

// The "more than 2 levels" example, plus a sibling.
TEST_F(VresXmlTest, ReadsNestedBoxes) {
  const CaseDef def = read(caseXml(R"(
    <vres>
      <bufferbox>
        <point x="-0.30" y="0" z="-0.51" />
        <size x="1.5" y="0.0" z="1" />
        <dpratio v="2.0" comment="Refinement ratio"/>
        <bufferbox>
          <point x="-0.10" y="0" z="-0.250"/>
          <size x="0.75" y="0.0" z="0.5" />
          <dpratio v="2.0" comment="Refinement ratio"/>
          <bufferbox>
            <point x="0" y="0" z="0"/>
            <size x="0.1" y="0" z="0.1" />
            <dpratio v="3"/>
          </bufferbox>
        </bufferbox>
      </bufferbox>
      <bufferbox>
        <point x="3" y="0" z="0"/>
        <size x="1" y="0" z="0.5" />
        <dpratio v="2"/>
      </bufferbox>
    </vres>)"));
  const auto& boxes = def.vres.boxes;
  ASSERT_EQ(boxes.size(), 2u);
  ASSERT_EQ(boxes[0].children.size(), 1u);
  ASSERT_EQ(boxes[0].children[0].children.size(), 1u);
  EXPECT_TRUE(boxes[1].children.empty());
  EXPECT_DOUBLE_EQ(boxes[0].children[0].point.x, -0.1);
  EXPECT_DOUBLE_EQ(boxes[0].children[0].size.x, 0.75);
  EXPECT_DOUBLE_EQ(boxes[0].children[0].children[0].dpRatio, 3);
  EXPECT_DOUBLE_EQ(boxes[1].point.x, 3);
}

TEST_F(VresXmlTest, Defaults) {
  const CaseDef def = read(caseXml(R"(
    <vres>
      <bufferbox>
        <point x="3" y="0" z="-0.25" />
        <size x="1.5" y="0" z="0.75" />
        <dpratio v="2" />
      </bufferbox>
    </vres>)"));
  const VresDef& v = def.vres;
  EXPECT_TRUE(v.present);
  EXPECT_DOUBLE_EQ(v.buffSizeH, 2);
  EXPECT_DOUBLE_EQ(v.boxes[0].buffSizeH, 2);
  EXPECT_DOUBLE_EQ(v.boxes[0].overlappingH, 0);
  EXPECT_EQ(v.order, 1);
  EXPECT_EQ(v.method, VresMethod::Liu);
  EXPECT_DOUBLE_EQ(v.threshold, 100);
}

TEST_F(VresXmlTest, WithoutVresNothingIsPresent) {
  const CaseDef def = read(caseXml(""));
  EXPECT_FALSE(def.vres.present);
  EXPECT_TRUE(def.vres.boxes.empty());
}

TEST_F(VresXmlTest, InactiveAndCommentedBoxesAreSkipped) {
  const CaseDef def = read(caseXml(R"(
    <vres>
      <bufferbox active="false"><nonsense/></bufferbox>
      <_bufferbox><dpratio v="0"/></_bufferbox>
      <bufferbox>
        <_point x="1" y="0" z="0" />
        <point x="3" y="0" z="-0.25" />
        <size x="1.5" y="0" z="0.75" />
        <dpratio v="2" />
        <bufferbox active="false" />
      </bufferbox>
    </vres>)"));
  ASSERT_EQ(def.vres.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(def.vres.boxes[0].point.x, 3);
  EXPECT_TRUE(def.vres.boxes[0].children.empty());
  EXPECT_TRUE(def.warnings.empty());
}

TEST_F(VresXmlTest, InactiveOrEmptyVres) {
  const CaseDef off = read(caseXml(R"(<vres active="false"><bufferbox/></vres>)"));
  EXPECT_FALSE(off.vres.present);
  EXPECT_TRUE(off.warnings.empty());
  const CaseDef empty = read(caseXml(R"(<vres><bufferbox active="false"/></vres>)"));
  EXPECT_FALSE(empty.vres.present);
  EXPECT_TRUE(warned(empty, "ignored: vres"));
}

TEST_F(VresXmlTest, UnsupportedPartsWarn) {
  // The tracking example of the template (its dpratio is written value=, which is taken too).
  const CaseDef def = read(caseXml(R"(
    <vres>
      <simulationdomain><posmin x="default"/></simulationdomain>
      <extra><key a="1"/></extra>
      <bufferbox>
        <point x="-0.30" y="0" z="-0.51" />
        <size x="1.5" y="0.0" z="1" />
        <dpratio value="2.0" comment="Refinement ratio"/>
        <bufferbox>
          <point x="-0.10" y="0" z="-0.250"/>
          <size x="0.75" y="0.0" z="0.5" />
          <dpratio v="2.0" comment="Refinement ratio"/>
          <tracking mkbound="1" comment="Reference to moving or floating object"/>
          <simulationdomain useparent="false">
            <posmin x="default - 25%" y="default" z="default - 10%" />
            <posmax x="default + 25%" y="default" z="default + 10%" />
          </simulationdomain>
          <transform><move x="1" y="0" z="0"/></transform>
          <extra><mine v="1"/></extra>
        </bufferbox>
      </bufferbox>
    </vres>)"));
  EXPECT_DOUBLE_EQ(def.vres.boxes[0].dpRatio, 2);
  for (const char* w : {"ignored: vres tracking", "ignored: vres transform", "ignored: vres simulationdomain",
                        "ignored: vres extra"})
    EXPECT_TRUE(warned(def, w)) << w;
  EXPECT_EQ(def.warnings.size(), 6u);
}

TEST_F(VresXmlTest, ReadsVresParameters) {
  const CaseDef def = read(caseXml("", R"(
      <parameter key="VResOrder" value="0" />
      <parameter key="VResMethod" value="1" />
      <parameter key="VResThreshold" value="50" />
      <parameter key="VResFast" value="1" />)"));
  EXPECT_EQ(def.vres.order, 0);
  EXPECT_EQ(def.vres.method, VresMethod::Mls);
  EXPECT_DOUBLE_EQ(def.vres.threshold, 50);
  EXPECT_TRUE(warned(def, "ignored: parameter VResFast"));
  EXPECT_TRUE(warned(def, "parameter VResMethod is read but not applied"));
  EXPECT_TRUE(warned(def, "parameter VResThreshold is read but not applied"));
  EXPECT_EQ(read(caseXml("", R"(<parameter key="VResOrder" value="2" />)")).vres.order, 2);
  const std::string third = caseXml("", R"(<parameter key="VResOrder" value="3" />)");
  expectError(third, "VResOrder", "must be an integer in [0, 2]");
  const std::string zero = caseXml("", R"(<parameter key="VResThreshold" value="0" />)");
  expectError(zero, "VResThreshold", "must be > 0");
  EXPECT_FALSE(def.vres.midStepRefill);
  EXPECT_TRUE(read(caseXml("", R"(<parameter key="VResMidStepRefill" value="1" />)")).vres.midStepRefill);
  expectError(caseXml("", R"(<parameter key="VResMidStepRefill" value="2" />)"), "VResMidStepRefill",
              "must be an integer in [0, 1]");
}

// A box holding `inner`, marked comment="bad" so that a test can find its line.
std::string badBox(const std::string& inner) {
  return caseXml("<vres>\n      <bufferbox comment=\"bad\">\n" + inner + "\n      </bufferbox>\n    </vres>");
}
const char* const kPoint = "<point x=\"3\" y=\"0\" z=\"-0.25\" />\n";
const char* const kSize = "<size x=\"1.5\" y=\"0\" z=\"0.75\" />\n";
const char* const kRatio = "<dpratio v=\"2\" />\n";

TEST_F(VresXmlTest, MissingDpratioIsAnError) {
  expectError(badBox(std::string(kPoint) + kSize), "comment=\"bad\"", "missing element <dpratio>");
}

TEST_F(VresXmlTest, MissingPointOrExtentIsAnError) {
  expectError(badBox(std::string(kSize) + kRatio), "comment=\"bad\"", "missing element <point>");
  expectError(badBox(std::string(kPoint) + kRatio), "comment=\"bad\"", "<size> or <endpoint>");
}

TEST_F(VresXmlTest, SizeAndEndpointTogetherIsAnError) {
  expectError(badBox(std::string(kPoint) + kSize + kRatio + R"(<endpoint x="4" y="0" z="0" />)"),
              "comment=\"bad\"", "not both");
}

TEST_F(VresXmlTest, UnknownChildIsAnError) {
  const std::string text = badBox(std::string(kPoint) + kSize + kRatio + R"(<sizes x="1" y="0" z="1" />)");
  expectError(text, "<sizes", "unknown element <sizes> in <bufferbox>");
  expectError(caseXml("<vres><bufferboxx/></vres>"), "<bufferboxx", "unknown element <bufferboxx> in <vres>");
}

TEST_F(VresXmlTest, BadValuesAreErrors) {
  expectError(badBox(std::string(kPoint) + kSize + R"(<dpratio v="1" />)"), "<dpratio",
              "dpratio must be > 1");
  expectError(badBox(std::string(kPoint) + kSize + R"(<dpratio />)"), "<dpratio", "missing attribute 'v'");
  expectError(badBox(std::string(kPoint) + kSize + R"(<dpratio v="abc" />)"), "<dpratio", "bad number 'abc'");
  expectError(badBox(std::string(kPoint) + kSize + kRatio + R"(<dpratio v="3" />)"), "<dpratio v=\"3\"",
              "a second <dpratio>");
  expectError(badBox(std::string(kPoint) + kSize + kRatio + R"(<buffsizeh v="0" />)"), "<buffsizeh",
              "buffsizeh must be > 0");
  expectError(badBox(std::string(kPoint) + kSize + kRatio + R"(<overlappingh v="-1" />)"), "<overlappingh",
              "overlappingh must be >= 0");
  expectError(badBox(std::string(kPoint) + kRatio + R"(<size x="-1" y="0" z="1" />)"), "<size x=\"-1\"",
              "size.x must be >= 0");
  expectError(badBox(std::string(kPoint) + kRatio + R"(<endpoint x="4" y="0" z="-1" />)"), "<endpoint",
              "endpoint.z is below point.z");
  expectError(badBox(std::string(kPoint) + kRatio + R"(<size x="1" z="1" />)"), "<size x=\"1\" z",
              "missing attribute 'y'");
  expectError(caseXml(R"(<vres><bufferbox id="1"/></vres>)"), "<bufferbox", "unknown attribute 'id'");
  expectError(caseXml("<vres/>\n<vres comment=\"2\"/>"), "comment=\"2\"", "a second <vres>");
}

}  // namespace
}  // namespace vrsph
