// <execution><special><probes>: points and lines where the run samples the SPH-interpolated
// velocity, pressure and density into probes.csv (VRSPH extension).
#pragma once
#include <string>
#include <vector>

#include "case/SourceLoc.h"
#include "physics/Real3.h"

namespace vrsph {

/// A point (points == 1, p2 unused) or a line of `points` evenly spaced samples from p1 to p2.
struct ProbeDef {
  std::string name;
  bool line = false;
  Real3 p1, p2;
  int points = 1;
  SourceLoc loc;
};

struct ProbesDef {
  double interval = 0;  // seconds between samples; 0: TimeOut
  std::vector<ProbeDef> probes;
  SourceLoc loc;
};

}  // namespace vrsph
