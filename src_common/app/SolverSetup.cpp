#include "app/SolverSetup.h"

#include <algorithm>
#include <stdexcept>

#include "cpu/CpuSubdomain.h"
#include "physics/LaneSplit.h"
#include "src_mr/VresCoupler.h"
#ifdef VRSPH_HAVE_CUDA
#include "gpu/GpuDevice.h"
#include "gpu/GpuSubdomain.h"
#endif

namespace vrsph {

SolverOptions solverOptionsFor(const CaseDef& c, const SubdomainDef& sd) {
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
  o.bodies = sd.bodies;
  o.zones = sd.zones;
  o.interfaces = sd.interfaces;
  o.vresOrder = c.vres.order;
  // From the generated case, which a restart makes again: the same lanes on every backend and run.
  o.lanes = lanesFor(!sd.interfaces.empty(), sd.particles.nFluid());
  return o;
}

DriverConfig driverConfigFor(const CaseDef& c, const GeneratedCase& g) {
  DriverConfig d;
  d.dtFixed = c.params.dtFixed;
  d.lts = c.lts.active;
  d.rule = c.lts.rule;
  d.maxLevel = c.lts.maxLevel;
  d.maxLevelDiff = c.lts.maxLevelDiff;
  d.repeatMargin = c.lts.repeatMargin;
  d.midStepCoupling = c.vres.midStepRefill;
  for (const SubdomainDef& sd : g.subdomains)
    for (const VresBox& b : sd.interfaces) {
      const std::pair<int, int> pair{std::min(sd.index, b.partner), std::max(sd.index, b.partner)};
      if (std::find(d.coupled.begin(), d.coupled.end(), pair) == d.coupled.end()) d.coupled.push_back(pair);
    }
  // DualSPHysics' floor CoefDtMin * h / c0, taken against the viscous limit too where that is
  // the smaller one (low-Reynolds flows), so that the floor never overrides a stability bound.
  // Each subdomain's own h gives its own floor.
  for (const SubdomainDef& sd : g.subdomains) {
    const SimParams& p = sd.params;
    double floorDt = p.h / p.c0;
    if (p.nu > 0) floorDt = std::min(floorDt, 0.125 * p.h * p.h / p.nu);
    d.dtMinPer.push_back(c.params.dtMin > 0 ? c.params.dtMin : c.params.coefDtMin * floorDt);
  }
  return d;
}

namespace {
/// One subdomain per resolution of the case, of backend Sd, sharing the run's id allocator.
template <class Sd>
Solver build(const CaseDef& c, const GeneratedCase& g) {
  Solver s;
  s.ids = std::make_unique<IdAllocator>(g.nextId);
  std::vector<Subdomain*> raw;
  for (const SubdomainDef& sd : g.subdomains) {
    s.subdomains.push_back(std::make_unique<Sd>(sd.index, sd.params, solverOptionsFor(c, sd), sd.particles));
    s.subdomains.back()->setIdAllocator(s.ids.get());
    raw.push_back(s.subdomains.back().get());
  }
  if (g.subdomains.size() > 1) {
    auto coupler = std::make_unique<VresCoupler>(raw, g);
    coupler->prime(0);
    s.coupler = std::move(coupler);
  }
  s.driver = std::make_unique<Driver>(raw, s.coupler.get(), driverConfigFor(c, g));
  return s;
}
}  // namespace

Solver makeCpuSolver(const CaseDef& c, const GeneratedCase& g) {
  return build<CpuSubdomain>(c, g);
}

Solver makeGpuSolver(const CaseDef& c, const GeneratedCase& g) {
#ifdef VRSPH_HAVE_CUDA
  return build<gpu::GpuSubdomain>(c, g);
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
