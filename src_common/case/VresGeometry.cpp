#include "case/VresGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "case/CaseError.h"

namespace vrsph {

namespace {

// Lattice arithmetic is done in double, in units of the spacing, so that a value meant to lie on a
// node or a multiple of dp is not pushed one spacing further by rounding.
constexpr double kTol = 1e-9;

real roundUp(real x, real dp) {
  return static_cast<real>(std::max(0.0, std::ceil(double(x) / dp - kTol)) * dp);
}
// A buffer buffsizeh h thick holds the lattice rows whose centres lie within it, (k + 1/2) dp < width:
// width rounded to the nearest multiple of dp (halves up), at least one row. The fluid's nearest
// row is half a dp inside, so those rows cover every support of a lattice-placed fluid particle when
// buffsizeh h is a support. DualSPHysics rounds up, one row more whenever a support is not a whole
// number of dp: in 2D at coefh 1.2 (2h = 3.39 dp) that row lies 4 dp from the nearest fluid row, out
// of every fluid particle's reach, and it made the Taylor-Green box's L1 1.8x its uniform fine run's
// against 1.1x with the rows within (docs/results/vres.md, section 3).
real roundToRows(real x, real dp) {
  return static_cast<real>(std::max(1.0, std::floor(double(x) / dp + 0.5 + kTol)) * dp);
}
// Outward to the nearest half node origin + (k + 1/2) dp: no particle of the lattice sits on it.
real halfNodeBelow(real x, real origin, real dp) {
  return static_cast<real>(origin + (std::floor((double(x) - origin) / dp - 0.5 + kTol) + 0.5) * dp);
}
real halfNodeAbove(real x, real origin, real dp) {
  return static_cast<real>(origin + (std::ceil((double(x) - origin) / dp - 0.5 - kTol) + 0.5) * dp);
}

std::string num(real v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", static_cast<double>(v));
  return s;
}
std::string range(const Real3& lo, const Real3& hi, int a) {
  return "[" + num(component(lo, a)) + ", " + num(component(hi, a)) + "]";
}

class Decomposer {
 public:
  Decomposer(const CaseDef& def, real hRoot) : def_(def), hRoot_(hRoot) {}

  std::vector<SubdomainGeometry> run() {
    SubdomainGeometry root;
    root.dp = def_.dp;
    root.h = hRoot_;
    root.origin = root.boxLo = root.gridMin = def_.pointMin;
    root.boxHi = root.gridMax = def_.pointMax;
    root.loc = def_.definitionLoc;
    out_.push_back(root);
    if (def_.vres.present) addChildren(0, def_.vres.boxes, def_.vres.buffSizeH);
    return std::move(out_);
  }

 private:
  bool flat(int a) const { return def_.dim == 2 && a == 1; }

  void addChildren(int parent, const std::vector<VresBoxDef>& boxes, real parentBuffSizeH) {
    std::vector<int> siblings;
    for (const VresBoxDef& b : boxes) {
      const int i = addBox(parent, b, parentBuffSizeH);
      for (int s : siblings) checkApart(out_[s], out_[i]);
      siblings.push_back(i);
      addChildren(i, b.children, b.buffSizeH);
    }
  }

  // Subdomain of box b inside out_[parent]; also cuts b's hole into the parent.
  int addBox(int parent, const VresBoxDef& b, real parentBuffSizeH) {
    const auto fail = [&](const std::string& what) { throw CaseError(b.loc, what); };
    if (!(b.dpRatio > 1))
      fail("dpratio must be > 1 (dp of the box = parent dp / dpratio), got " + num(b.dpRatio));
    SubdomainGeometry g;
    {
      const SubdomainGeometry& p = out_[parent];
      g.index = static_cast<int>(out_.size());
      g.parent = parent;
      g.depth = p.depth + 1;
      g.dp = p.dp / b.dpRatio;
      g.root = false;
      // The child's lattice refines the parent's cells: with an even integer dpratio its nodes
      // are half a child dp off the parent's (2x2 fine particles centred in a coarse cell), with
      // an odd one on them. Either way the parent's half nodes, where the box and the hole lie,
      // are the child's half nodes too, so both lattices' cells end exactly on the interface.
      const double r = b.dpRatio;
      const bool oddInteger = std::abs(r - std::round(r)) < 1e-9 && std::lround(r) % 2 == 1;
      g.origin = p.origin;
      for (int a = 0; a < 3; ++a)
        if (!flat(a) && !oddInteger) setComponent(g.origin, a, component(p.origin, a) + g.dp / 2);
    }
    g.h = hRoot_ * g.dp / def_.dp;
    g.loc = b.loc;
    const real width = roundToRows(b.buffSizeH * g.h, g.dp), margin = roundUp(2 * g.h, g.dp);
    const real overlap = b.overlappingH * g.h;
    Real3 hole[2];
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) {
        for (Real3* v : {&g.boxLo, &g.boxHi, &g.gridMin, &g.gridMax, &hole[0], &hole[1]})
          setComponent(*v, a, component(def_.pointMin, a));
        continue;
      }
      const char axis = "xyz"[a];
      const real lo = component(b.point, a), size = component(b.size, a);
      if (!(size > 0)) fail(std::string("the box has no extent on ") + axis + " (size " + num(size) + ")");
      const real o = component(out_[parent].origin, a);
      setComponent(g.boxLo, a, halfNodeBelow(lo, o, out_[parent].dp));
      setComponent(g.boxHi, a, halfNodeAbove(lo + size, o, out_[parent].dp));
      setComponent(g.gridMin, a, component(g.boxLo, a) - width - margin);
      setComponent(g.gridMax, a, component(g.boxHi, a) + width + margin);
    }
    SubdomainGeometry& p = out_[parent];
    // The hole lies on the parent's half nodes, snapped outward from the box shrunk by the
    // overlap: the parent's buffer rows and its interface points then agree (a far edge between
    // nodes cuts a row, and the buffer removed more particles than its points created). With no
    // overlap it is the box itself, and the two fluid regions tile the domain.
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const real o = component(p.origin, a);
      setComponent(hole[0], a, halfNodeBelow(component(g.boxLo, a) + overlap, o, p.dp));
      setComponent(hole[1], a, halfNodeAbove(component(g.boxHi, a) - overlap, o, p.dp));
    }
    const real pWidth = roundToRows(parentBuffSizeH * p.h, p.dp), pMargin = roundUp(2 * p.h, p.dp);
    const real tol = static_cast<real>(1e-6) * g.dp;
    const std::string parentName = p.root
                                       ? "the case domain (pointmin..pointmax)"
                                       : "its parent <bufferbox> (line " + std::to_string(p.loc.line) + ")";
    // Checked in this order, each on every axis: the most basic misfit is the one reported.
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const char axis = "xyz"[a];
      const real out = std::max(component(p.boxLo, a) - component(g.gridMin, a),
                                component(g.gridMax, a) - component(p.boxHi, a));
      if (out > tol)
        fail(std::string("the box grown by its buffer (") + num(width) + ") and margin (" + num(margin) +
             "), " + range(g.gridMin, g.gridMax, a) + " on " + axis + ", leaves the box " +
             range(p.boxLo, p.boxHi, a) + " of " + parentName + " by " + num(out));
    }
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const char axis = "xyz"[a];
      const real holeSize = component(hole[1], a) - component(hole[0], a);
      if (holeSize <= tol)
        fail(std::string("overlappingh ") + num(b.overlappingH) + " (" + num(overlap) +
             ") leaves no hole in the parent on " + axis + ": the snapped box is " +
             num(component(g.boxHi, a) - component(g.boxLo, a)) + " wide");
    }
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const char axis = "xyz"[a];
      const real holeSize = component(hole[1], a) - component(hole[0], a);
      const real need = 2 * (pWidth + pMargin);
      if (holeSize - need < -tol)
        fail(std::string("the parent's buffer (") + num(pWidth) + ") and margin (" + num(pMargin) +
             ") do not fit in the hole on " + axis + ": the hole is " + num(holeSize) + " wide, needs " +
             num(need) + " (short by " + num(need - holeSize) + ")");
    }
    if (!p.root) checkClearOfGrandparentBuffer(p, hole, b);
    p.interfaces.push_back(VresBox{hole[0], hole[1], -1, pWidth, pMargin, g.index});
    if (p.interfaces.size() > static_cast<std::size_t>(kMaxVresInterfaces))
      fail("subdomain " + std::to_string(parent) + " would have " + std::to_string(p.interfaces.size()) +
           " interfaces (its own box and the holes of its boxes); at most " +
           std::to_string(kMaxVresInterfaces));
    g.interfaces.push_back(VresBox{g.boxLo, g.boxHi, 1, width, margin, parent});
    out_.push_back(std::move(g));
    return static_cast<int>(out_.size()) - 1;
  }

  // The grandparent's buffer and margin inside the parent's box take their values, and its far
  // edge the inflow that creates its particles, from the parent's fluid, which the hole of box b
  // lacks (the parent has only its own buffer there): reaching into that hole, the grandparent's
  // buffer particles find no donors and are removed while its far-edge points count no inflow, a
  // sink of mass downstream of the boxes (docs/design.md, "Nested boxes").
  void checkClearOfGrandparentBuffer(const SubdomainGeometry& p, const Real3 hole[2],
                                     const VresBoxDef& b) const {
    const SubdomainGeometry& gp = out_[static_cast<std::size_t>(p.parent)];
    const VresBox* around = nullptr;
    for (const VresBox& f : gp.interfaces)
      if (f.partner == p.index) around = &f;
    if (!around) return;
    const real depth = around->width + around->margin;
    const real tol = static_cast<real>(1e-6) * p.dp;
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const real gap = std::min(component(hole[0], a) - component(around->lo, a),
                                component(around->hi, a) - component(hole[1], a));
      if (gap - depth < -tol)
        throw CaseError(b.loc, std::string("the box lies ") + num(gap) +
                                   " inside its parent <bufferbox> (line " + std::to_string(p.loc.line) +
                                   ") on " + "xyz"[a] + ", whose own parent's buffer and margin reach " +
                                   num(depth) +
                                   " into it and need the parent's fluid there, not this box: move this "
                                   "box's faces in or grow its parent by " +
                                   num(depth - gap));
    }
  }

  // Sibling subdomains must not share particles: their grown extents may touch, not overlap.
  void checkApart(const SubdomainGeometry& s, const SubdomainGeometry& g) const {
    real apart = 0;  // the least move on one axis that separates them
    std::string axis;
    const real tol = static_cast<real>(1e-6) * std::min(s.dp, g.dp);
    for (int a = 0; a < 3; ++a) {
      if (flat(a)) continue;
      const real o = std::min(component(s.gridMax, a), component(g.gridMax, a)) -
                     std::max(component(s.gridMin, a), component(g.gridMin, a));
      if (o <= tol) return;
      if (axis.empty() || o < apart) {
        apart = o;
        axis = std::string(1, "xyz"[a]);
      }
    }
    throw CaseError(
        g.loc, "the box grown by its buffer and margin overlaps that of the <bufferbox> at line " +
                   std::to_string(s.loc.line) + " (they need to be " + num(apart) + " further apart on " +
                   axis + ")");
  }

  const CaseDef& def_;
  real hRoot_;
  std::vector<SubdomainGeometry> out_;
};

}  // namespace

std::vector<SubdomainGeometry> decomposeDomain(const CaseDef& def, real hRoot) {
  if (!(def.dp > 0) || !(hRoot > 0)) throw CaseError("decomposeDomain: dp and h must be > 0");
  return Decomposer(def, hRoot).run();
}

}  // namespace vrsph
