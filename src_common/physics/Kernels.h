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
  VRSPH_HD static freal norm(int dim, freal h) {
    return dim == 2 ? freal(7.0 / (4.0 * kPi)) / (h * h) : freal(21.0 / (16.0 * kPi)) / (h * h * h);
  }
  VRSPH_HD static freal w(freal q, freal aD) {
    if (q >= 2) return 0;
    const freal t = 1 - freal(0.5) * q;
    const freal t2 = t * t;
    return aD * t2 * t2 * (2 * q + 1);
  }
  /// dW/dr / r = -5 aD / h^2 (1 - q/2)^3, with aDh2 = aD / h^2
  VRSPH_HD static freal gradFactor(freal q, freal aDh2) {
    if (q >= 2) return 0;
    const freal t = 1 - freal(0.5) * q;
    return freal(-5) * aDh2 * t * t * t;
  }
  VRSPH_HD static freal gradFactor(freal q, freal h, freal aD) { return gradFactor(q, aD / (h * h)); }
};

/// Cubic B-spline (Monaghan & Lattanzio).
template <>
struct Kernel<KernelType::Cubic> {
  static constexpr double kPi = 3.14159265358979323846;
  VRSPH_HD static freal norm(int dim, freal h) {
    return dim == 2 ? freal(10.0 / (7.0 * kPi)) / (h * h) : freal(1.0 / kPi) / (h * h * h);
  }
  VRSPH_HD static freal w(freal q, freal aD) {
    if (q >= 2) return 0;
    if (q < 1) return aD * (1 - freal(1.5) * q * q + freal(0.75) * q * q * q);
    const freal t = 2 - q;
    return aD * freal(0.25) * t * t * t;
  }
  VRSPH_HD static freal gradFactor(freal q, freal aDh2) {
    if (q >= 2) return 0;
    if (q < 1) return aDh2 * (freal(-3) + freal(2.25) * q);
    const freal t = 2 - q;
    return freal(-0.75) * aDh2 * t * t / q;
  }
  VRSPH_HD static freal gradFactor(freal q, freal h, freal aD) { return gradFactor(q, aD / (h * h)); }
};

}  // namespace vrsph
