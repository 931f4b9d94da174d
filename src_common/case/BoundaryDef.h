// <execution><special>: bodies whose fluid force is written (<forces>) and open-boundary zones
// (<inout>, after DualSPHysics' inlet/outlet).
#pragma once
#include <vector>

#include "case/SourceLoc.h"
#include "physics/Real3.h"

namespace vrsph {

/// <forces><body mkbound= refvelocity= refarea= [refdensity=] [dragaxis=] [liftaxis=]>
///   [<center x= y= z= />]: force and moment on the boundary particles of one mk, and
///   Cd = 2 F.drag / (rho U^2 A), Cl = 2 F.lift / (rho U^2 A).
struct BodyDef {
  int mkBound = 0;
  double refVelocity = 1, refDensity = 0, refArea = 1;  // refDensity 0: rho0
  int dragAxis = 0, liftAxis = 2;
  bool centerGiven = false;
  Real3 center;  // moments about it (default: the centroid of the body's particles)
  SourceLoc loc;
};

/// <inout><zone2d|zone3d>: the fluid particles of mkfluid form the buffer; direction points from
/// the buffer into the fluid.
struct InoutZoneDef {
  int mkFluid = 0;
  int direction = 0;  // axis * 2 + (1 if negative): right 0, left 1, back 2, front 3, top 4, bottom 5
  int layers = 0;     // 0: from the particles
  int velocityMode = 0;                // 0 fixed, 1 piecewise linear in time, 2 extrapolated
  std::vector<double> velTimes, velValues;  // mode 0: one value; mode 1: the table
  int rhoMode = 2;                     // 0 fixed (from <imposerhop pressure=> or rho0), 2 extrapolated
  double pressure = 0;                 // mode 0
  bool nonReflecting = false;          // VRSPH attribute nonreflecting: Riemann-invariant zone
  SourceLoc loc;
};

}  // namespace vrsph
