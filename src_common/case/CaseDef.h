// The case model: what an XML case says, before any particle exists.
// Keys and defaults follow DualSPHysics so that its cases read the same here.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "case/BoundaryDef.h"
#include "case/LtsDef.h"
#include "case/ProbeDef.h"
#include "case/SourceLoc.h"
#include "case/VresDef.h"
#include "physics/PhysicsOptions.h"
#include "physics/Real3.h"

namespace vrsph {

enum class StepAlgorithm { Verlet = 1, Symplectic = 2 };
enum class ShiftingMode { None = 0, IgnoreBound = 1, IgnoreFixed = 2, Full = 3 };
enum class BoundaryMethod { DBC = 1, MDBC = 2 };

/// constantsdef. A value flagged auto is computed from the particles (DualSPHysics rules).
struct Constants {
  Real3 gravity{0, 0, -9.81};
  real rho0 = 1000;
  int rhopGradient = 2;  // 1: rho0 everywhere, 2: water column above, 3: max water height
  real hswl = 0;
  bool hswlAuto = true;
  real gamma = 7;
  real speedSystem = 0;
  bool speedSystemAuto = true;
  real coefSound = 20;
  real speedSound = 0;
  bool speedSoundAuto = true;
  real coefh = 1.0;  // h = coefh * sqrt(dim) * dp
  real hdp = 0;      // h = hdp * dp when > 0 (takes precedence over coefh)
  real h = 0;
  bool hAuto = true;
  real b = 0;
  bool bAuto = true;
  real massBound = 0;
  bool massBoundAuto = true;
  real massFluid = 0;
  bool massFluidAuto = true;
  real cflNumber = 0.2;
  SourceLoc loc;
};

enum class GeoCommandKind {
  SetDrawMode,
  SetMkFluid,
  SetMkBound,
  SetMkVoid,
  DrawBox,
  FillBox,
  DrawCylinder,
  DrawSphere,
  ShapeOut
};
enum class DrawMode { Full, Solid, Face, Wire };

/// Faces of drawbox/boxfill; Solid fills the volume.
enum BoxFace : unsigned {
  kFaceBottom = 1u << 0,
  kFaceTop = 1u << 1,
  kFaceLeft = 1u << 2,
  kFaceRight = 1u << 3,
  kFaceFront = 1u << 4,
  kFaceBack = 1u << 5,
  kFaceSolid = 1u << 6,
  kFaceAll = 0x3fu,
};

/// One entry of <commands><mainlist>, in file order.
struct GeoCommand {
  GeoCommandKind kind = GeoCommandKind::DrawBox;
  SourceLoc loc;
  int mk = 0;                      // SetMkFluid / SetMkBound
  DrawMode mode = DrawMode::Full;  // SetDrawMode
  unsigned faces = kFaceSolid;     // DrawBox
  Real3 point;                     // box corner, cylinder first axis point, sphere centre, fillbox box corner
  Real3 size;                      // box size, fillbox box size
  Real3 point2;                    // cylinder second axis point
  real radius = 0;                 // cylinder, sphere
  Real3 seed;                      // fillbox seed point (its x, y, z attributes)
  std::string file;                // ShapeOut
};

/// One end of <simulationdomain>: "default", "default + 0.5", "default - 10%" or a number.
struct DomainBound {
  bool useDefault = true;
  real value = 0;  // absolute value (useDefault == false) or increment
  bool percent = false;
};

struct DomainSpec {
  std::array<DomainBound, 3> posMin, posMax;
  SourceLoc loc;
};

/// <initials><velocity mkfluid= x= y= z=>: a uniform initial velocity for one fluid mk.
/// <initials><velocity mkfluid= x= y= z=> or, as DualSPHysics's uniform profile, <direction> with
/// <velocity v=>; with <onlypos><posmin/><posmax/></onlypos> only the particles inside that box.
/// Applied in file order: a later one overrides an earlier one where both apply.
struct VelocityInit {
  int mkFluid = 0;
  Real3 velocity;
  bool onlyPos = false;
  Real3 posMin, posMax;
  SourceLoc loc;
};

/// VRSPH extension <initials><taylorgreen u0= length= mkfluid=>: the analytic Taylor-Green
/// field in the x-z plane (velocity and the pressure through the EOS).
struct TaylorGreenInit {
  bool enabled = false;
  int mkFluid = 0;
  real u0 = 1;
  real length = 1;
  SourceLoc loc;
};

struct Initials {
  std::vector<VelocityInit> velocities;
  TaylorGreenInit taylorGreen;
};

/// <execution><parameters>
struct Parameters {
  StepAlgorithm stepAlgorithm = StepAlgorithm::Symplectic;
  int verletSteps = 40;
  KernelType kernel = KernelType::Wendland;
  ViscoType viscoType = ViscoType::Artificial;
  real visco = 0.01;  // alpha (artificial) or kinematic viscosity nu (laminar)
  real viscoBoundFactor = 1;
  real backgroundPressure = 0;  // VRSPH key BackgroundPressure (Pa), added in the momentum equation
  bool wallNoSlip = false;      // VRSPH key WallNoSlip: no-slip wall velocity for viscous terms (DBC)
  DensityDiffusionType densityDT = DensityDiffusionType::None;
  real densityDTValue = 0.1;
  ShiftingMode shifting = ShiftingMode::None;
  real shiftCoef = -2;
  int shiftModel = 0;  // VRSPH key ShiftingModel: 0 Fickian (DualSPHysics), 1 PST (delta+-SPH)
  real shiftTFS = 0;   // 0: default threshold (1.5 in 2D, 2.75 in 3D)
  BoundaryMethod boundary = BoundaryMethod::DBC;
  int slipMode = 1;  // mDBC SlipMode: 1 wall velocity (DBC), 2 no-slip, 3 free slip
  real timeMax = 1;
  real timeOut = 0.1;
  real rhopOutMin = 700;
  real rhopOutMax = 1300;
  real partsOutMax = 1;  // fraction of the fluid that may be excluded before the run stops
  real dtIni = 0;
  real dtMin = 0;
  real dtFixed = 0;
  real coefDtMin = 0.05;
  std::array<bool, 3> periodic{false, false, false};
  DomainSpec domain;
};

/// <casedef><normals> (DualSPHysics): mDBC normals from a boundary geometry file, each boundary
/// particle mirrored across its closest point of that surface; without it, from the drawing
/// commands. <distanceh value=> sets the reach, distanceh * h from the surface.
struct NormalsDef {
  std::string geometryFile;  // resolved path ([CaseName] replaced); empty: from the drawing commands
  real distanceH = 2;
  SourceLoc loc;
};

struct CaseDef {
  std::string file;  // path of the XML
  std::string name;  // file stem
  Constants constants;
  int dim = 3;  // 2 when pointmin.y == pointmax.y
  real dp = 0;
  Real3 pointMin, pointMax;
  SourceLoc definitionLoc;
  std::vector<GeoCommand> commands;
  NormalsDef normals;
  Initials initials;
  Parameters params;
  ProbesDef probes;                   // <special><probes>
  std::vector<BodyDef> bodies;        // <special><forces>
  std::vector<InoutZoneDef> inout;    // <special><inout>
  VresDef vres;                       // <casedef><vres>
  LtsDef lts;                         // <execution><lts>
  std::vector<std::string> warnings;  // ignored DualSPHysics elements and keys
};

}  // namespace vrsph
