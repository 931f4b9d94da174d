// From a case to a ready solver: options, the subdomains of the chosen backend and the driver.
#pragma once
#include <memory>
#include <vector>

#include "case/CaseDef.h"
#include "case/GeneratedCase.h"
#include "core/SolverOptions.h"
#include "core/Subdomain.h"
#include "src_lts/Driver.h"

namespace vrsph {

SolverOptions solverOptionsFor(const CaseDef& c);
DriverConfig driverConfigFor(const CaseDef& c, const SimParams& p);

struct Solver {
  std::vector<std::unique_ptr<Subdomain>> subdomains;
  std::unique_ptr<Driver> driver;
};

/// The CPU backend; one subdomain per resolution (one for now).
Solver makeCpuSolver(const CaseDef& c, const GeneratedCase& g);

}  // namespace vrsph
