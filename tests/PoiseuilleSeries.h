// Test helper: the start-up of plane Poiseuille flow from rest (Morris et al. 1997), the series
// solution both Poiseuille tests compare against.
#pragma once
#include <cmath>

namespace vrsph::test {

/// u_x at height z (walls at 0 and L) and time t, body force F, kinematic viscosity nu.
inline double poiseuilleSeries(double z, double t, double F, double nu, double L) {
  const double pi = 3.14159265358979323846;
  double u = F / (2 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(k * pi * z / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

}  // namespace vrsph::test
