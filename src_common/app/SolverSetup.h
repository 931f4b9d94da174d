// From a case to a ready solver: options, the subdomains of the chosen backend and the driver.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/GeneratedCase.h"
#include "core/SolverOptions.h"
#include "core/Subdomain.h"
#include "src_lts/Driver.h"

namespace vrsph {

SolverOptions solverOptionsFor(const CaseDef& c, const SubdomainDef& sd);
DriverConfig driverConfigFor(const CaseDef& c, const GeneratedCase& g);

struct Solver {
  std::unique_ptr<IdAllocator> ids;  // shared by the subdomains: ids unique across them
  std::vector<std::unique_ptr<Subdomain>> subdomains;
  std::unique_ptr<Coupler> coupler;  // variable resolution only
  std::unique_ptr<Driver> driver;
};

/// The CPU backend; one subdomain per resolution.
Solver makeCpuSolver(const CaseDef& c, const GeneratedCase& g);
/// The CUDA backend (gpu/); throws std::runtime_error when it is not built or finds no usable device.
Solver makeGpuSolver(const CaseDef& c, const GeneratedCase& g);
Solver makeSolver(const CaseDef& c, const GeneratedCase& g, bool gpu);

/// Empty when the GPU backend can run here, else why not (for the user).
std::string gpuUnavailableReason();
/// One line for `vrsph info`: "built, device: NVIDIA H100 ...", "built, no CUDA device found (...)"
/// or "not built (configure with nvcc available, see docs/gpu.md)".
std::string gpuBackendStatus();

}  // namespace vrsph
