// SPH smoothing kernels. q = r/h, support 2h. gradFactor F gives grad_a W_ab = F * r_ab,
// so a pair needs one scalar per kernel evaluation.
#pragma once
#include "physics/HostDevice.h"
#include "physics/PhysicsOptions.h"
#include "physics/Real3.h"

namespace vrsph {

template <KernelType K>
struct Kernel;

/// Wendland C2: W = aD (1 - q/2)^4 (2q + 1).
template <>
struct Kernel<KernelType::Wendland> {
  static constexpr double kPi = 3.14159265358979323846;
  VRSPH_HD static real norm(int dim, real h) {
    return dim == 2 ? real(7.0 / (4.0 * kPi)) / (h * h) : real(21.0 / (16.0 * kPi)) / (h * h * h);
  }
  VRSPH_HD static real w(real q, real aD) {
    if (q >= 2) return 0;
    const real t = 1 - real(0.5) * q;
    const real t2 = t * t;
    return aD * t2 * t2 * (2 * q + 1);
  }
  /// dW/dr / r = -5 aD / h^2 (1 - q/2)^3, with aDh2 = aD / h^2
  VRSPH_HD static real gradFactor(real q, real aDh2) {
    if (q >= 2) return 0;
    const real t = 1 - real(0.5) * q;
    return real(-5) * aDh2 * t * t * t;
  }
  VRSPH_HD static real gradFactor(real q, real h, real aD) { return gradFactor(q, aD / (h * h)); }
};

/// Cubic B-spline (Monaghan & Lattanzio).
template <>
struct Kernel<KernelType::Cubic> {
  static constexpr double kPi = 3.14159265358979323846;
  VRSPH_HD static real norm(int dim, real h) {
    return dim == 2 ? real(10.0 / (7.0 * kPi)) / (h * h) : real(1.0 / kPi) / (h * h * h);
  }
  VRSPH_HD static real w(real q, real aD) {
    if (q >= 2) return 0;
    if (q < 1) return aD * (1 - real(1.5) * q * q + real(0.75) * q * q * q);
    const real t = 2 - q;
    return aD * real(0.25) * t * t * t;
  }
  VRSPH_HD static real gradFactor(real q, real aDh2) {
    if (q >= 2) return 0;
    if (q < 1) return aDh2 * (real(-3) + real(2.25) * q);
    const real t = 2 - q;
    return real(-0.75) * aDh2 * t * t / q;
  }
  VRSPH_HD static real gradFactor(real q, real h, real aD) { return gradFactor(q, aD / (h * h)); }
};

}  // namespace vrsph
