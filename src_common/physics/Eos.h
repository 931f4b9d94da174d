// Tait equation of state p = B[(rho/rho0)^gamma - 1] and its inverse.
#pragma once
#include <cmath>

#include "physics/HostDevice.h"
#include "physics/Real3.h"

namespace vrsph {

VRSPH_HD freal taitPressure(freal rho, freal rho0, freal B, freal gamma) {
  const freal x = rho / rho0;
  if (gamma == freal(7)) {
    const freal x2 = x * x;
    return B * (x2 * x2 * x2 * x - 1);  // the usual gamma, without pow
  }
  return B * (std::pow(x, gamma) - 1);
}

/// The pressure the momentum equation uses: the EOS plus the case's background pressure.
VRSPH_HD freal momentumPressure(freal rho, freal rho0, freal B, freal gamma, freal pBackground) {
  return taitPressure(rho, rho0, B, gamma) + pBackground;
}

VRSPH_HD freal taitDensity(freal p, freal rho0, freal B, freal gamma) {
  return rho0 * std::pow(1 + p / B, 1 / gamma);
}

}  // namespace vrsph
