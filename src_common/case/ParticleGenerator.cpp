// Particle generation on a dense node grid: draw commands paint nodes in file order (a later
// command overwrites an earlier one), then every painted node becomes one particle.
#include "case/ParticleGenerator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "case/BoundaryGeometry.h"
#include "case/ResolutionParams.h"
#include "case/VresGeometry.h"
#include "physics/Kernels.h"
#include "physics/VresZone.h"

namespace vrsph {
namespace {

constexpr real kTol = 1e-6;  // lattice tolerance, in units of dp
constexpr real kPi = 3.14159265358979323846;
const char* const kAxis[3] = {"x", "y", "z"};

// Node codes: 0 void, 1 + 2 mk boundary, 2 + 2 mk fluid.
std::int32_t encode(bool fluid, int mk) {
  return fluid ? 2 + 2 * mk : 1 + 2 * mk;
}
bool isFluidCode(std::int32_t c) {
  return c > 0 && c % 2 == 0;
}
int mkOf(std::int32_t c) {
  return (c - 1) / 2;
}

struct IndexRange {
  long lo, hi;
};

// Bytes available to this process per /proc/meminfo, or 0 when it cannot be read.
double memAvailableBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:") return kb * 1024.0;
  }
  return 0;
}

std::string gib(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

/// Nodes lo + i dp within [lo, hi] per axis (the flat y of 2D has one).
std::array<long, 3> latticeDims(int dim, Real3 lo, Real3 hi, real dp,
                                std::array<double, 3>* exact = nullptr) {
  std::array<long, 3> n{1, 1, 1};
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && dim == 2) continue;
    const double cells = std::floor((component(hi, a) - component(lo, a)) / dp + kTol);
    if (exact) (*exact)[a] = cells + 1;
    n[a] = static_cast<long>(std::min(cells + 1, 1e15));  // the memory check refuses anything this big
  }
  if (exact && dim == 2) (*exact)[1] = 1;
  return n;
}

/// The first node of the lattice through origin of spacing dp at or above lo.
Real3 latticeStart(int dim, Real3 origin, real dp, Real3 lo) {
  Real3 o = origin;
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && dim == 2) continue;
    const real i0 = std::ceil((component(lo, a) - component(origin, a)) / dp - kTol);
    setComponent(o, a, component(origin, a) + i0 * dp);
  }
  return o;
}

class Generator {
 public:
  /// The root: the case's lattice over the definition box.
  explicit Generator(const CaseDef& def)
      : def_(def), dp_(def.dp), origin_(def.pointMin), end_(def.pointMax) {}
  /// A refinement subdomain: the lattice through origin of spacing dp over [lo, hi]; the root's
  /// painted grid answers what this lattice cannot see (a fillbox seed outside it, column tops).
  Generator(const CaseDef& def, real dp, Real3 origin, Real3 lo, Real3 hi, const Generator* root)
      : def_(def), dp_(dp), origin_(latticeStart(def.dim, origin, dp, lo)), end_(hi), root_(root) {}

  /// Paints the lattice and surveys it (counts, fluid extent, column tops).
  void paint() {
    allocate();
    for (const GeoCommand& c : def_.commands) apply(c);
    survey();
  }
  /// Extent in z of the fluid particles (the automatic hswl).
  real fluidHeight() const { return zMaxF_ - zMinF_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Boundary particles then fluid particles (each in lattice order, x fastest, ids firstId on)
  /// with their initial density and velocity from the constants p; with region set, only the
  /// nodes that lie in that subdomain's fluid, buffer or margin (physics/VresZone.h).
  ParticleSet emit(const SimParams& p, const std::vector<VresBox>& region = {}, ParticleId firstId = 0);

 private:
  // Refuses the case before allocating anything when the grid and particles cannot fit.
  void allocate() {
    std::array<double, 3> exact{};
    n_ = latticeDims(def_.dim, origin_, end_, dp_, &exact);
    const double nodes = exact[0] * exact[1] * exact[2];
    std::ostringstream num, count;
    num.precision(16);
    num << nodes;
    count.precision(16);
    count << num.str() << " lattice nodes (" << exact[0] << " x " << exact[1] << " x " << exact[2] << ")";
    const double bytes = nodes * (sizeof(std::int32_t) + estimateBytesPerParticle());
    const double avail = memAvailableBytes();
    if (avail > 0 && bytes > 0.8 * avail)
      throw CaseError(def_.definitionLoc,
                      "case too large for this machine: " + count.str() + ", up to " + num.str() +
                          " particles, about " + gib(bytes) + " needed but " + gib(avail) +
                          " available (limit 80%); increase dp or shrink the definition box");
    if (nodes > double(std::numeric_limits<std::uint32_t>::max()))
      throw CaseError(def_.definitionLoc,
                      "case too large: " + count.str() + " exceeds the 32-bit particle ids");
    code_.assign(static_cast<std::size_t>(nodes), 0);
  }

  std::size_t index(long i, long j, long k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  Real3 node(long i, long j, long k) const { return origin_ + dp_ * Real3{real(i), real(j), real(k)}; }

  // Indices of nodes with lo <= x <= hi on axis a, not clamped to the grid, except that values far
  // outside are cut to [-2, n+1] (which keeps "outside" outside and avoids overflow).
  IndexRange span(int a, real lo, real hi) const {
    const real o = component(origin_, a);
    const auto cut = [&](real v) { return static_cast<long>(std::clamp<real>(v, -2, real(n_[a] + 1))); };
    return {cut(std::ceil((lo - o) / dp_ - kTol)), cut(std::floor((hi - o) / dp_ + kTol))};
  }

  template <class F>
  void forNodes(Real3 lo, Real3 hi, F f) {
    IndexRange r[3];
    for (int a = 0; a < 3; ++a) {
      r[a] = span(a, component(lo, a), component(hi, a));
      r[a].lo = std::max(r[a].lo, 0L);
      r[a].hi = std::min(r[a].hi, n_[a] - 1);
    }
    for (long k = r[2].lo; k <= r[2].hi; ++k)
      for (long j = r[1].lo; j <= r[1].hi; ++j)
        for (long i = r[0].lo; i <= r[0].hi; ++i) f(i, j, k, node(i, j, k));
  }

  void checkInsideDefinition(const GeoCommand& c, Real3 lo, Real3 hi) const {
    const real tol = kTol * dp_;
    for (int a = 0; a < 3; ++a) {
      if (component(hi, a) < component(def_.pointMin, a) - tol ||
          component(lo, a) > component(def_.pointMax, a) + tol)
        throw CaseError(
            c.loc, "the shape lies entirely outside the definition box (axis " + std::string(kAxis[a]) + ")");
    }
  }

  void paint(const GeoCommand& c, std::size_t idx) {
    if (!penSet_) {
      warnings_.push_back("<" + c.loc.element + "> at " + c.loc.file + ":" + std::to_string(c.loc.line) +
                          " comes before any setmkfluid/setmkbound and draws void");
      penSet_ = true;
    }
    code_[idx] = pen_;
  }

  void apply(const GeoCommand& c) {
    switch (c.kind) {
      case GeoCommandKind::SetDrawMode:
        mode_ = c.mode;
        break;
      case GeoCommandKind::SetMkFluid:
        pen_ = encode(true, c.mk), penSet_ = true;
        break;
      case GeoCommandKind::SetMkBound:
        pen_ = encode(false, c.mk), penSet_ = true;
        break;
      case GeoCommandKind::SetMkVoid:
        pen_ = 0, penSet_ = true;
        break;
      case GeoCommandKind::DrawBox:
        drawBox(c);
        break;
      case GeoCommandKind::FillBox:
        fillBox(c);
        break;
      case GeoCommandKind::DrawCylinder:
        drawCylinder(c);
        break;
      case GeoCommandKind::DrawSphere:
        drawSphere(c);
        break;
      case GeoCommandKind::ShapeOut:
        warnings_.push_back("shapeout at " + c.loc.file + ":" + std::to_string(c.loc.line) +
                            ": not written (no shape export yet)");
        break;
    }
  }

  // boxfill governs the box; the draw mode applies to curved shapes only.
  void drawBox(const GeoCommand& c) {
    const Real3 hi = c.point + c.size;
    checkInsideDefinition(c, c.point, hi);
    if (c.faces & kFaceSolid) {
      forNodes(c.point, hi, [&](long i, long j, long k, Real3) { paint(c, index(i, j, k)); });
      return;
    }
    IndexRange r[3];
    for (int a = 0; a < 3; ++a) r[a] = span(a, component(c.point, a), component(hi, a));
    const bool is3d = def_.dim == 3;
    forNodes(c.point, hi, [&](long i, long j, long k, Real3) {
      const bool on = ((c.faces & kFaceLeft) && i == r[0].lo) || ((c.faces & kFaceRight) && i == r[0].hi) ||
                      (is3d && (c.faces & kFaceFront) && j == r[1].lo) ||
                      (is3d && (c.faces & kFaceBack) && j == r[1].hi) ||
                      ((c.faces & kFaceBottom) && k == r[2].lo) || ((c.faces & kFaceTop) && k == r[2].hi);
      if (on) paint(c, index(i, j, k));
    });
  }

  // Iterative flood fill of void nodes from the node nearest the seed, limited to the box.
  void fillBox(const GeoCommand& c) {
    const Real3 hi = c.point + c.size;
    checkInsideDefinition(c, c.point, hi);
    IndexRange r[3];
    long s[3];
    for (int a = 0; a < 3; ++a) {
      r[a] = span(a, component(c.point, a), component(hi, a));
      r[a].lo = std::max(r[a].lo, 0L);
      r[a].hi = std::min(r[a].hi, n_[a] - 1);
      s[a] = std::lround((component(c.seed, a) - component(origin_, a)) / dp_);
      if (a == 1 && def_.dim == 2) s[a] = 0;
      if (root_ && (s[a] < 0 || s[a] >= n_[a])) {
        fillFromRoot(r);  // the seed lies outside this lattice: the root's fill decides
        return;
      }
      if (s[a] < r[a].lo || s[a] > r[a].hi)
        throw CaseError(c.loc, "the seed point (x, y, z attributes) lies outside the fillbox box on axis " +
                                   std::string(kAxis[a]));
    }
    if (code_[index(s[0], s[1], s[2])] != 0) {
      warnings_.push_back("fillbox at " + c.loc.file + ":" + std::to_string(c.loc.line) +
                          ": the seed node is not void, nothing filled");
      return;
    }
    if (pen_ == 0) return;  // filling void with void changes nothing
    std::vector<std::array<long, 3>> stack{{s[0], s[1], s[2]}};
    paint(c, index(s[0], s[1], s[2]));
    while (!stack.empty()) {
      const auto p = stack.back();
      stack.pop_back();
      for (int a = 0; a < 3; ++a) {
        for (int d = -1; d <= 1; d += 2) {
          auto q = p;
          q[a] += d;
          if (q[a] < r[a].lo || q[a] > r[a].hi) continue;
          const std::size_t idx = index(q[0], q[1], q[2]);
          if (code_[idx] != 0) continue;
          paint(c, idx);
          stack.push_back(q);
        }
      }
    }
  }

  /// A fillbox of a refinement lattice whose seed it cannot see: its void nodes in the box take the
  /// pen where the root's nearest node holds the pen's code (the root's fill reached there).
  void fillFromRoot(const IndexRange* r) {
    if (pen_ == 0) return;
    for (long k = r[2].lo; k <= r[2].hi; ++k)
      for (long j = r[1].lo; j <= r[1].hi; ++j)
        for (long i = r[0].lo; i <= r[0].hi; ++i) {
          const std::size_t idx = index(i, j, k);
          if (code_[idx] == 0 && root_->codeNear(node(i, j, k)) == pen_) code_[idx] = pen_;
        }
  }

 public:
  /// The code of this lattice's node nearest to x (clamped to the lattice).
  std::int32_t codeNear(Real3 x) const {
    long q[3];
    for (int a = 0; a < 3; ++a)
      q[a] = std::clamp<long>(std::lround((component(x, a) - component(origin_, a)) / dp_), 0, n_[a] - 1);
    return code_[index(q[0], q[1], q[2])];
  }
  /// z of the top fluid node of the lattice column nearest to x, or lowest() for an empty column.
  real columnTopNear(Real3 x) const {
    const long i = std::clamp<long>(std::lround((x.x - origin_.x) / dp_), 0, n_[0] - 1);
    const long j = std::clamp<long>(std::lround((x.y - origin_.y) / dp_), 0, n_[1] - 1);
    const long k = colTop_[static_cast<std::size_t>(j * n_[0] + i)];
    return k < 0 ? std::numeric_limits<real>::lowest() : node(i, j, k).z;
  }
  real fluidTop() const { return zMaxF_; }
  /// Frees the painted grid once no refinement lattice needs it.
  void release() { std::vector<std::int32_t>().swap(code_); }

 private:
  bool surfaceOnly() const { return mode_ == DrawMode::Face || mode_ == DrawMode::Wire; }

  void drawCylinder(const GeoCommand& c) {
    const Real3 axis = c.point2 - c.point;
    const real len = norm(axis);
    const Real3 u = (1 / len) * axis;
    Real3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      setComponent(lo, a, std::min(component(c.point, a), component(c.point2, a)) - c.radius);
      setComponent(hi, a, std::max(component(c.point, a), component(c.point2, a)) + c.radius);
    }
    checkInsideDefinition(c, lo, hi);
    const real tol = kTol * dp_;
    // In 2D a cylinder along y is a disc: its end caps are not part of the drawn surface.
    const bool caps = !(def_.dim == 2 && std::abs(u.y) > 1 - 1e-9);
    forNodes(lo, hi, [&](long i, long j, long k, Real3 x) {
      const Real3 d = x - c.point;
      const real t = dot(d, u);
      const real dist = std::sqrt(std::max<real>(0, norm2(d) - t * t));
      if (t < -tol || t > len + tol || dist > c.radius + tol) return;
      if (surfaceOnly()) {
        const real shell = dp_ * (1 - kTol);
        const bool near = c.radius - dist < shell || (caps && (t < shell || len - t < shell));
        if (!near) return;
      }
      paint(c, index(i, j, k));
    });
  }

  void drawSphere(const GeoCommand& c) {
    const Real3 rr{c.radius, c.radius, c.radius};
    checkInsideDefinition(c, c.point - rr, c.point + rr);
    const real tol = kTol * dp_;
    forNodes(c.point - rr, c.point + rr, [&](long i, long j, long k, Real3 x) {
      const real dist = norm(x - c.point);
      if (dist > c.radius + tol) return;
      if (surfaceOnly() && c.radius - dist >= dp_ * (1 - kTol)) return;
      paint(c, index(i, j, k));
    });
  }

  // Counts particles and finds the fluid extent and column tops that the constants depend on.
  void survey() {
    colTop_.assign(static_cast<std::size_t>(n_[0] * n_[1]), -1);
    zMinF_ = std::numeric_limits<real>::max();
    zMaxF_ = std::numeric_limits<real>::lowest();
    for (long k = 0; k < n_[2]; ++k)
      for (long j = 0; j < n_[1]; ++j)
        for (long i = 0; i < n_[0]; ++i) {
          const std::int32_t cd = code_[index(i, j, k)];
          if (cd == 0) continue;
          if (!isFluidCode(cd)) {
            ++nBound_;
            continue;
          }
          ++nFluid_;
          ++fluidPerMk_[mkOf(cd)];
          const real z = node(i, j, k).z;
          zMinF_ = std::min(zMinF_, z);
          zMaxF_ = std::max(zMaxF_, z);
          colTop_[static_cast<std::size_t>(j * n_[0] + i)] = k;  // k grows: the last one is the top
        }
    if (nFluid_ == 0 && !root_) throw CaseError(def_.definitionLoc, "case has no fluid particles");
  }

  const CaseDef& def_;
  const real dp_;
  const Real3 origin_, end_;
  const Generator* root_ = nullptr;  // set for a refinement lattice
  std::array<long, 3> n_{1, 1, 1};
  std::vector<std::int32_t> code_;
  std::int32_t pen_ = 0;
  bool penSet_ = false;
  DrawMode mode_ = DrawMode::Full;
  std::size_t nBound_ = 0, nFluid_ = 0;
  std::map<int, std::size_t> fluidPerMk_;
  std::vector<long> colTop_;
  real zMinF_ = 0, zMaxF_ = 0;
  std::vector<std::string> warnings_;
};

ParticleSet Generator::emit(const SimParams& p, const std::vector<VresBox>& region, ParticleId firstId) {
  const Constants& c = def_.constants;
  const real g = norm(c.gravity);
  const auto hydro = [&](real depth) {
    return c.rho0 * std::pow(1 + c.rho0 * g * std::max<real>(depth, 0) / p.B, 1 / c.gamma);
  };
  for (const VelocityInit& v : def_.initials.velocities) {
    if (!root_ && !fluidPerMk_.count(v.mkFluid))
      throw CaseError(v.loc, "no fluid particles with mkfluid=" + std::to_string(v.mkFluid));
  }
  const auto inBox = [](const Real3& x, const Real3& lo, const Real3& hi) {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  };
  const TaylorGreenInit& tg = def_.initials.taylorGreen;
  if (!root_ && tg.enabled && !fluidPerMk_.count(tg.mkFluid))
    throw CaseError(tg.loc, "no fluid particles with mkfluid=" + std::to_string(tg.mkFluid));

  ParticleSet ps;
  const std::size_t total = nBound_ + nFluid_;
  ps.pos.reserve(total), ps.vel.reserve(total), ps.rho.reserve(total), ps.mk.reserve(total),
      ps.id.reserve(total);
  for (int pass = 0; pass < 2; ++pass) {
    const bool fluid = pass == 1;
    for (long k = 0; k < n_[2]; ++k)
      for (long j = 0; j < n_[1]; ++j)
        for (long i = 0; i < n_[0]; ++i) {
          const std::int32_t cd = code_[index(i, j, k)];
          if (cd == 0 || isFluidCode(cd) != fluid) continue;
          const Real3 x = node(i, j, k);
          if (!region.empty() &&
              vresClassify(region.data(), static_cast<int>(region.size()), x, def_.dim).kind == kVresOut)
            continue;  // beyond this subdomain's buffer and margin: another subdomain's
          const int mk = mkOf(cd);
          real rho = c.rho0;
          Real3 v;
          // A refinement lattice takes the water surface from the root: its own columns are cut.
          if (c.rhopGradient == 3 || (c.rhopGradient == 2 && !fluid)) {
            rho = hydro((root_ ? root_->fluidTop() : zMaxF_) - x.z);
          } else if (c.rhopGradient == 2) {
            rho = root_ ? hydro(root_->columnTopNear(x) - x.z)
                        : hydro(dp_ * real(colTop_[static_cast<std::size_t>(j * n_[0] + i)] - k));
          }
          if (fluid) {
            for (const VelocityInit& vi : def_.initials.velocities)
              if (vi.mkFluid == mk && (!vi.onlyPos || inBox(x, vi.posMin, vi.posMax))) v = vi.velocity;
            if (tg.enabled && mk == tg.mkFluid) {
              const real kx = 2 * kPi * x.x / tg.length, kz = 2 * kPi * x.z / tg.length;
              v = Real3{-tg.u0 * std::cos(kx) * std::sin(kz), 0, tg.u0 * std::sin(kx) * std::cos(kz)};
              const real press = -(c.rho0 * tg.u0 * tg.u0 / 4) * (std::cos(2 * kx) + std::cos(2 * kz));
              if (1 + press / p.B <= 0)
                throw CaseError(tg.loc, "the Taylor-Green pressure is below -B: raise the speed of sound");
              rho = c.rho0 * std::pow(1 + press / p.B, 1 / c.gamma);
            }
          }
          ps.id.push_back(firstId + static_cast<ParticleId>(ps.pos.size()));
          ps.pos.push_back(x);
          ps.vel.push_back(v);
          ps.rho.push_back(rho);
          ps.mk.push_back(mk);
        }
    if (!fluid) ps.nBound = ps.pos.size();
  }
  return ps;
}

/// The case domain from the root's particles (DualSPHysics' default: their extent plus h, or
/// half a dp on periodic axes, unless <simulationdomain> says otherwise); it is also the root's
/// grid box.
void setDomain(const CaseDef& def, const ParticleSet& ps, SimParams& p) {
  const DomainSpec& spec = def.params.domain;
  const SourceLoc& loc = spec.loc.line > 0 ? spec.loc : def.definitionLoc;
  for (int a = 0; a < 3; ++a) {
    real lo = std::numeric_limits<real>::max(), hi = std::numeric_limits<real>::lowest();
    for (const Real3& x : ps.pos) {
      lo = std::min(lo, component(x, a));
      hi = std::max(hi, component(x, a));
    }
    const real size = hi - lo;
    const bool periodic = p.periodic[a] != 0;
    const real margin = periodic ? p.dp / 2 : p.h;  // periodic: the period is the extent plus dp
    // The increment keeps its sign ("default - 10%" on posmin lowers the bound, the reader refuses
    // an inward one), as DualSPHysics's JSph::ResizeMapLimits applies it.
    const auto bound = [&](const DomainBound& b, real byDefault) {
      if (!b.useDefault) return b.value;
      return byDefault + (b.percent ? b.value / 100 * size : b.value);
    };
    const real dmin = bound(spec.posMin[a], lo - margin);
    const real dmax = bound(spec.posMax[a], hi + margin);
    if (!(dmax > dmin)) throw CaseError(loc, std::string("simulation domain is empty on axis ") + kAxis[a]);
    if (periodic && dmax - dmin < 3 * p.support)
      throw CaseError(loc, std::string("periodic length on axis ") + kAxis[a] +
                               " is below 3 kernel supports (" + std::to_string(dmax - dmin) + " < " +
                               std::to_string(3 * p.support) + ")");
    const real tol = kTol * p.dp;
    for (std::size_t i = ps.nBound; i < ps.size(); ++i) {
      const real x = component(ps.pos[i], a);
      if (x < dmin - tol || x > dmax + tol)
        throw CaseError(loc, std::string("fluid particles lie outside the simulation domain on axis ") +
                                 kAxis[a] + " (domain [" + std::to_string(dmin) + ", " +
                                 std::to_string(dmax) + "])");
    }
    setComponent(p.domainMin, a, dmin);
    setComponent(p.domainMax, a, dmax);
  }
  p.gridMin = p.domainMin;
  p.gridMax = p.domainMax;
}

}  // namespace

std::size_t estimateBytesPerParticle() {
  return 200;
}

std::uint64_t latticeNodeCount(const CaseDef& def) {
  const auto n = latticeDims(def.dim, def.pointMin, def.pointMax, def.dp);
  return static_cast<std::uint64_t>(n[0]) * static_cast<std::uint64_t>(n[1]) *
         static_cast<std::uint64_t>(n[2]);
}

namespace {

/// Whether every boundary particle of mk in ps lies in the fluid region of a subdomain whose
/// interfaces are region (false when ps has none of them).
bool bodyInFluid(const ParticleSet& ps, int mk, const std::vector<VresBox>& region, int dim) {
  bool any = false;
  for (std::size_t i = 0; i < ps.nBound; ++i) {
    if (ps.mk[i] != mk) continue;
    any = true;
    if (vresClassify(region.data(), static_cast<int>(region.size()), ps.pos[i], dim).kind != kVresFluid)
      return false;
  }
  return any;
}

/// Bodies, open-boundary zones and mDBC ghosts of each subdomain. A body belongs to the one
/// subdomain whose fluid region holds all its particles; open boundaries stay in the root.
void boundarySetup(const CaseDef& def, GeneratedCase& g) {
  const bool vres = g.subdomains.size() > 1;
  CaseDef local = def;
  for (std::size_t s = 0; s < g.subdomains.size(); ++s) {
    SubdomainDef& sd = g.subdomains[s];
    if (def.params.boundary == BoundaryMethod::MDBC)
      sd.particles.ghost = boundaryGhosts(def, sd.particles, sd.params, g.warnings);
    local.bodies.clear();
    for (const BodyDef& b : def.bodies)
      if (!vres || bodyInFluid(sd.particles, b.mkBound, sd.interfaces, def.dim)) local.bodies.push_back(b);
    sd.bodies = buildBodies(local, sd.particles);
    if (s == 0) sd.zones = buildOpenZones(def, sd.particles, sd.params);
  }
  for (const BodyDef& b : def.bodies) {
    int owners = 0;
    for (const SubdomainDef& sd : g.subdomains)
      for (const BodySpec& spec : sd.bodies) owners += spec.mk == b.mkBound;
    if (owners != 1)
      throw CaseError(b.loc, "body mkbound=" + std::to_string(b.mkBound) +
                                 " crosses a refinement interface: a body must lie inside one subdomain's "
                                 "fluid region (move or grow the <bufferbox>)");
  }
  // With DBC a wall's surface lies half a particle spacing beyond its particles, so a wall crossing
  // an interface is in a different place at each resolution and the buffers interpolate across
  // the gap (a still tank blew up at the corners). mDBC puts it where the geometry does.
  if (vres && def.params.boundary == BoundaryMethod::DBC) {
    for (const SubdomainDef& sd : g.subdomains) {
      const ParticleSet& ps = sd.particles;
      for (std::size_t i = 0; i < ps.nBound; ++i) {
        const int kind =
            vresClassify(sd.interfaces.data(), static_cast<int>(sd.interfaces.size()), ps.pos[i], def.dim)
                .kind;
        if (kind == kVresFluid) continue;
        throw CaseError(def.vres.loc,
                        "a wall (mkbound " + std::to_string(ps.mk[i]) + ") crosses the buffer of subdomain " +
                            std::to_string(sd.index) + " at (" + std::to_string(ps.pos[i].x) + ", " +
                            std::to_string(ps.pos[i].z) +
                            "): with DBC walls the two resolutions put its surface half a dp apart; "
                            "use mDBC (<parameter key=\"Boundary\" value=\"2\"/>) or keep the box's "
                            "buffer clear of walls");
      }
    }
  }
  for (std::size_t s = 1; s < g.subdomains.size(); ++s)
    for (const InoutZoneDef& z : def.inout)
      for (std::size_t i = g.subdomains[s].particles.nBound; i < g.subdomains[s].particles.size(); ++i)
        if (g.subdomains[s].particles.mk[i] == z.mkFluid)
          throw CaseError(z.loc, "the open-boundary zone of mkfluid=" + std::to_string(z.mkFluid) +
                                     " reaches into a refinement box: open boundaries must lie in the root "
                                     "subdomain");
}

}  // namespace

GeneratedCase generateCase(const CaseDef& def) {
  if (!(def.dp > 0)) throw CaseError(def.definitionLoc, "dp must be > 0");
  GeneratedCase g;
  Generator root(def);
  root.paint();
  const SharedConstants shared = sharedConstants(def, root.fluidHeight());
  g.hswl = shared.hswl;
  g.speedSystem = shared.speedSystem;
  g.warnings = def.warnings;
  g.warnings.insert(g.warnings.end(), root.warnings().begin(), root.warnings().end());
  SubdomainDef top;
  top.params = resolutionParams(def, shared, def.dp);
  const std::vector<SubdomainGeometry> geo =
      def.vres.present ? decomposeDomain(def, top.params.h) : std::vector<SubdomainGeometry>(1);
  top.interfaces = geo[0].interfaces;
  top.particles = root.emit(top.params, top.interfaces);
  setDomain(def, top.particles, top.params);
  g.subdomains.push_back(std::move(top));
  ParticleId next = g.root().particles.size();
  for (std::size_t s = 1; s < geo.size(); ++s) {
    SubdomainDef sd;
    sd.index = geo[s].index;
    sd.parent = geo[s].parent;
    sd.interfaces = geo[s].interfaces;
    sd.params = resolutionParams(def, shared, geo[s].dp);
    sd.params.domainMin = g.root().params.domainMin;
    sd.params.domainMax = g.root().params.domainMax;
    sd.params.gridMin = geo[s].gridMin;
    sd.params.gridMax = geo[s].gridMax;
    for (int a = 0; a < 3; ++a) sd.params.periodic[a] = 0;  // a box inside the domain never wraps
    Generator lattice(def, geo[s].dp, geo[s].origin, geo[s].gridMin, geo[s].gridMax, &root);
    lattice.paint();
    g.warnings.insert(g.warnings.end(), lattice.warnings().begin(), lattice.warnings().end());
    sd.particles = lattice.emit(sd.params, sd.interfaces, next);
    next += sd.particles.size();
    g.subdomains.push_back(std::move(sd));
  }
  root.release();
  boundarySetup(def, g);
  g.nextId = next;
  return g;
}

}  // namespace vrsph
