// samplePoint (physics/PointInterpolation.h) on a block of lattice particles carrying linear
// density and velocity fields: the first-order correction reproduces value and gradient to
// rounding inside the block, off the lattice and where the support is truncated near the block's
// edge; it falls back to Shepard with too few donors, finds nothing beyond the support, and its
// Shepard sum (the buffer-removal criterion of variable resolution) falls from 1 to below 0.05
// across the edge; the wetted share of variable resolution's interface points, summed across a
// layer of fluid, is the layer's depth. 2D (x-z) and 3D, Wendland and cubic kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "FieldPrecision.h"
#include "core/GridGeometry.h"
#include "cpu/CellSort.h"
#include "physics/Kernels.h"
#include "physics/PointInterpolation.h"
#include "physics/VresZone.h"

namespace vrsph {
namespace {

/// rho, vx, vy, vz = c[k] + grad[k] . x
struct LinearField {
  real c[4];
  Real3 grad[4];
  real at(int k, Real3 x) const { return c[k] + dot(grad[k], x); }
};

LinearField linearField(int dim, bool constantRho = false) {
  LinearField f{{1000, 0.5, -0.2, 0.3},
                {make3(40, 15, -25), make3(2, -1, -1.5), make3(-0.7, 0.4, 1.1), make3(0.9, -1.3, 0.6)}};
  if (constantRho) f.grad[0] = Real3{};
  if (dim == 2)
    for (auto& g : f.grad) g.y = 0;  // y is flat: no gradient along it can be seen
  return f;
}

/// A block of n[0] x n[1] x n[2] particles at (i + 1/2) dp, so the block is [0, n dp] on each axis
/// (2D: n[1] = 1 and y = 0), in a domain 3h wider on each side; the grid is built as the solver's.
struct Block {
  SimParams p;
  GridView g;
  CellSort sort;
  LinearField f;
  std::vector<Real3> pos;
  std::vector<freal> rho;  // the fields in their precision; the sample's sums are real
  std::vector<Freal3> vel;
  Real3 size;  // the block's extent

  template <KernelType K>
  void build(int dim, const int (&n)[3], real dp, real hOverDp, const LinearField& field) {
    f = field;
    p.dim = dim;
    p.dp = dp;
    p.h = hOverDp * dp;
    p.support = 2 * p.h;
    p.kernelNorm = Kernel<K>::norm(dim, p.h);
    p.rho0 = 1000;
    p.massFluid = p.rho0 * (dim == 2 ? dp * dp : dp * dp * dp);
    size = make3(n[0] * dp, dim == 2 ? 0 : n[1] * dp, n[2] * dp);
    for (int a = 0; a < 3; ++a) {
      const bool flat = dim == 2 && a == 1;
      setComponent(p.domainMin, a, flat ? 0 : -3 * p.h);
      setComponent(p.domainMax, a, flat ? 0 : component(size, a) + 3 * p.h);
    }
    p = withReciprocals(p);
    for (int k = 0; k < (dim == 2 ? 1 : n[1]); ++k)
      for (int j = 0; j < n[2]; ++j)
        for (int i = 0; i < n[0]; ++i)
          pos.push_back(
              make3((i + real(0.5)) * dp, dim == 2 ? 0 : (k + real(0.5)) * dp, (j + real(0.5)) * dp));
    g = makeGridGeometry(p);
    sort.build(g, pos.data(), static_cast<int>(pos.size()));
    std::vector<Real3> scratch;
    sort.apply(pos, scratch);
    g.cellStart = sort.cellStart().data();
    g.pos = pos.data();
    for (const Real3& x : pos) {
      rho.push_back(f.at(0, x));
      vel.push_back(makeF3(f.at(1, x), f.at(2, x), f.at(3, x)));
    }
  }

  /// Largest |f_k| over the block: the scale the tolerances are relative to.
  real scale(int k) const {
    return std::fabs(f.c[k]) + std::fabs(f.grad[k].x) * size.x + std::fabs(f.grad[k].y) * size.y +
           std::fabs(f.grad[k].z) * size.z;
  }
};

template <KernelType K>
PointSample sampleAt(const Block& b, Real3 x, const std::uint8_t* zone = nullptr) {
  return samplePoint<K>(b.g, b.rho.data(), b.vel.data(), b.p, x, zone);
}

/// Rounding of a 4x4 elimination over a few hundred O(1) terms is ~1e-14 of the field's scale;
/// 1e-9 leaves room for the conditioning near the edge and still fails any truncation error
/// (the Shepard value is off by ~1e-3 of the scale there).
/// The donors' fields are freal, and so are their offsets and kernel values (the sums and the
/// solve are real): W's relative rounding grows as 4 dq / (2 - q) toward the support's edge, where
/// the one-layer samples below sit. 256 ulps of freal on top of every tolerance (negligible in the
/// double build).
constexpr double kFieldTol = 256 * test::kFieldEps;
constexpr real kRelTol = 1e-9 + kFieldTol;

/// Asserts order 1 and the linear field's value and gradient at x; returns the largest error
/// relative to the field's scale (value) and scale / h (gradient).
template <KernelType K>
real expectExact(const Block& b, Real3 x) {
  const PointSample s = sampleAt<K>(b, x);
  EXPECT_EQ(s.order, 1) << "at " << x.x << " " << x.y << " " << x.z << " shepard " << s.shepard;
  real worst = 0;
  for (int k = 0; k < 4; ++k) {
    const real S = b.scale(k);
    const real ev = std::fabs(s.value[k] - b.f.at(k, x)) / S;
    const Real3 dg = s.grad[k] - b.f.grad[k];
    const real eg = std::fmax(std::fabs(dg.x), std::fmax(std::fabs(dg.y), std::fabs(dg.z))) * b.p.h / S;
    EXPECT_LE(ev, kRelTol) << "field " << k << " value at " << x.x << " " << x.y << " " << x.z;
    EXPECT_LE(eg, kRelTol) << "field " << k << " gradient at " << x.x << " " << x.y << " " << x.z;
    worst = std::fmax(worst, std::fmax(ev, eg));
  }
  return worst;
}

Real3 centre(const Block& b) {
  return 0.5 * b.size;
}

// ---- exact linear fields ---------------------------------------------------------------------

template <KernelType K>
void interiorAndOffLattice(int dim, real hOverDp) {
  SCOPED_TRACE(::testing::Message() << "dim " << dim << " h/dp " << hOverDp);
  Block b;
  const int n[3] = {dim == 2 ? 30 : 14, dim == 2 ? 1 : 13, dim == 2 ? 24 : 12};
  b.build<K>(dim, n, 0.05, hOverDp, linearField(dim));
  const real dp = b.p.dp, h = b.p.h;
  // On the lattice, at the particles themselves (r = 0 included), away from the edge.
  int tested = 0;
  for (const Real3& x : b.pos) {
    bool interior = true;
    for (int a = 0; a < 3; ++a) {
      if (dim == 2 && a == 1) continue;
      const real v = component(x, a);
      interior = interior && v > 2 * h && v < component(b.size, a) - 2 * h;
    }
    if (!interior || (++tested % 3) != 0) continue;
    expectExact<K>(b, x);
  }
  EXPECT_GT(tested, 20);
  // Off the lattice.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<real> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    Real3 x;
    for (int a = 0; a < 3; ++a)
      if (!(dim == 2 && a == 1)) setComponent(x, a, 2 * h + u(rng) * (component(b.size, a) - 4 * h));
    expectExact<K>(b, x);
  }
  // Half a cell off in every direction from a particle.
  expectExact<K>(b, centre(b) + make3(0.5 * dp, dim == 2 ? 0 : 0.5 * dp, 0.5 * dp));
}

TEST(SamplePointLinear, Interior2dWendland) {
  interiorAndOffLattice<KernelType::Wendland>(2, 1.7);
  interiorAndOffLattice<KernelType::Wendland>(2, 1.2);
}
TEST(SamplePointLinear, Interior3dWendland) {
  interiorAndOffLattice<KernelType::Wendland>(3, 1.5);
  interiorAndOffLattice<KernelType::Wendland>(3, 2.0);
}
TEST(SamplePointLinear, InteriorCubic) {
  interiorAndOffLattice<KernelType::Cubic>(2, 1.7);
  interiorAndOffLattice<KernelType::Cubic>(3, 1.5);
}

/// How far beyond the block's edge (in h; negative: inside) the first-order form is still used on
/// a face, along an edge (2D: at a corner) and at a 3D corner. Beyond these samplePoint falls back
/// to Shepard although the correction matrix is still well-conditioned (see CornerFallback below).
struct Reach {
  real face, edge, corner;
};

/// Points from h inside the block's edge outward to reach, on a face, along an edge and at a
/// corner, where the support is truncated, in steps of h / 10; and off-lattice points near a face.
template <KernelType K>
void nearFreeSurface(int dim, real hOverDp, Reach reach) {
  SCOPED_TRACE(::testing::Message() << "dim " << dim << " h/dp " << hOverDp);
  Block b;
  const int n[3] = {dim == 2 ? 30 : 14, dim == 2 ? 1 : 13, dim == 2 ? 24 : 12};
  b.build<K>(dim, n, 0.05, hOverDp, linearField(dim));
  const real h = b.p.h;
  const Real3 c = centre(b);
  for (int i = -10; i <= 10; ++i) {
    const real s = i * real(0.1) * h;  // distance beyond the edge
    if (s <= reach.face * h + 1e-12) {
      expectExact<K>(b, make3(b.size.x + s, c.y, c.z));  // the x hi face
      expectExact<K>(b, make3(c.x, c.y, -s));            // the z lo face (a bed)
      expectExact<K>(b, make3(b.size.x + s - real(0.37) * h, c.y + (dim == 3 ? real(0.29) * h : 0),
                              c.z + real(0.21) * h));  // off the lattice
    }
    if (s <= reach.edge * h + 1e-12) expectExact<K>(b, make3(b.size.x + s, c.y, b.size.z + s));
    if (dim == 3 && s <= reach.corner * h + 1e-12) expectExact<K>(b, make3(-s, -s, -s));
  }
}

TEST(SamplePointLinear, NearFreeSurface2d) {
  nearFreeSurface<KernelType::Wendland>(2, 1.7, {0.4, 0.0, 0});
  nearFreeSurface<KernelType::Cubic>(2, 1.7, {0.4, 0.0, 0});
  nearFreeSurface<KernelType::Wendland>(2, 1.2, {0.3, -0.1, 0});
}
TEST(SamplePointLinear, NearFreeSurface3d) {
  nearFreeSurface<KernelType::Wendland>(3, 1.5, {0.2, -0.1, -0.3});
  nearFreeSurface<KernelType::Cubic>(3, 1.5, {0.2, -0.1, -0.3});
  nearFreeSurface<KernelType::Wendland>(3, 2.0, {0.2, -0.1, -0.3});
}

// ---- fallbacks -------------------------------------------------------------------------------

/// Shepard's average of the fields over the support of x, by brute force.
template <KernelType K>
void shepardByHand(const Block& b, Real3 x, real out[4], real* sum) {
  real w = 0, fw[4] = {0, 0, 0, 0};
  for (std::size_t j = 0; j < b.pos.size(); ++j) {
    const real q = norm(x - b.pos[j]) / b.p.h;
    const real wj = Kernel<K>::w(q, b.p.kernelNorm) * b.p.massFluid / b.rho[j];
    w += wj;
    const real f[4] = {b.rho[j], b.vel[j].x, b.vel[j].y, b.vel[j].z};
    for (int k = 0; k < 4; ++k) fw[k] += wj * f[k];
  }
  *sum = w;
  for (int k = 0; k < 4; ++k) out[k] = w > 0 ? fw[k] / w : 0;
}

template <KernelType K>
void fallbacks(int dim, real hOverDp) {
  SCOPED_TRACE(::testing::Message() << "dim " << dim << " h/dp " << hOverDp);
  Block b;
  const int n[3] = {dim == 2 ? 20 : 10, dim == 2 ? 1 : 10, dim == 2 ? 16 : 10};
  b.build<K>(dim, n, 0.05, hOverDp, linearField(dim));
  const real h = b.p.h, dp = b.p.dp;
  const Real3 c = centre(b);
  // 1.5h beyond the x hi edge only the outermost layer (at dp/2 inside the edge) is within 2h:
  // every donor has the same x, the correction matrix is singular, and Shepard's average is used.
  const Real3 x = make3(b.size.x + real(1.5) * h, c.y, c.z);
  ASSERT_LT(real(1.5) * h + real(0.5) * dp, 2 * h) << "the outer layer must be in reach";
  ASSERT_GE(real(1.5) * h + real(1.5) * dp, 2 * h) << "the second layer must be out of reach";
  const PointSample s = sampleAt<K>(b, x);
  EXPECT_EQ(s.order, 0);
  real want[4], sum = 0;
  shepardByHand<K>(b, x, want, &sum);
  EXPECT_GT(sum, 0);
  EXPECT_NEAR(s.shepard, sum, (1e-12 + kFieldTol) * sum);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(s.value[k], want[k], (1e-12 + kFieldTol) * b.scale(k)) << "field " << k;
    EXPECT_EQ(s.grad[k].x, 0);
    EXPECT_EQ(s.grad[k].z, 0);
  }
  // Beyond the support of every particle: nothing.
  const PointSample none = sampleAt<K>(b, make3(b.size.x + 2 * h + dp, c.y, c.z));
  EXPECT_EQ(none.order, -1);
  EXPECT_EQ(none.shepard, 0);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(none.value[k], 0);
  // The zone filter: with every particle marked as non-fluid there are no donors either.
  const std::vector<std::uint8_t> allBuffer(b.pos.size(), 1);
  EXPECT_EQ(sampleAt<K>(b, c, allBuffer.data()).order, -1);
}

TEST(SamplePointFallback, ShepardWithOneLayerNoneBeyondTheSupport) {
  fallbacks<KernelType::Wendland>(2, 1.7);
  fallbacks<KernelType::Wendland>(3, 1.5);
  fallbacks<KernelType::Cubic>(2, 1.7);
  fallbacks<KernelType::Cubic>(3, 1.5);
}

/// The first-order system of samplePoint assembled by brute force over all particles and solved
/// whatever its determinant: value and gradient of each field, and det.
template <KernelType K>
real correctedByHand(const Block& b, Real3 x, real value[4], Real3 grad[4]) {
  real A[4][4] = {}, B[4][4] = {};
  for (std::size_t j = 0; j < b.pos.size(); ++j) {
    const Real3 r = x - b.pos[j];
    const real q = norm(r) / b.p.h;
    const real V = b.p.massFluid / b.rho[j];
    const real w = Kernel<K>::w(q, b.p.kernelNorm) * V,
               fac = Kernel<K>::gradFactor(q, b.p.h, b.p.kernelNorm) * V;
    const real wv[4] = {w, fac * r.x, fac * r.y, fac * r.z}, d[3] = {-r.x, -r.y, -r.z};
    const real f[4] = {b.rho[j], b.vel[j].x, b.vel[j].y, b.vel[j].z};
    for (int i = 0; i < 4; ++i) {
      A[i][0] += wv[i];
      for (int k = 0; k < 3; ++k) A[i][k + 1] += wv[i] * d[k];
      for (int k = 0; k < 4; ++k) B[i][k] += wv[i] * f[k];
    }
  }
  if (b.p.dim == 2) {
    for (int k = 0; k < 4; ++k) A[2][k] = A[k][2] = 0, B[2][k] = 0;
    A[2][2] = 1;
  }
  const real det = detail::solve4(A, B);
  for (int k = 0; k < 4; ++k) value[k] = B[0][k], grad[k] = make3(B[1][k], B[2][k], B[3][k]);
  return det;
}

/// samplePoint trusts the correction where |det A| >= kCorrectionDetMin = 1e-3, an absolute limit;
/// det A falls about as shepard^(dim + 1) toward an edge (A is near shepard times the identity),
/// so it falls back to Shepard at shepard ~0.16 (2D face) to ~0.27 (3D corner: 0.2h inside the
/// fluid), where the same system, solved anyway, is still exact to rounding. This pins down that
/// behaviour (a scale-free limit would change it, and the results of mDBC and open boundaries).
TEST(SamplePointFallback, AbsoluteDeterminantLimitNearConvexCorners) {
  struct Where {
    int dim;
    real hOverDp;
    Real3 offset;  // from the block's far corner (x hi, y lo, z hi), in h
    real shepardMin, shepardMax;
  };
  const Where cases[] = {
      {2, 1.7, make3(0.5, 0, -5), 0.15, 0.17},       // 0.5h beyond the x hi face
      {2, 1.7, make3(0.1, 0, 0.1), 0.17, 0.18},      // 0.1h beyond the x hi, z hi corner
      {3, 1.5, make3(0.3, 3, -3), 0.26, 0.27},       // 0.3h beyond the x hi face
      {3, 1.5, make3(-0.2, 0.2, -0.2), 0.27, 0.29},  // 0.2h inside the x hi, y lo, z hi corner
  };
  for (const Where& w : cases) {
    SCOPED_TRACE(::testing::Message()
                 << "dim " << w.dim << " offset " << w.offset.x << " " << w.offset.y << " " << w.offset.z);
    Block b;
    const int n[3] = {w.dim == 2 ? 30 : 14, w.dim == 2 ? 1 : 13, w.dim == 2 ? 24 : 12};
    b.build<KernelType::Wendland>(w.dim, n, 0.05, w.hOverDp, linearField(w.dim));
    const Real3 x =
        make3(b.size.x, 0, b.size.z) + b.p.h * make3(w.offset.x, w.dim == 2 ? 0 : w.offset.y, w.offset.z);
    const PointSample s = sampleAt<KernelType::Wendland>(b, x);
    EXPECT_EQ(s.order, 0);
    EXPECT_GT(s.shepard, w.shepardMin);
    EXPECT_LT(s.shepard, w.shepardMax);
    real value[4];
    Real3 grad[4];
    const real det = correctedByHand<KernelType::Wendland>(b, x, value, grad);
    EXPECT_LT(std::fabs(det), kCorrectionDetMin);
    EXPECT_GT(std::fabs(det), 1e-2 * kCorrectionDetMin);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(value[k], b.f.at(k, x), kRelTol * b.scale(k)) << "field " << k;
      EXPECT_NEAR(norm(grad[k] - b.f.grad[k]) * b.p.h, 0, kRelTol * b.scale(k)) << "field " << k;
      // ... while Shepard's value is off by about |grad f| h / 2.
      EXPECT_GT(std::fabs(s.value[k] - b.f.at(k, x)), 1e-6 * b.scale(k)) << "field " << k;
    }
  }
}

// The zone filter drops the marked particles: the same sample as a block without them.
TEST(SamplePointZone, MarkedParticlesTakeNoPart) {
  Block full, half;
  const int n[3] = {24, 1, 16}, nHalf[3] = {12, 1, 16};
  full.build<KernelType::Wendland>(2, n, 0.05, 1.7, linearField(2));
  half.build<KernelType::Wendland>(2, nHalf, 0.05, 1.7, linearField(2));
  std::vector<std::uint8_t> zone(full.pos.size());
  for (std::size_t j = 0; j < zone.size(); ++j) zone[j] = full.pos[j].x > half.size.x ? 2 : 0;
  for (real x : {0.2, 0.5, 0.6, 0.65}) {
    const Real3 at = make3(x, 0, 0.4);
    const PointSample a = sampleAt<KernelType::Wendland>(full, at, zone.data());
    const PointSample e = sampleAt<KernelType::Wendland>(half, at);
    EXPECT_EQ(a.order, e.order) << x;
    EXPECT_NEAR(a.shepard, e.shepard, 1e-12 + kFieldTol) << x;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a.value[k], e.value[k], (1e-12 + kFieldTol) * full.scale(k)) << x;
  }
}

// ---- the lanes of the VRes sampling ----------------------------------------------------------

// Eight lanes, each summing a share of the neighbours, added in a tree (VresLaneSampler, what a
// GPU group of eight threads computes): the one-thread sample to rounding, so a linear field is
// still exact; at a free surface (the block's corner and edge) too, and Shepard's order likewise.
TEST(SamplePointLanes, EightLanesGiveTheOneThreadSampleToRounding) {
  for (int dim : {2, 3}) {
    SCOPED_TRACE(::testing::Message() << "dim " << dim);
    Block b;
    const int n[3] = {dim == 2 ? 30 : 14, dim == 2 ? 1 : 13, dim == 2 ? 24 : 12};
    b.build<KernelType::Wendland>(dim, n, 0.05, 1.5, linearField(dim));
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<real> u(-0.1, 1.1);  // inside, near and beyond the edges
    int order1 = 0;
    for (int k = 0; k < 300; ++k) {
      Real3 x;
      for (int a = 0; a < 3; ++a)
        if (!(dim == 2 && a == 1)) setComponent(x, a, u(rng) * component(b.size, a));
      const PointSample one = sampleAt<KernelType::Wendland>(b, x);
      const PointSample lanes = vresSampleOfOrder<KernelType::Wendland, 1, kInteractionLanes>(
          x, b.g, b.rho.data(), b.vel.data(), b.p, nullptr);
      ASSERT_EQ(lanes.order, one.order) << k;
      EXPECT_NEAR(lanes.shepard, one.shepard, 1e-13);
      order1 += one.order == 1;
      for (int f = 0; f < 4; ++f) {
        EXPECT_NEAR(lanes.value[f], one.value[f], 1e-11 * b.scale(f)) << k << " field " << f;
        EXPECT_NEAR(lanes.grad[f].x, one.grad[f].x, 1e-10 * b.scale(f) / b.p.h) << k << " field " << f;
      }
      const PointSample shep1 =
          sampleShepard<KernelType::Wendland>(b.g, b.rho.data(), b.vel.data(), b.p, x, nullptr);
      const PointSample shep8 = vresSampleOfOrder<KernelType::Wendland, 0, kInteractionLanes>(
          x, b.g, b.rho.data(), b.vel.data(), b.p, nullptr);
      ASSERT_EQ(shep8.order, shep1.order) << k;
      for (int f = 0; f < 4; ++f) EXPECT_NEAR(shep8.value[f], shep1.value[f], 1e-12 * b.scale(f)) << k;
      // One lane (a large subdomain, lanesFor) is the one-thread sample to the bit.
      const PointSample single =
          vresSampleOfOrder<KernelType::Wendland, 1, 1>(x, b.g, b.rho.data(), b.vel.data(), b.p, nullptr);
      const PointSample shepSingle =
          vresSampleOfOrder<KernelType::Wendland, 0, 1>(x, b.g, b.rho.data(), b.vel.data(), b.p, nullptr);
      for (int f = 0; f < 4; ++f) {
        EXPECT_EQ(single.value[f], one.value[f]) << k << " field " << f;
        EXPECT_EQ(shepSingle.value[f], shep1.value[f]) << k << " field " << f;
      }
    }
    EXPECT_GT(order1, 100);  // most points see enough of the block for the corrected form
    // The laned corrected sample is exact for the linear field inside, as the one-thread one.
    const Real3 c = centre(b) + make3(0.3 * b.p.dp, 0, -0.2 * b.p.dp);
    const PointSample s = vresSampleOfOrder<KernelType::Wendland, 1, kInteractionLanes>(
        c, b.g, b.rho.data(), b.vel.data(), b.p, nullptr);
    for (int f = 0; f < 4; ++f) EXPECT_NEAR(s.value[f], b.f.at(f, c), kRelTol * b.scale(f));
  }
}

// The host's tree is the xor butterfly's: lane 0 ends with ((s0 + s4) + (s2 + s6)) + ((s1 + s5) + (s3 + s7)).
TEST(SamplePointLanes, CombineLanesAddsInTheShuffleTree) {
  LaneSums<1> s[8];
  const real v[8] = {1e16, 1, -1e16, 3, 0.5, 7, 2, -0.25};
  for (int l = 0; l < 8; ++l) s[l].v[0] = v[l];
  combineLanes<8>(s);
  const real want = ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
  EXPECT_EQ(s[0].v[0], want);
}

// ---- the Shepard sum across the edge ---------------------------------------------------------

/// Along the outward normal of the x hi face from the block's centre: the sum is about 1 inside
/// (to the lattice's quadrature error), never grows outward beyond the edge, is about 1/2 at the
/// edge and below 0.05 from `below` h beyond it; returns where it first drops below 0.05.
template <KernelType K>
real shepardAcrossTheEdge(int dim, real hOverDp, real below) {
  SCOPED_TRACE(::testing::Message() << "dim " << dim << " h/dp " << hOverDp);
  Block b;
  const int n[3] = {dim == 2 ? 20 : 12, dim == 2 ? 1 : 12, dim == 2 ? 20 : 12};
  b.build<K>(dim, n, 0.05, hOverDp, linearField(dim, true));
  const real h = b.p.h;
  const Real3 c = centre(b);
  real last = 2, first = -1;
  for (int i = -150; i <= 110; ++i) {  // s from 3h inside to 2.2h beyond, in steps of h / 50
    const real s = i * real(0.02) * h;
    const PointSample p = sampleAt<K>(b, make3(b.size.x + s, c.y, c.z));
    if (i <= -100) {
      EXPECT_NEAR(p.shepard, 1, 0.02) << s / h;  // the full support
    }
    if (i >= 0) {
      EXPECT_LE(p.shepard, last + 1e-12) << s / h;
    }
    if (i == 0) {
      EXPECT_NEAR(p.shepard, 0.5, 0.1);
    }
    if (s >= below * h) {
      EXPECT_LT(p.shepard, 0.05) << s / h;
    }
    if (first < 0 && p.shepard < 0.05) first = s / h;
    last = p.shepard;
  }
  return first;
}

TEST(SamplePointShepard, DropsBelowTheRemovalThresholdBeyondTheEdge) {
  // Where the sum first drops below 0.05, in h beyond the block's edge (its outer layer lies dp/2
  // inside the edge), found on a grid of h / 50: 2D Wendland (h = 1.7 dp) 0.84h, 3D Wendland
  // (h = 1.5 dp) 0.80h, 2D cubic 0.90h, 3D cubic 0.86h; beyond these it stays below.
  EXPECT_NEAR((shepardAcrossTheEdge<KernelType::Wendland>(2, 1.7, 0.86)), 0.84, 0.03);
  EXPECT_NEAR((shepardAcrossTheEdge<KernelType::Wendland>(3, 1.5, 0.82)), 0.80, 0.03);
  EXPECT_NEAR((shepardAcrossTheEdge<KernelType::Cubic>(2, 1.7, 0.92)), 0.90, 0.03);
  EXPECT_NEAR((shepardAcrossTheEdge<KernelType::Cubic>(3, 1.5, 0.88)), 0.86, 0.03);
}

/// The wetted shares of points spaced dp/4 on a line across a layer of fluid 12 dp deep (the
/// block's z extent), summed times the spacing, from 3h below the layer to 3h above it: the
/// layer's depth. Inside the layer the share is exactly 1.
template <KernelType K>
double wettedDepth(int dim, real hOverDp) {
  const int n[3] = {24, dim == 2 ? 1 : 24, 12};
  Block b;
  b.build<K>(dim, n, 0.05, hOverDp, linearField(dim, true));
  const real dp = b.p.dp, h = b.p.h, step = dp / 4;
  const real x = real(10.3) * dp, y = dim == 2 ? 0 : real(11.6) * dp;
  double depth = 0;
  for (real z = -3 * h; z <= b.size.z + 3 * h; z += step) {
    const PointSample s = samplePoint<K, true>(b.g, b.rho.data(), b.vel.data(), b.p, make3(x, y, z), nullptr);
    const real share = vresWettedShare(s);
    if (z > 3 * h && z < b.size.z - 3 * h) {
      EXPECT_EQ(share, 1) << z / dp;
    }
    depth += share * step;
  }
  std::printf("wetted depth, %dD, h = %.1f dp: %.4f dp of 12\n", dim, double(hOverDp), depth / dp);
  return depth / dp;
}

TEST(VresWettedShare, AddsUpToTheDepthAcrossAFreeSurface) {
  // In dp, against 12: 12.0007, 12.0010, 12.0009, 12.0018 (a hundredth of a dp allowed).
  EXPECT_NEAR((wettedDepth<KernelType::Wendland>(2, 1.7)), 12, 0.01);
  EXPECT_NEAR((wettedDepth<KernelType::Wendland>(3, 1.5)), 12, 0.01);
  EXPECT_NEAR((wettedDepth<KernelType::Cubic>(2, 1.7)), 12, 0.01);
  EXPECT_NEAR((wettedDepth<KernelType::Cubic>(3, 1.5)), 12, 0.01);
}

// ---- second order (samplePointQuadratic) ---------------------------------------------------

/// A quadratic field on the block's particles: f_k = linear part + (x - x0)^T H_k (x - x0).
struct QuadraticField {
  LinearField lin;
  Real3 x0;
  real hxx[4], hzz[4], hxz[4], hyy[4], hxy[4], hyz[4];
  real at(int k, Real3 x) const {
    const Real3 d = x - x0;
    return lin.at(k, x) + hxx[k] * d.x * d.x + hzz[k] * d.z * d.z + hxz[k] * d.x * d.z + hyy[k] * d.y * d.y +
           hxy[k] * d.x * d.y + hyz[k] * d.y * d.z;
  }
};

template <KernelType K>
void quadraticInterior(int dim, real hOverDp) {
  SCOPED_TRACE(::testing::Message() << "dim " << dim << " h/dp " << hOverDp);
  Block b;
  const int n[3] = {dim == 2 ? 30 : 14, dim == 2 ? 1 : 13, dim == 2 ? 24 : 12};
  b.build<K>(dim, n, 0.05, hOverDp, linearField(dim));
  QuadraticField q{b.f,          centre(b),    {30, 4, -2, 3}, {-20, 2, 5, -1}, {10, -3, 1, 2},
                   {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  if (dim == 3)
    for (int k = 0; k < 4; ++k) q.hyy[k] = 5 - k, q.hxy[k] = 2 * k - 3, q.hyz[k] = 1.5;
  for (std::size_t i = 0; i < b.pos.size(); ++i) {
    b.rho[i] = q.at(0, b.pos[i]);
    b.vel[i] = makeF3(q.at(1, b.pos[i]), q.at(2, b.pos[i]), q.at(3, b.pos[i]));
  }
  const real h = b.p.h;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<real> u(0, 1);
  real worst2 = 0, worst1 = 0;
  for (int t = 0; t < 100; ++t) {
    Real3 x;
    for (int a = 0; a < 3; ++a)
      if (!(dim == 2 && a == 1)) setComponent(x, a, 2 * h + u(rng) * (component(b.size, a) - 4 * h));
    const PointSample s2 = samplePointQuadratic<K>(b.g, b.rho.data(), b.vel.data(), b.p, x, nullptr);
    const PointSample s1 = samplePoint<K>(b.g, b.rho.data(), b.vel.data(), b.p, x, nullptr);
    ASSERT_EQ(s2.order, 2);
    for (int k = 1; k < 4; ++k) {  // the velocities (scale about 1); rho's scale is 1000
      worst2 = std::fmax(worst2, std::fabs(s2.value[k] - q.at(k, x)));
      worst1 = std::fmax(worst1, std::fabs(s1.value[k] - q.at(k, x)));
    }
  }
  // Exact to rounding for the quadratic (1e-9 of the O(1) velocities leaves room for a 10 x 10
  // elimination); the first-order form misses the curvature term sigma^2 tr(H) (about 1e-2 here).
  EXPECT_LT(worst2, 1e-9 + kFieldTol);
  EXPECT_GT(worst1, 1e-3);
  std::printf("quadratic field, dim %d h/dp %.1f: largest error, second order %.2e, first order %.2e\n", dim,
              double(hOverDp), double(worst2), double(worst1));
}

TEST(SamplePointQuadratic, ReproducesQuadraticFields) {
  quadraticInterior<KernelType::Wendland>(2, 1.7);
  quadraticInterior<KernelType::Wendland>(3, 1.5);
  quadraticInterior<KernelType::Cubic>(2, 1.7);
}

TEST(SamplePointQuadratic, NoSmoothingOfAVortexMode) {
  // The Taylor-Green mode u = -cos(kx) sin(kz), w = sin(kx) cos(kz), k = 2 pi, on a 2D lattice of
  // dp 0.02 and h = 1.7 dp (the coarse side of docs/results/vres.md, Taylor-Green): the
  // first-order form returns the mode damped by about (1/2) sigma^2 |k|^2 = 1.3%; the quadratic fit
  // leaves an O((kh)^4) error.
  Block b;
  const int n[3] = {50, 1, 50};
  b.build<KernelType::Wendland>(2, n, 0.02, 1.697, linearField(2, true));
  const real k = 2 * 3.14159265358979323846;
  const auto mode = [&](Real3 x) {
    return make3(-std::cos(k * x.x) * std::sin(k * x.z), 0, std::sin(k * x.x) * std::cos(k * x.z));
  };
  for (std::size_t i = 0; i < b.pos.size(); ++i) b.vel[i] = toFreal3(mode(b.pos[i])), b.rho[i] = 1000;
  real num1 = 0, num2 = 0, den = 0;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<real> u(0.2, 0.8);
  for (int t = 0; t < 400; ++t) {
    const Real3 x = make3(u(rng), 0, u(rng)), m = mode(x);
    const PointSample s1 =
        samplePoint<KernelType::Wendland>(b.g, b.rho.data(), b.vel.data(), b.p, x, nullptr);
    const PointSample s2 =
        samplePointQuadratic<KernelType::Wendland>(b.g, b.rho.data(), b.vel.data(), b.p, x, nullptr);
    num1 += dot(s1.vel(), m), num2 += dot(s2.vel(), m), den += dot(m, m);
  }
  const real a1 = num1 / den, a2 = num2 / den;
  std::printf("vortex mode amplitude through the interpolation: first order %.5f, second order %.5f\n",
              double(a1), double(a2));
  EXPECT_NEAR(a1, 1 - 0.5 * 0.278 * b.p.h * b.p.h * 2 * k * k, 0.004);  // the second-moment estimate
  EXPECT_NEAR(a2, 1, 5e-4);
}

TEST(SamplePointQuadratic, FallsBackToFirstOrderWhereTheFitIsIllPosed) {
  // At the block's edge a quadratic is poorly seen from one side: the pivot test hands over to the
  // first-order form, which is exact for the linear field there; beyond the support nothing.
  Block b;
  const int n[3] = {30, 1, 24};
  b.build<KernelType::Wendland>(2, n, 0.05, 1.7, linearField(2));
  const real h = b.p.h;
  int second = 0, first = 0;
  for (real z = b.size.z - 2 * h; z < b.size.z + 2.5 * h; z += 0.1 * h) {
    const Real3 x = make3(0.5 * b.size.x, 0, z);
    const PointSample s =
        samplePointQuadratic<KernelType::Wendland>(b.g, b.rho.data(), b.vel.data(), b.p, x, nullptr);
    if (s.order == 2) ++second;
    if (s.order == 1) ++first;
    if (s.order < 1) continue;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(s.value[k], b.f.at(k, x), (1e-8 + kFieldTol) * b.scale(k)) << "z " << z;
    }
  }
  EXPECT_GT(second, 5);
  EXPECT_GT(first, 0);
  const PointSample far = samplePointQuadratic<KernelType::Wendland>(
      b.g, b.rho.data(), b.vel.data(), b.p, make3(0.5 * b.size.x, 0, b.size.z + 3 * h), nullptr);
  EXPECT_EQ(far.order, -1);
}

}  // namespace
}  // namespace vrsph
