#include "app/SolverSetup.h"

#include <algorithm>

#include "cpu/CpuSubdomain.h"

namespace vrsph {

SolverOptions solverOptionsFor(const CaseDef& c) {
  const Parameters& p = c.params;
  SolverOptions o;
  o.kernel = p.kernel;
  o.visco = p.visco > 0 ? p.viscoType : ViscoType::None;
  o.ddt = p.densityDTValue > 0 ? p.densityDT : DensityDiffusionType::None;
  o.shifting = p.shifting != ShiftingMode::None;
  o.shiftWithBound = p.shifting == ShiftingMode::Full;
  o.integrator = p.stepAlgorithm == StepAlgorithm::Verlet ? Integrator::Verlet : Integrator::Symplectic;
  o.verletSteps = p.verletSteps > 0 ? p.verletSteps : 40;
  return o;
}

DriverConfig driverConfigFor(const CaseDef& c, const SimParams& p) {
  DriverConfig d;
  d.dtFixed = c.params.dtFixed;
  // DualSPHysics' floor CoefDtMin * h / c0, taken against the viscous limit too where that is
  // the smaller one (low-Reynolds flows), so that the floor never overrides a stability bound.
  double floorDt = p.h / p.c0;
  if (p.nu > 0) floorDt = std::min(floorDt, 0.125 * p.h * p.h / p.nu);
  d.dtMin = c.params.dtMin > 0 ? c.params.dtMin : c.params.coefDtMin * floorDt;
  return d;
}

Solver makeCpuSolver(const CaseDef& c, const GeneratedCase& g) {
  Solver s;
  s.subdomains.push_back(std::make_unique<CpuSubdomain>(0, g.params, solverOptionsFor(c), g.particles));
  std::vector<Subdomain*> raw;
  for (auto& sd : s.subdomains) raw.push_back(sd.get());
  s.driver = std::make_unique<Driver>(raw, nullptr, driverConfigFor(c, g.params));
  return s;
}

}  // namespace vrsph
