#include "case/BoundaryGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "case/CaseError.h"
#include "case/GeometryFileNormals.h"

namespace vrsph {
namespace {

/// A boundary-drawing command with the pen it was drawn with.
struct Shape {
  const GeoCommand* cmd;
  int mk;
};

Real3 axisUnit(int axis, real sign) {
  Real3 n;
  setComponent(n, axis, sign);
  return n;
}

/// The face bits of a box on the low and high side of each axis.
constexpr unsigned kLowFace[3] = {kFaceLeft, kFaceFront, kFaceBottom};
constexpr unsigned kHighFace[3] = {kFaceRight, kFaceBack, kFaceTop};

/// Faces of a face-drawn box that hold x, as inward normals (axis, sign).
std::vector<std::pair<int, real>> facesHolding(const GeoCommand& c, Real3 x, int dim, real tol) {
  std::vector<std::pair<int, real>> out;
  const Real3 hi = c.point + c.size;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    const real v = component(x, a);
    if ((c.faces & kLowFace[a]) && std::abs(v - component(c.point, a)) < tol) out.push_back({a, real(1)});
    if ((c.faces & kHighFace[a]) && std::abs(v - component(hi, a)) < tol) out.push_back({a, real(-1)});
  }
  return out;
}

bool insideBox(const GeoCommand& c, Real3 x, int dim, real tol) {
  const Real3 hi = c.point + c.size;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    if (component(x, a) < component(c.point, a) - tol || component(x, a) > component(hi, a) + tol)
      return false;
  }
  return true;
}

/// Radial vector from the cylinder axis to x, and whether x lies within the cylinder.
bool cylinderRadial(const GeoCommand& c, Real3 x, real tol, Real3& radial) {
  const Real3 axis = c.point2 - c.point;
  const real len = norm(axis);
  const Real3 u = (1 / len) * axis;
  const Real3 d = x - c.point;
  const real t = dot(d, u);
  radial = d - t * u;
  return t >= -tol && t <= len + tol && norm(radial) <= c.radius + tol;
}

/// A solid box's outermost particle layers (low and high side of each axis; its surface is dp/2
/// beyond them, wherever the lattice puts the particles relative to the drawn faces: on them, as in
/// DualSPHysics, or half a spacing inside) and which of its sides the fluid wets: those with fluid
/// within the support beyond them at the start, and those dry at the start that face the inside of
/// the walls' extent with no other wall in front of them (the far wall of a dam break, which the
/// surge wets later). A wall's back (beyond it, the outside of all the walls), a side against
/// another block and the end of a box across a periodic axis are no surface: mirroring through them
/// would put the ghost where no fluid can be.
struct SolidBlock {
  std::array<real, 6> extent;
  std::array<bool, 6> wet{};
};

std::map<int, SolidBlock> solidBlocks(const CaseDef& def, const ParticleSet& ps,
                                      const std::vector<Shape>& shapes, const std::vector<int>& owner,
                                      real dp, real support) {
  constexpr real kBig = std::numeric_limits<real>::max();
  std::map<int, SolidBlock> out;
  for (std::size_t i = 0; i < ps.nBound; ++i) {
    if (owner[i] < 0) continue;
    const GeoCommand& c = *shapes[owner[i]].cmd;
    if (c.kind != GeoCommandKind::DrawBox || !(c.faces & kFaceSolid)) continue;
    auto [it, fresh] = out.try_emplace(owner[i], SolidBlock{{kBig, -kBig, kBig, -kBig, kBig, -kBig}});
    for (int a = 0; a < 3; ++a) {
      it->second.extent[2 * a] = std::min(it->second.extent[2 * a], component(ps.pos[i], a));
      it->second.extent[2 * a + 1] = std::max(it->second.extent[2 * a + 1], component(ps.pos[i], a));
    }
  }
  const real half = dp / 2;
  for (auto& [s, b] : out) {
    for (std::size_t j = ps.nBound; j < ps.size(); ++j) {
      const Real3 x = ps.pos[j];
      int outside = -1, count = 0;  // the one side of the block the particle is beyond
      for (int a = 0; a < 3; ++a) {
        if (def.dim == 2 && a == 1) continue;
        const real v = component(x, a);
        if (v < b.extent[2 * a] - half) outside = 2 * a, ++count;
        if (v > b.extent[2 * a + 1] + half) outside = 2 * a + 1, ++count;
      }
      if (count != 1 || def.params.periodic[outside / 2]) continue;
      const real gap = outside % 2 ? component(x, outside / 2) - b.extent[outside]
                                   : b.extent[outside] - component(x, outside / 2);
      if (gap <= support + half) b.wet[outside] = true;
    }
  }
  Real3 lo = ps.nBound > 0 ? ps.pos[0] : Real3{}, hi = lo;  // the extent of all the walls
  for (std::size_t i = 0; i < ps.nBound; ++i)
    for (int a = 0; a < 3; ++a) {
      setComponent(lo, a, std::min(component(lo, a), component(ps.pos[i], a)));
      setComponent(hi, a, std::max(component(hi, a), component(ps.pos[i], a)));
    }
  const real reach = support + half;
  for (auto& [s, b] : out) {
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      if (b.wet[f] || (def.dim == 2 && a == 1) || def.params.periodic[a]) continue;
      // The slab of depth `reach` in front of the side must lie within the walls' extent...
      const real from = f % 2 ? b.extent[f] + half : b.extent[f] - reach;
      const real to = f % 2 ? b.extent[f] + reach : b.extent[f] - half;
      if (from < component(lo, a) || to > component(hi, a)) continue;
      // ... and not be mostly covered by another wall (a wall standing on part of a floor leaves
      // the rest of the floor wet; a block against another face to face is dry).
      std::set<std::pair<long, long>> covered;
      long total = 1;
      int tang[2] = {-1, -1}, nt = 0;
      for (int t = 0; t < 3; ++t)
        if (t != a && !(def.dim == 2 && t == 1)) tang[nt++] = t;
      for (int k = 0; k < nt; ++k)
        total *= std::lround((b.extent[2 * tang[k] + 1] - b.extent[2 * tang[k]]) / dp) + 1;
      for (std::size_t i = 0; i < ps.nBound; ++i) {
        if (owner[i] == s) continue;
        const Real3 x = ps.pos[i];
        if (component(x, a) < from || component(x, a) > to) continue;
        long key[2] = {0, 0};
        bool facing = true;
        for (int k = 0; k < nt; ++k) {
          const real v = component(x, tang[k]);
          facing = facing && v >= b.extent[2 * tang[k]] - half && v <= b.extent[2 * tang[k] + 1] + half;
          key[k] = std::lround((v - b.extent[2 * tang[k]]) / dp);
        }
        if (facing) covered.insert({key[0], key[1]});
      }
      const bool blocked = 2 * static_cast<long>(covered.size()) > total;
      if (!blocked) b.wet[f] = true;
    }
  }
  return out;
}

}  // namespace

std::vector<Real3> boundaryGhosts(const CaseDef& def, const ParticleSet& ps, const SimParams& p,
                                  std::vector<std::string>& warnings) {
  const real dp = p.dp, tol = real(0.01) * p.dp, support = p.support;
  std::vector<Shape> shapes;
  int pen = -1;  // boundary mk of the pen, -1 for fluid or void
  for (const GeoCommand& c : def.commands) {
    if (c.kind == GeoCommandKind::SetMkBound) pen = c.mk;
    if (c.kind == GeoCommandKind::SetMkFluid || c.kind == GeoCommandKind::SetMkVoid) pen = -1;
    const bool draws = c.kind == GeoCommandKind::DrawBox || c.kind == GeoCommandKind::DrawCylinder ||
                       c.kind == GeoCommandKind::DrawSphere;
    if (draws && pen >= 0) shapes.push_back({&c, pen});
  }
  const std::size_t nb = ps.nBound;
  std::vector<int> owner(nb, -1);  // the last shape of the particle's mk that holds it
  for (std::size_t i = 0; i < nb; ++i) {
    const Real3 x = ps.pos[i];
    for (int s = static_cast<int>(shapes.size()) - 1; s >= 0 && owner[i] < 0; --s) {
      const GeoCommand& c = *shapes[s].cmd;
      if (shapes[s].mk != ps.mk[i]) continue;
      Real3 radial;
      bool holds = false;
      if (c.kind == GeoCommandKind::DrawBox)
        holds = (c.faces & kFaceSolid) ? insideBox(c, x, def.dim, tol)
                                       : !facesHolding(c, x, def.dim, tol).empty();
      else if (c.kind == GeoCommandKind::DrawCylinder)
        holds = cylinderRadial(c, x, tol, radial);
      else
        holds = norm(x - c.point) <= c.radius + tol;
      if (holds) owner[i] = s;
    }
  }
  // Surface of face-drawn walls per (mk, inward normal): dp/2 beyond the innermost layer.
  std::map<std::pair<int, int>, real> surface, back;  // innermost and outermost layer
  for (std::size_t i = 0; i < nb; ++i) {
    if (owner[i] < 0) continue;
    const GeoCommand& c = *shapes[owner[i]].cmd;
    if (c.kind != GeoCommandKind::DrawBox || (c.faces & kFaceSolid)) continue;
    for (auto [a, sign] : facesHolding(c, ps.pos[i], def.dim, tol)) {
      const auto key = std::make_pair(ps.mk[i], a * 2 + (sign < 0));
      const real v = sign * component(ps.pos[i], a);
      const auto it = surface.find(key);
      surface[key] = it == surface.end() ? v : std::max(it->second, v);
      const auto jt = back.find(key);
      back[key] = jt == back.end() ? v : std::min(jt->second, v);
    }
  }
  // A wall thinner than the kernel support leaves the fluid next to it with a truncated support:
  // with mDBC that holds the fluid about a spacing off the wall.
  static const char* const kFaceName[6] = {"left", "right", "front", "back", "bottom", "top"};
  for (const auto& [key, inner] : surface) {
    const int layers = static_cast<int>(std::lround((inner - back[key]) / dp)) + 1;
    if (layers * dp < support - tol)
      warnings.push_back("mDBC: the " + std::string(kFaceName[key.second]) + " wall of mkbound " +
                         std::to_string(key.first) + " is " + std::to_string(layers) +
                         " layers thick, less than the kernel support (" +
                         std::to_string(support / dp).substr(0, 4) +
                         " dp): the fluid will stand off it; draw " +
                         std::to_string(static_cast<int>(std::ceil(support / dp - real(1e-6)))) + " layers");
  }
  const std::map<int, SolidBlock> solids = solidBlocks(def, ps, shapes, owner, dp, support);
  std::vector<Real3> ghost(nb);
  std::vector<char> explained(nb, 0);
  for (std::size_t i = 0; i < nb; ++i) {
    if (owner[i] < 0) continue;
    const GeoCommand& c = *shapes[owner[i]].cmd;
    const Real3 x = ps.pos[i];
    Real3 off;
    if (c.kind == GeoCommandKind::DrawBox && !(c.faces & kFaceSolid)) {
      // Across every drawn face's surface the particle lies behind, not only the faces that hold
      // it: a particle of an outer layer beside an edge (behind the neighbouring wall's surface
      // too) is mirrored through the edge, which is its closest surface point, so its ghost lands
      // in the fluid rather than inside that wall.
      for (int a = 0; a < 3; ++a) {
        if (def.dim == 2 && a == 1) continue;
        for (const real sign : {real(1), real(-1)}) {
          if (!(c.faces & (sign > 0 ? kLowFace[a] : kHighFace[a]))) continue;
          // Only a face whose plane is within a wall's thickness (the support) of the particle:
          // the surfaces are kept per mk and direction, and another wall of the same mk facing the
          // same way must not pull in particles far from this one.
          const real plane = component(c.point, a) + (sign > 0 ? real(0) : component(c.size, a));
          if (std::abs(component(x, a) - plane) > support) continue;
          const auto it = surface.find(std::make_pair(ps.mk[i], a * 2 + (sign < 0)));
          if (it == surface.end()) continue;
          const real s = it->second + dp / 2;
          if (sign * component(x, a) < s - tol) off += 2 * (s - sign * component(x, a)) * axisUnit(a, sign);
        }
      }
    } else if (c.kind == GeoCommandKind::DrawBox) {  // solid block: outward, through the nearest faces
      const SolidBlock& b = solids.at(owner[i]);
      real dmin = std::numeric_limits<real>::max();
      real d[6];  // to the outermost layer on each wetted side
      for (int f = 0; f < 6; ++f) {
        d[f] = f % 2 ? b.extent[f] - component(x, f / 2) : component(x, f / 2) - b.extent[f];
        if (!b.wet[f]) d[f] = std::numeric_limits<real>::max();
        dmin = std::min(dmin, d[f]);
      }
      if (dmin == std::numeric_limits<real>::max()) continue;  // no fluid at any side: unexplained
      for (int f = 0; f < 6; ++f)
        if (d[f] <= dmin + tol) off += 2 * (d[f] + dp / 2) * axisUnit(f / 2, f % 2 ? real(1) : real(-1));
    } else {  // cylinder or sphere: radially, across the drawn radius
      Real3 radial = x - c.point;
      if (c.kind == GeoCommandKind::DrawCylinder) cylinderRadial(c, x, tol, radial);
      const real r = norm(radial);
      if (r <= tol) continue;  // on the axis: no direction
      off = (2 * (c.radius - r) / r) * radial;
    }
    ghost[i] = off;
    explained[i] = 1;
  }
  if (!def.normals.geometryFile.empty()) {  // the file's surface wins where it reaches
    const std::vector<char> fromFile =
        ghostsFromGeometryFile(def.normals, def.dim, ps, def.normals.distanceH * support / 2, tol, ghost);
    std::size_t nFile = 0, nBeyond = 0, nOn = 0;
    for (std::size_t i = 0; i < nb; ++i) {
      nFile += fromFile[i] == kGhostFromFile;
      nBeyond += fromFile[i] == kGhostBeyondReach;
      nOn += fromFile[i] == kGhostOnSurface;
      explained[i] = explained[i] || fromFile[i] == kGhostFromFile;
    }
    if (nFile < nb)
      warnings.push_back("mDBC: " + std::to_string(nFile) + " of " + std::to_string(nb) +
                         " boundary particles take their normals from " + def.normals.geometryFile + "; " +
                         std::to_string(nBeyond) + " lie beyond distanceh * h of it and " +
                         std::to_string(nOn) +
                         " on it (no direction): those keep the normals of the drawing commands, if any");
  }
  std::size_t unexplained = 0;
  for (std::size_t i = 0; i < nb; ++i) unexplained += !explained[i];
  if (unexplained > 0)
    warnings.push_back("mDBC: " + std::to_string(unexplained) +
                       " boundary particles have no normal from the geometry (fillbox walls, cylinder axes); "
                       "they keep rho0");
  return ghost;
}

std::vector<OpenZoneSpec> buildOpenZones(const CaseDef& def, const ParticleSet& ps, const SimParams& p) {
  std::vector<OpenZoneSpec> zones;
  for (const InoutZoneDef& d : def.inout) {
    OpenZoneSpec z;
    z.mk = d.mkFluid;
    const int axis = d.direction / 2;
    const real sign = d.direction % 2 ? real(-1) : real(1);
    if (def.dim == 2 && axis == 1)
      throw CaseError(d.loc, "a 2D case lies in the x-z plane: no front/back zone");
    OpenZone& g = z.zone;
    g.normal = axisUnit(axis, sign);
    real pmin = std::numeric_limits<real>::max(), pmax = std::numeric_limits<real>::lowest();
    Real3 lo{pmin, pmin, pmin}, hi{pmax, pmax, pmax};
    std::size_t count = 0;
    for (std::size_t i = ps.nBound; i < ps.size(); ++i) {
      if (ps.mk[i] != d.mkFluid) continue;
      ++count;
      const real proj = dot(ps.pos[i], g.normal);
      pmin = std::min(pmin, proj), pmax = std::max(pmax, proj);
      for (int a = 0; a < 3; ++a) {
        setComponent(lo, a, std::min(component(lo, a), component(ps.pos[i], a)));
        setComponent(hi, a, std::max(component(hi, a), component(ps.pos[i], a)));
      }
    }
    if (count == 0) throw CaseError(d.loc, "no fluid particles with mkfluid=" + std::to_string(d.mkFluid));
    g.plane = pmax + p.dp / 2;
    g.length = pmax - pmin + p.dp;
    const int layers = static_cast<int>(std::lround(g.length / p.dp));
    if (d.layers > 0 && d.layers != layers)
      throw CaseError(d.loc, "<layers value=" + std::to_string(d.layers) + "> but the zone's particles are " +
                                 std::to_string(layers) + " layers deep");
    if (g.length < p.support - real(1e-9) * p.dp)
      throw CaseError(d.loc, "the zone is " + std::to_string(layers) +
                                 " layers deep, less than the kernel support (" +
                                 std::to_string(p.support / p.dp) + " dp): draw it deeper");
    const Real3 half{p.dp / 2, p.dp / 2, p.dp / 2};
    g.lo = lo - half;
    g.hi = hi + half;
    g.velocityMode = d.velocityMode == 2 ? kOpenExtrapolated : kOpenImposed;
    z.times = d.velTimes;
    z.speeds = d.velValues;
    if (g.velocityMode == kOpenImposed && z.speeds.empty()) z.times = {0}, z.speeds = {0};
    g.velocity = z.velocityAt(0);
    g.rhoMode = d.rhoMode == 0 ? kOpenImposed : kOpenExtrapolated;
    if (1 + d.pressure / p.B <= 0)
      throw CaseError(d.loc, "imposed pressure below -B: raise the speed of sound");
    g.rhoImposed = p.rho0 * static_cast<real>(std::pow(1 + d.pressure / p.B, 1 / p.gamma));
    g.nonReflecting = d.nonReflecting ? 1 : 0;
    zones.push_back(z);
  }
  // Zones must not overlap: a particle belongs to one buffer.
  for (std::size_t i = ps.nBound; i < ps.size(); ++i) {
    int inside = 0;
    for (const OpenZoneSpec& z : zones) {
      const real d = zoneDepth(z.zone, ps.pos[i]);
      inside += d > 0 && d <= z.zone.length && inZoneLateral(z.zone, ps.pos[i]);
    }
    if (inside > 1) throw CaseError(def.inout.back().loc, "open-boundary zones overlap");
  }
  return zones;
}

std::vector<BodySpec> buildBodies(const CaseDef& def, const ParticleSet& ps) {
  std::vector<BodySpec> bodies;
  for (const BodyDef& d : def.bodies) {
    BodySpec b;
    b.mk = d.mkBound;
    Real3 sum;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ps.nBound; ++i)
      if (ps.mk[i] == d.mkBound) sum += ps.pos[i], ++n;
    if (n == 0) throw CaseError(d.loc, "no boundary particles with mkbound=" + std::to_string(d.mkBound));
    b.center = d.centerGiven ? d.center : (real(1) / real(n)) * sum;
    bodies.push_back(b);
  }
  return bodies;
}

}  // namespace vrsph
