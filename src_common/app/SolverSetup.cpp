#include "app/SolverSetup.h"

#include <algorithm>
#include <stdexcept>

#include "cpu/CpuSubdomain.h"
#ifdef VRSPH_HAVE_CUDA
#include "gpu/GpuDevice.h"
#include "gpu/GpuSubdomain.h"
#endif

namespace vrsph {

SolverOptions solverOptionsFor(const CaseDef& c, const GeneratedCase& g) {
  const Parameters& p = c.params;
  SolverOptions o;
  o.kernel = p.kernel;
  o.visco = p.visco > 0 ? p.viscoType : ViscoType::None;
  o.ddt = p.densityDTValue > 0 ? p.densityDT : DensityDiffusionType::None;
  o.shifting = p.shifting != ShiftingMode::None;
  o.shiftWithBound = p.shifting == ShiftingMode::Full;
  o.integrator = p.stepAlgorithm == StepAlgorithm::Verlet ? Integrator::Verlet : Integrator::Symplectic;
  o.verletSteps = p.verletSteps > 0 ? p.verletSteps : 40;
  o.mdbcSlip = p.boundary == BoundaryMethod::MDBC ? p.slipMode : 0;
  o.bodies = g.bodies;
  o.zones = g.zones;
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

namespace {
Solver withDriver(Solver s, const CaseDef& c, const GeneratedCase& g) {
  std::vector<Subdomain*> raw;
  for (auto& sd : s.subdomains) raw.push_back(sd.get());
  s.driver = std::make_unique<Driver>(raw, nullptr, driverConfigFor(c, g.params));
  return s;
}
}  // namespace

Solver makeCpuSolver(const CaseDef& c, const GeneratedCase& g) {
  Solver s;
  s.subdomains.push_back(std::make_unique<CpuSubdomain>(0, g.params, solverOptionsFor(c, g), g.particles));
  return withDriver(std::move(s), c, g);
}

Solver makeGpuSolver(const CaseDef& c, const GeneratedCase& g) {
#ifdef VRSPH_HAVE_CUDA
  Solver s;
  s.subdomains.push_back(std::make_unique<gpu::GpuSubdomain>(0, g.params, solverOptionsFor(c, g), g.particles));
  return withDriver(std::move(s), c, g);
#else
  (void)c;
  (void)g;
  throw std::runtime_error("--gpu: " + gpuUnavailableReason());
#endif
}

Solver makeSolver(const CaseDef& c, const GeneratedCase& g, bool gpu) {
  return gpu ? makeGpuSolver(c, g) : makeCpuSolver(c, g);
}

std::string gpuUnavailableReason() {
#ifdef VRSPH_HAVE_CUDA
  const gpu::DeviceInfo d = gpu::queryDevice();
  return d.usable ? std::string() : "no usable CUDA device: " + d.reason;
#else
  return "this vrsph was built without the CUDA backend (configure with nvcc available, see docs/gpu.md)";
#endif
}

std::string gpuBackendStatus() {
#ifdef VRSPH_HAVE_CUDA
  const gpu::DeviceInfo d = gpu::queryDevice();
  if (d.usable) return "built (sm_" + d.builtFor + "), device: " + gpu::describe(d);
  if (d.count == 0) return "built (sm_" + d.builtFor + "), no CUDA device found (" + d.reason + ")";
  return "built (sm_" + d.builtFor + "), device " + gpu::describe(d) + " not usable: " + d.reason;
#else
  return "not built (configure with nvcc available, see docs/gpu.md)";
#endif
}

}  // namespace vrsph
