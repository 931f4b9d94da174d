// SPH interpolation of the fluid at an arbitrary point (a ghost node of mDBC, the mirror of an
// open-boundary buffer particle): first-order corrected (Liu & Liu 2006) so that a linear field is
// reproduced at a truncated support, with Shepard's zeroth order where the correction matrix is
// ill-conditioned. Written once for both backends. The sums and the solve are real (double) in
// both precisions: a truncated support's matrix is near singular, which float would not resolve;
// the fields (freal) are widened as they enter the sums.
#pragma once
#include <cmath>
#include <cstdint>

#include "physics/GridView.h"
#include "physics/Kernels.h"
#include "physics/LaneSplit.h"
#include "physics/SimParams.h"

namespace vrsph {

/// Interpolated fluid state at a point: rho and velocity with their gradients.
struct PointSample {
  real shepard = 0;              // sum_j V_j W_j over the donors: about 1 inside the fluid, 0 away from it
  real wet = 0;                  // with samplePoint<K, true>: the same over every particle, donors or not
  int order = -1;                // 2 quadratic, 1 corrected, 0 Shepard, -1 no fluid within the support
  real value[4] = {0, 0, 0, 0};  // rho, vx, vy, vz at the point
  Real3 grad[4];                 // their gradients (zero for order 0)

  /// Linear extrapolation to the point + dx.
  VRSPH_HD real rhoAt(Real3 dx) const { return value[0] + dot(grad[0], dx); }
  VRSPH_HD Real3 velAt(Real3 dx) const {
    return make3(value[1] + dot(grad[1], dx), value[2] + dot(grad[2], dx), value[3] + dot(grad[3], dx));
  }
  VRSPH_HD Real3 vel() const { return make3(value[1], value[2], value[3]); }
};

namespace detail {
/// What an elimination found: det(A), and its smallest |pivot| over the largest (a cheap inverse
/// condition estimate, dimensionless for a scaled basis); both 0 for a singular matrix.
struct Elimination {
  real det = 0, pivotRatio = 0;
};

/// Solves A X = B in place (N x N, 4 right-hand sides in B's columns) by Gaussian elimination with
/// partial pivoting.
template <int N>
VRSPH_HD Elimination solveN(real A[N][N], real B[N][4]) {
  real det = 1, pmin = 0, pmax = 0;
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
    if (A[piv][c] == 0) return {};
    if (piv != c) {
      det = -det;
      for (int k = 0; k < N; ++k) {
        const real t = A[c][k];
        A[c][k] = A[piv][k], A[piv][k] = t;
      }
      for (int k = 0; k < 4; ++k) {
        const real t = B[c][k];
        B[c][k] = B[piv][k], B[piv][k] = t;
      }
    }
    det *= A[c][c];
    const real a = fabs(A[c][c]);
    pmin = c == 0 ? a : fmin(pmin, a);
    pmax = fmax(pmax, a);
    const real inv = 1 / A[c][c];
    for (int r = c + 1; r < N; ++r) {
      const real f = A[r][c] * inv;
      for (int k = c; k < N; ++k) A[r][k] -= f * A[c][k];
      for (int k = 0; k < 4; ++k) B[r][k] -= f * B[c][k];
    }
  }
  for (int c = N - 1; c >= 0; --c)
    for (int k = 0; k < 4; ++k) {
      real s = B[c][k];
      for (int j = c + 1; j < N; ++j) s -= A[c][j] * B[j][k];
      B[c][k] = s / A[c][c];
    }
  return {det, pmin / pmax};
}

/// The 4x4 system of the first-order correction; returns det(A).
VRSPH_HD real solve4(real A[4][4], real B[4][4]) {
  return solveN<4>(A, B).det;
}
}  // namespace detail

/// |det| of the correction matrix below which the first-order form is not trusted (it is 1 for a
/// full support on a lattice; DualSPHysics uses the same order of magnitude for mDBC).
constexpr real kCorrectionDetMin = real(1e-3);

/// The first-order corrected interpolation's sums: A (4 x 4) in v[0..16), B in v[16..32), the
/// wet sum in v[32].
using CorrectedSums = LaneSums<33>;

/// Adds neighbour j (offset rxj = x - x_j, r2 = |rxj|^2) to the corrected interpolation's sums.
template <KernelType K, bool kWet>
VRSPH_HD void addCorrectedTerm(const freal* rho, const Freal3* vel, const SimParams& p,
                               const std::uint8_t* zone, int donorBelow, int j, Freal3 rxj, freal r2,
                               CorrectedSums& s) {
  // Rows: the Taylor expansion f_j = f + grad f . (x_j - x) weighted by V W and by V grad W.
  const bool donor = !(zone && zone[j] >= donorBelow);
  if (!kWet && !donor) return;
  const real q = std::sqrt(r2) / p.h;
  const real V = p.massFluid / rho[j];
  const real w = Kernel<K>::w(q, p.kernelNorm) * V;
  if constexpr (kWet) {
    s.v[32] += w;
    if (!donor) return;
  }
  const real fac = Kernel<K>::gradFactor(q, p.h, p.kernelNorm) * V;
  const real wv[4] = {w, fac * rxj.x, fac * rxj.y, fac * rxj.z};  // V W and V grad_x W
  const real d[3] = {-rxj.x, -rxj.y, -rxj.z};                     // x_j - x
  const real f[4] = {rho[j], vel[j].x, vel[j].y, vel[j].z};
  real* A = s.v;
  real* B = s.v + 16;
  for (int r = 0; r < 4; ++r) {
    A[4 * r] += wv[r];
    for (int k = 0; k < 3; ++k) A[4 * r + k + 1] += wv[r] * d[k];
    for (int k = 0; k < 4; ++k) B[4 * r + k] += wv[r] * f[k];
  }
}

/// Adds the sums of samplePoint over the neighbours of x to s, split as addFluidParticleSums
/// (physics/ParticleInteraction.h): all into s[0] with kLanes = 1 (in forEachNeighbour's order),
/// lane's share into s[0] with kLanes > 1, every lane's share into s[lane] with kDealt.
template <KernelType K, bool kWet = false, int kLanes = 1, bool kDealt = false>
VRSPH_HD void addCorrectedSums(const GridView& g, const freal* rho, const Freal3* vel, const SimParams& p,
                               Real3 x, const std::uint8_t* zone, int donorBelow, int lane,
                               CorrectedSums* s) {
  forEachNeighbour<kLanes, kDealt>(
      g, x,
      [&](int j, Freal3 rxj, freal r2, auto... l) {
        addCorrectedTerm<K, kWet>(rho, vel, p, zone, donorBelow, j, rxj, r2, s[laneOf(l...)]);
      },
      lane);
}

/// The corrected sample from the sums of every neighbour.
VRSPH_HD PointSample correctedSample(const CorrectedSums& sums, const SimParams& p) {
  const real* A = sums.v;
  const real* B = sums.v + 16;
  PointSample s;
  s.shepard = A[0];
  s.wet = sums.v[32];
  if (!(A[0] > real(1e-6))) return s;
  const real shep[4] = {B[0] / A[0], B[1] / A[0], B[2] / A[0], B[3] / A[0]};
  // The solve pivots by a row index known only at run time, which puts its operands in local
  // memory on the GPU: it works on copies, so that the sums above (32 per neighbour) stay in
  // registers.
  real M[4][4], X[4][4];
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) M[r][k] = A[4 * r + k], X[r][k] = B[4 * r + k];
  if (p.dim == 2) {  // the flat axis (y) carries nothing: identity row and column
    for (int k = 0; k < 4; ++k) M[2][k] = M[k][2] = 0, X[2][k] = 0;
    M[2][2] = 1;
  }
  const real det = detail::solve4(M, X);
  if (fabs(det) >= kCorrectionDetMin) {
    s.order = 1;
    for (int k = 0; k < 4; ++k) {
      s.value[k] = X[0][k];
      s.grad[k] = make3(X[1][k], X[2][k], X[3][k]);
    }
  } else {
    s.order = 0;
    for (int k = 0; k < 4; ++k) s.value[k] = shep[k];
  }
  return s;
}

/// Samples the particles of grid g (fields f, mass massFluid) at point x. With zone set, only the
/// particles whose zone is below donorBelow take part (by default 0: fluid, no buffer particle).
/// With kWet, the sample's wet sum counts the non-donors too (an interface point's fluid
/// indicator); without, a non-donor costs nothing beyond its distance.
template <KernelType K, bool kWet = false>
VRSPH_HD PointSample samplePoint(const GridView& g, const freal* rho, const Freal3* vel, const SimParams& p,
                                 Real3 x, const std::uint8_t* zone, int donorBelow = 1) {
  CorrectedSums s;
  addCorrectedSums<K, kWet>(g, rho, vel, p, x, zone, donorBelow, 0, &s);
  return correctedSample(s, p);
}

/// Smallest pivot over the largest below which the quadratic fit is not trusted: a full support
/// keeps it, a support cut short at a free surface hands over to the first-order form before the
/// fit degrades (test_point_interpolation, FallsBackToFirstOrderWhereTheFitIsIllPosed).
constexpr real kQuadraticPivotMin = real(1e-3);

/// Second-order moving least squares: the value and gradient of the quadratic that fits the donors
/// best in the kernel-weighted sense, exact for quadratic fields. The first-order form above is
/// exact for linear ones but keeps the kernel's second moment: it smooths a mode of wavenumber k by
/// about (1/2) sigma^2 k^2 (sigma^2 = 0.278 h^2 per axis for the 2D Wendland kernel), which a
/// buffer refilled every step passes to the fluid beside it (docs/results/vres.md, Taylor-Green).
/// The basis is scaled by h so that the pivot test is dimensionless; where it fails, the
/// first-order form decides. Costs about twice its per-neighbour sums in 3D.
template <KernelType K>
VRSPH_HD PointSample samplePointQuadratic(const GridView& g, const freal* rho, const Freal3* vel,
                                          const SimParams& p, Real3 x, const std::uint8_t* zone) {
  constexpr int N = 10;  // 1, x, y, z, xx, yy, zz, xy, xz, yz (in units of h)
  real A[N][N], B[N][4];
  for (int r = 0; r < N; ++r) {
    for (int k = 0; k < N; ++k) A[r][k] = 0;
    for (int k = 0; k < 4; ++k) B[r][k] = 0;
  }
  const real invH = 1 / p.h;
  real w0 = 0;
  forEachNeighbour(g, x, [&](int j, Freal3 rxj, freal r2) {
    if (zone && zone[j] != 0) return;
    const real w = Kernel<K>::w(std::sqrt(r2) * invH, p.kernelNorm) * (p.massFluid / rho[j]);
    w0 += w;
    const real dx = -rxj.x * invH, dy = -rxj.y * invH, dz = -rxj.z * invH;  // (x_j - x) / h
    const real b[N] = {1, dx, dy, dz, dx * dx, dy * dy, dz * dz, dx * dy, dx * dz, dy * dz};
    const real f[4] = {rho[j], vel[j].x, vel[j].y, vel[j].z};
    for (int r = 0; r < N; ++r) {
      const real wb = w * b[r];
      for (int k = r; k < N; ++k) A[r][k] += wb * b[k];
      for (int k = 0; k < 4; ++k) B[r][k] += wb * f[k];
    }
  });
  if (!(w0 > real(1e-6)))
    return samplePoint<K>(g, rho, vel, p, x, zone);  // no donor: the first-order form reports it
  for (int r = 0; r < N; ++r)
    for (int k = 0; k < r; ++k) A[r][k] = A[k][r];
  if (p.dim == 2) {  // the flat axis (y) carries nothing: identity rows and columns for y, yy, xy, yz
    for (const int q : {2, 5, 7, 9}) {
      for (int k = 0; k < N; ++k) A[q][k] = A[k][q] = 0;
      for (int k = 0; k < 4; ++k) B[q][k] = 0;
      A[q][q] = 1;
    }
  }
  if (detail::solveN<N>(A, B).pivotRatio < kQuadraticPivotMin) return samplePoint<K>(g, rho, vel, p, x, zone);
  PointSample s;
  s.shepard = w0;
  s.order = 2;
  for (int k = 0; k < 4; ++k) {
    s.value[k] = B[0][k];
    s.grad[k] = make3(B[1][k] * invH, B[2][k] * invH, B[3][k] * invH);
  }
  return s;
}

/// Shepard's sums: w0 in v[0], the weighted rho, vx, vy, vz in v[1..5).
using ShepardSums = LaneSums<5>;

/// Adds neighbour j (r2 = |x - x_j|^2) to Shepard's sums.
template <KernelType K>
VRSPH_HD void addShepardTerm(const freal* rho, const Freal3* vel, const SimParams& p,
                             const std::uint8_t* zone, int j, freal r2, ShepardSums& s) {
  if (zone && zone[j] != 0) return;
  const real w = Kernel<K>::w(std::sqrt(r2) / p.h, p.kernelNorm) * (p.massFluid / rho[j]);
  real* f = s.v;
  f[0] += w;
  f[1] += w * rho[j], f[2] += w * vel[j].x, f[3] += w * vel[j].y, f[4] += w * vel[j].z;
}

/// Adds the sums of sampleShepard over the neighbours of x to s, split as addCorrectedSums.
template <KernelType K, int kLanes = 1, bool kDealt = false>
VRSPH_HD void addShepardSums(const GridView& g, const freal* rho, const Freal3* vel, const SimParams& p,
                             Real3 x, const std::uint8_t* zone, int lane, ShepardSums* s) {
  forEachNeighbour<kLanes, kDealt>(
      g, x,
      [&](int j, Freal3, freal r2, auto... l) {
        addShepardTerm<K>(rho, vel, p, zone, j, r2, s[laneOf(l...)]);
      },
      lane);
}

/// Shepard's sample from the sums of every neighbour.
VRSPH_HD PointSample shepardSample(const ShepardSums& sums) {
  const real w0 = sums.v[0];
  PointSample s;
  s.shepard = w0;
  if (!(w0 > real(1e-6))) return s;
  s.order = 0;
  for (int k = 0; k < 4; ++k) s.value[k] = sums.v[k + 1] / w0;
  return s;
}

/// Shepard's zeroth order alone (order 0, no gradients), donors as samplePoint's default: one
/// kernel value and five sums per neighbour instead of a kernel value, its gradient and 32 sums.
template <KernelType K>
VRSPH_HD PointSample sampleShepard(const GridView& g, const freal* rho, const Freal3* vel, const SimParams& p,
                                   Real3 x, const std::uint8_t* zone) {
  ShepardSums s;
  addShepardSums<K>(g, rho, vel, p, x, zone, 0, &s);
  return shepardSample(s);
}

}  // namespace vrsph
