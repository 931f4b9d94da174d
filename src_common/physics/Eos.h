// Tait equation of state p = B[(rho/rho0)^gamma - 1] and its inverse.
#pragma once
#include <cmath>

#include "physics/HostDevice.h"
#include "physics/Real3.h"

namespace vrsph {

VRSPH_HD real taitPressure(real rho, real rho0, real B, real gamma) {
  const real x = rho / rho0;
  if (gamma == real(7)) {
    const real x2 = x * x;
    return B * (x2 * x2 * x2 * x - 1);  // the usual gamma, without pow
  }
  return B * (std::pow(x, gamma) - 1);
}

/// The pressure the momentum equation uses: the EOS plus the case's background pressure.
VRSPH_HD real momentumPressure(real rho, real rho0, real B, real gamma, real pBackground) {
  return taitPressure(rho, rho0, B, gamma) + pBackground;
}

VRSPH_HD real taitDensity(real p, real rho0, real B, real gamma) {
  return rho0 * std::pow(1 + p / B, 1 / gamma);
}

}  // namespace vrsph
