// decomposeDomain: boxes snapped outward to the parent's half nodes, rounded buffers and margins, the holes
// cut in the parents, depth-first numbering, and the case errors for what does not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "case/CaseError.h"
#include "case/VresGeometry.h"

namespace vrsph {
namespace {

constexpr double kEps = 1e-12;

// 2D (x-z) case, dp 0.02 over [0, 2.2] x [0, 1], with h = 2 dp so that every h is a multiple of dp.
CaseDef case2D() {
  CaseDef def;
  def.file = "case.xml";
  def.dim = 2;
  def.dp = 0.02;
  def.pointMin = {0, 0, 0};
  def.pointMax = {2.2, 0, 1};
  def.definitionLoc = {"case.xml", 5, "definition"};
  return def;
}
constexpr real kH2D = 0.04;

VresBoxDef box(Real3 point, Real3 size, real ratio = 2, int line = 10) {
  VresBoxDef b;
  b.point = point;
  b.size = size;
  b.dpRatio = ratio;
  b.loc = {"case.xml", line, "bufferbox"};
  return b;
}

CaseDef with(CaseDef def, std::vector<VresBoxDef> boxes) {
  def.vres.present = true;
  def.vres.boxes = std::move(boxes);
  return def;
}

// The CaseError message of decomposing def; it must point at line.
std::string errorOf(const CaseDef& def, real h, int line) {
  try {
    decomposeDomain(def, h);
  } catch (const CaseError& e) {
    EXPECT_EQ(e.loc().line, line) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no CaseError";
  return "";
}

// (x - origin) / dp is k + 1/2.
bool onHalfNode(real x, real origin, real dp) {
  const double t = (x - origin) / dp - 0.5;
  return std::abs(t - std::round(t)) < 1e-9;
}

TEST(VresGeometry, WithoutVresOneRootWithoutInterfaces) {
  const auto g = decomposeDomain(case2D(), kH2D);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_TRUE(g[0].root);
  EXPECT_EQ(g[0].index, 0);
  EXPECT_EQ(g[0].parent, -1);
  EXPECT_EQ(g[0].depth, 0);
  EXPECT_DOUBLE_EQ(g[0].dp, 0.02);
  EXPECT_DOUBLE_EQ(g[0].h, kH2D);
  EXPECT_TRUE(g[0].interfaces.empty());
  EXPECT_DOUBLE_EQ(g[0].boxHi.x, 2.2);
  EXPECT_DOUBLE_EQ(g[0].gridMax.z, 1);
  EXPECT_EQ(g[0].loc.line, 5);
}

TEST(VresGeometry, SnapsOutwardToHalfNodesIn2D) {
  const auto g = decomposeDomain(with(case2D(), {box({0.503, 0.3, 0.2}, {0.4, 0.7, 0.35})}), kH2D);
  ASSERT_EQ(g.size(), 2u);
  const SubdomainGeometry& c = g[1];
  EXPECT_FALSE(c.root);
  EXPECT_EQ(c.parent, 0);
  EXPECT_EQ(c.depth, 1);
  EXPECT_DOUBLE_EQ(c.dp, 0.01);
  EXPECT_DOUBLE_EQ(c.h, 0.02);
  // Outward to the parent's half nodes (0.01 + k 0.02), which are the child's too: its lattice
  // is half a child dp off the parent's.
  EXPECT_NEAR(c.origin.x, 0.005, kEps);
  EXPECT_NEAR(c.origin.z, 0.005, kEps);
  EXPECT_NEAR(c.boxLo.x, 0.49, kEps);
  EXPECT_NEAR(c.boxHi.x, 0.91, kEps);
  EXPECT_NEAR(c.boxLo.z, 0.19, kEps);  // 0.2 lies on a parent node: half a spacing out
  EXPECT_NEAR(c.boxHi.z, 0.55, kEps);  // already a half node
  EXPECT_EQ(c.boxLo.y, 0);             // the flat axis is left alone
  EXPECT_EQ(c.boxHi.y, 0);
  EXPECT_EQ(c.gridMin.y, 0);
  EXPECT_EQ(c.gridMax.y, 0);
  for (real v : {c.boxLo.x, c.boxHi.x, c.boxLo.z, c.boxHi.z}) {
    EXPECT_TRUE(onHalfNode(v, 0.005, c.dp)) << v;
    EXPECT_TRUE(onHalfNode(v, 0, g[0].dp)) << v;
    EXPECT_GT(std::abs(std::remainder(v, g[0].dp)), 1e-9) << v << ": a parent particle would sit on it";
  }
  // A corner already on a half node stays.
  const auto again = decomposeDomain(with(case2D(), {box({0.49, 0, 0.19}, {0.42, 0, 0.36})}), kH2D);
  EXPECT_NEAR(again[1].boxLo.x, 0.49, kEps);
  EXPECT_NEAR(again[1].boxHi.z, 0.55, kEps);
}

TEST(VresGeometry, SnapsOutwardToHalfNodesIn3DFromPointMin) {
  CaseDef def;
  def.dim = 3;
  def.dp = 0.1;
  def.pointMin = {-1, -1, -1};
  def.pointMax = {2, 2, 2};
  const auto g = decomposeDomain(with(def, {box({-0.5, -0.52, -0.4}, {1.3, 1.3, 1.3})}), 0.13);
  const SubdomainGeometry& c = g[1];
  EXPECT_NEAR(c.boxLo.x, -0.55, kEps);  // -0.5 lies on a parent node
  EXPECT_NEAR(c.boxHi.x, 0.85, kEps);
  EXPECT_NEAR(c.boxLo.y, -0.55, kEps);
  EXPECT_NEAR(c.boxHi.y, 0.85, kEps);
  EXPECT_NEAR(c.boxLo.z, -0.45, kEps);
  EXPECT_NEAR(c.boxHi.z, 0.95, kEps);
  EXPECT_NEAR(c.origin.y, -0.975, kEps);
  EXPECT_NEAR(c.h, 0.065, kEps);
  // Buffer 2 h = 0.13 holds the 3 rows within it (2.6 dp of 0.05, to the nearest row); the margin
  // 2 h rounds up to 0.15 too.
  ASSERT_EQ(c.interfaces.size(), 1u);
  EXPECT_NEAR(c.interfaces[0].width, 0.15, kEps);
  EXPECT_NEAR(c.interfaces[0].margin, 0.15, kEps);
  EXPECT_NEAR(c.gridMin.y, -0.85, kEps);
  EXPECT_NEAR(c.gridMax.z, 1.25, kEps);
  // The hole: parent buffer 2 * 0.13 (2.6 parent dp, 3 rows) and margin round up to 0.3 (3 parent dp).
  ASSERT_EQ(g[0].interfaces.size(), 1u);
  EXPECT_NEAR(g[0].interfaces[0].width, 0.3, kEps);
  EXPECT_NEAR(g[0].interfaces[0].margin, 0.3, kEps);
}

TEST(VresGeometry, InterfacesOfChildAndHole) {
  CaseDef def = with(case2D(), {box({0.5, 0, 0.2}, {0.6, 0, 0.5})});
  def.vres.buffSizeH = 2.2;              // root buffer 0.088 -> 0.08 (4.4 root dp: 4 rows)
  def.vres.boxes[0].buffSizeH = 2.6;     // child buffer 0.052 -> 0.05 (5.2 child dp: 5 rows)
  def.vres.boxes[0].overlappingH = 1.2;  // 0.024, then out to the parent's half nodes
  const auto g = decomposeDomain(def, kH2D);
  const VresBox& own = g[1].interfaces.at(0);
  EXPECT_EQ(own.inside, 1);
  EXPECT_EQ(own.partner, 0);
  EXPECT_NEAR(own.width, 0.05, kEps);
  EXPECT_NEAR(own.margin, 0.04, kEps);
  EXPECT_NEAR(own.lo.x, g[1].boxLo.x, kEps);
  EXPECT_NEAR(own.hi.z, g[1].boxHi.z, kEps);
  EXPECT_NEAR(g[1].gridMin.x, g[1].boxLo.x - 0.09, kEps);
  EXPECT_NEAR(g[1].gridMax.z, g[1].boxHi.z + 0.09, kEps);
  const VresBox& hole = g[0].interfaces.at(0);
  EXPECT_EQ(hole.inside, -1);
  EXPECT_EQ(hole.partner, 1);
  EXPECT_NEAR(hole.width, 0.08, kEps);
  EXPECT_NEAR(hole.margin, 0.08, kEps);
  // The box shrunk by the overlap, snapped outward to the parent's half nodes (spacing 0.02).
  const auto onParentHalfNode = [&](double x, int a) {
    const double k = (x - component(def.pointMin, a)) / 0.02 - 0.5;
    return std::abs(k - std::round(k)) < 1e-6;
  };
  for (int a : {0, 2}) {
    const double lo = component(g[1].boxLo, a) + 0.024, hi = component(g[1].boxHi, a) - 0.024;
    EXPECT_TRUE(onParentHalfNode(component(hole.lo, a), a)) << a;
    EXPECT_TRUE(onParentHalfNode(component(hole.hi, a), a)) << a;
    EXPECT_LE(component(hole.lo, a), lo + kEps);
    EXPECT_GT(component(hole.lo, a), lo - 0.02);
    EXPECT_GE(component(hole.hi, a), hi - kEps);
    EXPECT_LT(component(hole.hi, a), hi + 0.02);
  }
  EXPECT_NEAR(hole.lo.x, 0.51, kEps);  // the box from 0.495: 0.519 out to 0.51
  EXPECT_NEAR(hole.hi.x, 1.09, kEps);
  EXPECT_EQ(hole.lo.y, 0);
  EXPECT_EQ(hole.hi.y, 0);
}

// Root with A (holding A1) and B: numbered 0, A 1, A1 2, B 3.
TEST(VresGeometry, TwoLevelsDepthFirst) {
  VresBoxDef a = box({0.3, 0, 0.15}, {1.0, 0, 0.7}, 2, 10);
  a.children.push_back(box({0.5, 0, 0.35}, {0.3, 0, 0.3}, 2, 11));
  const auto g = decomposeDomain(with(case2D(), {a, box({1.6, 0, 0.3}, {0.4, 0, 0.4}, 2, 14)}), kH2D);
  ASSERT_EQ(g.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(g[i].index, i);
  EXPECT_EQ(g[1].parent, 0);
  EXPECT_EQ(g[2].parent, 1);
  EXPECT_EQ(g[3].parent, 0);
  EXPECT_EQ(g[2].depth, 2);
  EXPECT_EQ(g[2].loc.line, 11);
  EXPECT_DOUBLE_EQ(g[2].dp, 0.005);
  EXPECT_DOUBLE_EQ(g[2].h, 0.01);
  // On A's half nodes (A's lattice is 0.005 off the root's: its half nodes are k 0.01).
  EXPECT_NEAR(g[2].boxLo.x, 0.5, kEps);
  EXPECT_NEAR(g[2].boxHi.z, 0.65, kEps);
  EXPECT_NEAR(g[2].origin.x, 0.0075, kEps);
  ASSERT_EQ(g[0].interfaces.size(), 2u);  // the holes of A and B
  EXPECT_EQ(g[0].interfaces[0].partner, 1);
  EXPECT_EQ(g[0].interfaces[1].partner, 3);
  ASSERT_EQ(g[1].interfaces.size(), 2u);  // own box, then the hole of A1
  EXPECT_EQ(g[1].interfaces[0].inside, 1);
  EXPECT_EQ(g[1].interfaces[1].inside, -1);
  EXPECT_EQ(g[1].interfaces[1].partner, 2);
  EXPECT_NEAR(g[1].interfaces[1].width, 0.04, kEps);  // A's buffsizeh 2 in A's h 0.02
  EXPECT_NEAR(g[1].interfaces[1].margin, 0.04, kEps);
  ASSERT_EQ(g[2].interfaces.size(), 1u);
  EXPECT_EQ(g[2].interfaces[0].partner, 1);
  EXPECT_NEAR(g[2].interfaces[0].width, 0.02, kEps);
  EXPECT_EQ(g[3].interfaces.size(), 1u);
}

// The root's buffer and margin inside A (0.08 + 0.08 = 0.16 deep) interpolate A's fluid, which A1's
// box lacks: A1 must keep 0.16 from A's faces. The flow through such boxes lost 38% of its mass in
// 2 s (docs/design.md, "Nested boxes").
TEST(VresGeometry, NestedBoxMustClearTheGrandparentsBuffer) {
  VresBoxDef a = box({0.3, 0, 0.15}, {1.0, 0, 0.7}, 2, 10);
  a.children.push_back(box({0.5, 0, 0.27}, {0.3, 0, 0.3}, 2, 11));  // 0.12 above A's bottom face
  const std::string msg = errorOf(with(case2D(), {a}), kH2D, 11);
  EXPECT_NE(msg.find("the box lies 0.12 inside its parent <bufferbox> (line 10) on z"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("reach 0.16 into it"), std::string::npos) << msg;
  EXPECT_NE(msg.find("grow its parent by 0.04"), std::string::npos) << msg;
  a.children[0].point.z = 0.31;  // 0.16: the far edge of the root's buffer touches A1's box
  EXPECT_NO_THROW(decomposeDomain(with(case2D(), {a}), kH2D));
}

TEST(VresGeometry, DpratioMustExceedOne) {
  const std::string msg = errorOf(with(case2D(), {box({0.5, 0, 0.2}, {0.6, 0, 0.5}, 1, 12)}), kH2D, 12);
  EXPECT_NE(msg.find("case.xml:12: <bufferbox>: dpratio must be > 1"), std::string::npos) << msg;
}

TEST(VresGeometry, BoxWithoutExtentIsAnError) {
  const std::string msg = errorOf(with(case2D(), {box({0.5, 0, 0.2}, {0.6, 0, 0}, 2, 12)}), kH2D, 12);
  EXPECT_NE(msg.find("no extent on z"), std::string::npos) << msg;
}

TEST(VresGeometry, GrownBoxMustStayInsideItsParent) {
  // Box from 0.05 (a root half node): grown by 0.04 + 0.04 it starts at -0.03, 0.03 below pointmin.x.
  std::string msg = errorOf(with(case2D(), {box({0.05, 0, 0.2}, {0.6, 0, 0.5}, 2, 12)}), kH2D, 12);
  EXPECT_NE(msg.find("on x"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the case domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("by 0.03"), std::string::npos) << msg;
  // A nested box that reaches out of its parent's box on z.
  VresBoxDef a = box({0.3, 0, 0.2}, {1.0, 0, 0.6}, 2, 10);
  a.children.push_back(box({0.5, 0, 0.55}, {0.3, 0, 0.25}, 2, 11));
  msg = errorOf(with(case2D(), {a}), kH2D, 11);
  EXPECT_NE(msg.find("on z"), std::string::npos) << msg;
  EXPECT_NE(msg.find("parent <bufferbox> (line 10)"), std::string::npos) << msg;
}

TEST(VresGeometry, SiblingsMustNotOverlap) {
  // Snapped 0.08 apart (0.81 and 0.89), each grown by 0.08: the extents overlap by 0.08 on x.
  const std::string msg = errorOf(
      with(case2D(), {box({0.3, 0, 0.2}, {0.5, 0, 0.5}, 2, 10), box({0.9, 0, 0.2}, {0.5, 0, 0.5}, 2, 14)}),
      kH2D, 14);
  EXPECT_NE(msg.find("<bufferbox> at line 10"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.08 further apart on x"), std::string::npos) << msg;
  // Touching extents are fine: the second box grown starts where the first grown ends.
  EXPECT_NO_THROW(decomposeDomain(
      with(case2D(), {box({0.3, 0, 0.2}, {0.5, 0, 0.5}, 2, 10), box({0.97, 0, 0.2}, {0.5, 0, 0.5}, 2, 14)}),
      kH2D));
}

TEST(VresGeometry, ParentBufferMustFitInTheHole) {
  // Snapped, the box is 0.21 wide on x and its hole 0.22 (on the root's half nodes); the root's
  // buffer 0.08 and margin 0.08 need 0.32.
  const std::string msg = errorOf(with(case2D(), {box({0.5, 0, 0.2}, {0.2, 0, 0.5}, 2, 12)}), kH2D, 12);
  EXPECT_NE(msg.find("do not fit in the hole on x"), std::string::npos) << msg;
  EXPECT_NE(msg.find("short by 0.1)"), std::string::npos) << msg;
}

TEST(VresGeometry, OverlappingTooLargeLeavesNoHole) {
  CaseDef def = with(case2D(), {box({0.5, 0, 0.2}, {0.6, 0, 0.5}, 2, 12)});
  def.vres.boxes[0].overlappingH = 13;  // 0.26 each side of a 0.51-high box
  const std::string msg = errorOf(def, kH2D, 12);
  EXPECT_NE(msg.find("leaves no hole in the parent on z"), std::string::npos) << msg;
  def.vres.boxes[0].overlappingH = 2;  // 0.04 each side: 0.43 left, 0.32 needed
  EXPECT_NO_THROW(decomposeDomain(def, kH2D));
  def.vres.boxes[0].overlappingH = 6;  // 0.12 each side: 0.27 left
  EXPECT_NE(errorOf(def, kH2D, 12).find("do not fit in the hole on z"), std::string::npos);
}

TEST(VresGeometry, TooManyInterfacesIsAnError) {
  CaseDef def = case2D();
  def.pointMax = {3.2, 0, 1.2};
  std::vector<VresBoxDef> boxes;
  for (int i = 0; i <= kMaxVresInterfaces; ++i)
    boxes.push_back(box({0.1 + 0.5 * (i % 6), 0, 0.1 + 0.5 * (i / 6)}, {0.32, 0, 0.32}, 2, 20 + i));
  const std::string msg = errorOf(with(def, boxes), kH2D, 20 + kMaxVresInterfaces);
  EXPECT_NE(msg.find("subdomain 0 would have 9 interfaces"), std::string::npos) << msg;
  boxes.pop_back();
  EXPECT_EQ(decomposeDomain(with(def, boxes), kH2D)[0].interfaces.size(),
            static_cast<std::size_t>(kMaxVresInterfaces));
}

}  // namespace
}  // namespace vrsph
