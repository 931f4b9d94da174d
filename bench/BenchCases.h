// The benchmark cases of vrsph-bench and vrsph-bench-gpu, built in code (no XML), the boundary-pass
// pair count and the table formatting both executables share. Header-only.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/ParticleGenerator.h"
#include "core/GridGeometry.h"
#include "core/Subdomain.h"
#include "cpu/CellSort.h"

namespace vrsph::bench {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// ---------------------------------------------------------------------------------------------
// Cases, built in code (no XML).

enum class CaseKind { TaylorGreen2D, PeriodicBox3D, DamBreak2D, DamBreak3D };

struct CaseInfo {
  CaseKind kind;
  const char* name;
  int dim;
};

inline const CaseInfo kCases[] = {
    {CaseKind::TaylorGreen2D, "taylorgreen2d", 2},
    {CaseKind::PeriodicBox3D, "periodicbox3d", 3},
    {CaseKind::DamBreak2D, "dambreak2d", 2},
    {CaseKind::DamBreak3D, "dambreak3d", 3},
};

/// The case names, for the --cases check of both benchmarks.
inline std::vector<std::string> caseNames() {
  std::vector<std::string> n;
  for (const CaseInfo& c : kCases) n.push_back(c.name);
  return n;
}

inline SourceLoc benchLoc(const char* element) {
  return SourceLoc{"<vrsph-bench>", 0, element};
}

inline GeoCommand setMk(GeoCommandKind kind, int mk) {
  GeoCommand c;
  c.kind = kind;
  c.mk = mk;
  c.loc = benchLoc(kind == GeoCommandKind::SetMkFluid ? "setmkfluid" : "setmkbound");
  return c;
}

inline GeoCommand box(unsigned faces, Real3 point, Real3 size) {
  GeoCommand c;
  c.kind = GeoCommandKind::DrawBox;
  c.faces = faces;
  c.point = point;
  c.size = size;
  c.loc = benchLoc("drawbox");
  return c;
}

/// Common part: Wendland, symplectic, coefh 1.2 (2D) or 1.0 (3D), DualSPHysics defaults otherwise.
inline CaseDef baseCase(const char* name, int dim) {
  CaseDef c;
  c.file = "<vrsph-bench>";
  c.name = name;
  c.dim = dim;
  c.constants.coefh = dim == 2 ? real(1.2) : real(1.0);
  c.constants.loc = benchLoc("constantsdef");
  c.definitionLoc = benchLoc("definition");
  c.params.kernel = KernelType::Wendland;
  c.params.stepAlgorithm = StepAlgorithm::Symplectic;
  c.params.domain.loc = benchLoc("simulationdomain");
  return c;
}

/// Side of the lattice (nodes per axis) of a periodic box of about `target` particles; at least
/// 12 nodes, since the generator needs a period of 3 kernel supports (about 10.4 dp).
inline int periodicSide(int dim, double target) {
  return std::max(12, static_cast<int>(std::lround(std::pow(target, 1.0 / dim))));
}

/// Taylor-Green vortex (2D, x-z plane) or its extrusion along y (3D): unit periodic box, u0 = 1,
/// laminar viscosity nu = 0.01 (Re = 100), c0 = 10 u0, no gravity, no boundaries, no density
/// diffusion, no shifting.
inline CaseDef periodicCase(const CaseInfo& ci, double target) {
  CaseDef c = baseCase(ci.name, ci.dim);
  const int n = periodicSide(ci.dim, target);
  const real length = 1;
  c.dp = length / n;
  const real extent = (n - 1) * c.dp;  // the period is extent + dp
  const real ey = ci.dim == 3 ? extent : 0;
  c.pointMin = Real3{0, 0, 0};
  c.pointMax = Real3{extent, ey, extent};
  c.commands.push_back(setMk(GeoCommandKind::SetMkFluid, 0));
  c.commands.push_back(box(kFaceSolid, Real3{0, 0, 0}, Real3{extent, ey, extent}));
  c.constants.gravity = Real3{0, 0, 0};
  c.constants.rhopGradient = 1;
  c.constants.speedSound = 10;
  c.constants.speedSoundAuto = false;
  c.params.viscoType = ViscoType::Laminar;
  c.params.visco = real(0.01);
  c.params.densityDT = DensityDiffusionType::None;
  c.params.shifting = ShiftingMode::None;
  c.params.periodic = {true, ci.dim == 3, true};
  c.initials.taylorGreen.enabled = true;
  c.initials.taylorGreen.mkFluid = 0;
  c.initials.taylorGreen.u0 = 1;
  c.initials.taylorGreen.length = length;
  c.initials.taylorGreen.loc = benchLoc("taylorgreen");
  return c;
}

/// Dam-break tank, in lattice units of the column width m: a water column m x 2m (x, z; m wide in
/// y in 3D) at the left wall of a tank 4m x 3m (2D) or 3m x m x 2m (3D); walls of nl layers
/// (nl = ceil(support / dp) = 4) on the bottom and the sides, open at the top. DualSPHysics
/// dam-break settings: artificial viscosity 0.01, Fourtakas density diffusion 0.1, DBC.
struct TankShape {
  int tank, height, layers;  // tank length and wall height (nodes), wall layers
};

inline TankShape tankShape(int dim, int m) {
  const int layers = 4;
  return dim == 2 ? TankShape{4 * m, 3 * m, layers} : TankShape{3 * m, 2 * m, layers};
}

/// Approximate particle count (fluid + walls) of the tank with column width m.
inline double tankCount(int dim, int m) {
  const TankShape s = tankShape(dim, m);
  const double l = s.layers;
  if (dim == 2) return 2.0 * m * m + l * (s.tank + 2 * l) + 2 * l * s.height;
  const double w = m;
  return 2.0 * m * m * m + l * (s.tank + 2 * l) * (w + 2 * l) + 2 * l * (w + 2 * l) * s.height +
         2 * l * s.tank * s.height;
}

inline CaseDef tankCase(const CaseInfo& ci, double target) {
  CaseDef c = baseCase(ci.name, ci.dim);
  int m = 4;
  while (tankCount(ci.dim, m + 1) <= target) ++m;
  if (std::abs(tankCount(ci.dim, m + 1) - target) < std::abs(tankCount(ci.dim, m) - target)) ++m;
  const TankShape s = tankShape(ci.dim, m);
  const bool is3d = ci.dim == 3;
  c.dp = real(0.4) / (2 * m);  // the column is 0.4 high, as in the Martin & Moyce case
  const real dp = c.dp;
  const real wy = is3d ? (m - 1) * dp : 0;
  const int nl = s.layers;
  c.pointMin = Real3{-nl * dp, is3d ? -nl * dp : 0, -nl * dp};
  c.pointMax = Real3{(s.tank - 1 + nl) * dp, is3d ? (m - 1 + nl) * dp : 0, (s.height - 1) * dp};
  c.commands.push_back(setMk(GeoCommandKind::SetMkFluid, 0));
  c.commands.push_back(box(kFaceSolid, Real3{0, 0, 0}, Real3{(m - 1) * dp, wy, (2 * m - 1) * dp}));
  c.commands.push_back(setMk(GeoCommandKind::SetMkBound, 0));
  const unsigned faces = kFaceBottom | kFaceLeft | kFaceRight | (is3d ? kFaceFront | kFaceBack : 0u);
  for (int l = 1; l <= nl; ++l) {
    const real y0 = is3d ? -l * dp : 0, sy = is3d ? wy + 2 * l * dp : 0;
    c.commands.push_back(box(faces, Real3{-l * dp, y0, -l * dp},
                             Real3{(s.tank - 1 + 2 * l) * dp, sy, (s.height - 1 + l) * dp}));
  }
  c.constants.gravity = Real3{0, 0, real(-9.81)};
  c.constants.rhopGradient = 2;
  c.constants.coefSound = 20;
  c.params.viscoType = ViscoType::Artificial;
  c.params.visco = real(0.01);
  c.params.densityDT = DensityDiffusionType::Fourtakas;
  c.params.densityDTValue = real(0.1);
  c.params.shifting = ShiftingMode::None;
  // Room above the walls for the splash, as in examples/dambreak2d.
  c.params.domain.posMax[2] = DomainBound{true, 50, true};
  return c;
}

inline CaseDef makeCase(const CaseInfo& ci, double target) {
  return ci.kind == CaseKind::TaylorGreen2D || ci.kind == CaseKind::PeriodicBox3D ? periodicCase(ci, target)
                                                                                  : tankCase(ci, target);
}
/// periodicbox3d with a central refinement box (dpratio 2), the case of the VRes cost rows: the
/// box's side is 0.48 of the period, a volume share f = 0.11 close to the 1/9 at which the box's
/// 8 f of the coarse count is half of all particles (8 f = 1 - f). The flow (in x-z) crosses the x and z
/// faces of the box, so particles are created, converted and removed at both interfaces every step.
inline CaseDef periodicVresCase(double target) {
  const CaseInfo ci{CaseKind::PeriodicBox3D, "periodicbox3d-vres", 3};
  CaseDef c = periodicCase(ci, target * 9 / 16);  // N0 (1 - f + 8 f) = target for f = 1/9
  const real period = c.pointMax.x + c.dp, side = real(0.48) * period;
  VresBoxDef b;
  b.dpRatio = 2;
  b.point = Real3{(period - side) / 2, (period - side) / 2, (period - side) / 2};
  b.size = Real3{side, side, side};
  b.loc = benchLoc("bufferbox");
  c.vres.present = true;
  c.vres.loc = benchLoc("vres");
  c.vres.boxes.push_back(b);
  return c;
}

/// Boundary-pass pairs at the current positions: boundary particles gathering from fluid
/// particles, the loop of interactBoundParticle.
inline std::uint64_t boundaryPassPairs(const Subdomain& sd) {
  const SnapshotData s = sd.snapshot(0, 0);
  const std::size_t nb = sd.particleCount() - sd.fluidCount();
  if (nb == 0) return 0;
  const int nf = static_cast<int>(sd.fluidCount());
  GridView g = makeGridGeometry(sd.params());
  std::vector<Real3> fluidPos(s.pos.begin() + static_cast<std::ptrdiff_t>(nb), s.pos.end());
  CellSort cs;
  cs.build(g, fluidPos.data(), nf);
  std::vector<Real3> scratch;
  cs.apply(fluidPos, scratch);
  g.cellStart = cs.cellStart().data();
  g.pos = fluidPos.data();
  const int n = static_cast<int>(nb);
  std::uint64_t pairs = 0;
#pragma omp parallel for reduction(+ : pairs) schedule(dynamic, 256)
  for (int a = 0; a < n; ++a) {
    std::uint64_t c = 0;
    forEachNeighbour(g, s.pos[static_cast<std::size_t>(a)], [&](int, Freal3, freal r2) { c += r2 > 0; });
    pairs += c;
  }
  return pairs;
}

inline std::string fmtSci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

inline std::string fmtFix(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

inline std::string fmtStep(double s) {
  char buf[32];
  if (s < 0.01)
    std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
  else if (s < 1)
    std::snprintf(buf, sizeof buf, "%.1f ms", s * 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

inline std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace vrsph::bench
