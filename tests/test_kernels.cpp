// Smoothing kernels: normalisation, gradient consistency with W, compact support, closed-form norms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "FieldPrecision.h"
#include "physics/Kernels.h"

namespace vrsph {
namespace {

constexpr double kPi = 3.14159265358979323846;

template <KernelType K>
struct KernelCase {
  static constexpr KernelType kType = K;
};

template <class T>
class KernelTest : public ::testing::Test {};

using KernelTypes = ::testing::Types<KernelCase<KernelType::Wendland>, KernelCase<KernelType::Cubic>>;
TYPED_TEST_SUITE(KernelTest, KernelTypes);

/// Integral of W over the support by the midpoint rule in shells: 2 pi r dr (2D), 4 pi r^2 dr (3D).
template <KernelType K>
double radialIntegral(int dim, double h) {
  using Kern = Kernel<K>;
  const double aD = Kern::norm(dim, h);
  const int n = 200000;
  const double dr = 2 * h / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    const double shell = dim == 2 ? 2 * kPi * r : 4 * kPi * r * r;
    sum += Kern::w(r / h, aD) * shell * dr;
  }
  return sum;
}

/// Lattice sums over a Cartesian midpoint lattice of spacing dx, shifted by an irrational-looking
/// offset so that no symmetry of the lattice makes the sums vanish by construction.
struct LatticeSums {
  double w = 0;           // integral of W
  double gradW[3] = {};   // integral of grad W
  double moment[3] = {};  // integral of x_d dW/dx_d, per axis
};

template <KernelType K>
LatticeSums latticeSums(int dim, double h, int perH) {
  using Kern = Kernel<K>;
  const double aD = Kern::norm(dim, h);
  const double dx = h / perH;
  const double off[3] = {0.3137 * dx, 0.7071 * dx, 0.1234 * dx};
  const int n = 4 * perH + 2;  // covers [-2h - dx, 2h + dx]
  const double dv = dim == 2 ? dx * dx : dx * dx * dx;
  LatticeSums s;
  const int nz = dim == 3 ? n : 1;
  for (int k = 0; k < nz; ++k) {
    const double z = dim == 3 ? -2 * h - dx + k * dx + off[2] : 0.0;
    for (int j = 0; j < n; ++j) {
      const double y = -2 * h - dx + j * dx + off[1];
      for (int i = 0; i < n; ++i) {
        const double x = -2 * h - dx + i * dx + off[0];
        const double r = std::sqrt(x * x + y * y + z * z);
        const double q = r / h;
        if (q >= 2) continue;
        const double f = Kern::gradFactor(q, h, aD);  // grad W = f * (x, y, z)
        s.w += Kern::w(q, aD) * dv;
        const double c[3] = {x, y, z};
        for (int d = 0; d < dim; ++d) {
          s.gradW[d] += f * c[d] * dv;
          s.moment[d] += c[d] * f * c[d] * dv;
        }
      }
    }
  }
  return s;
}

TYPED_TEST(KernelTest, IntegralOfWIsOne) {
  constexpr KernelType K = TypeParam::kType;
  for (int dim : {2, 3}) {
    for (double h : {1.0, 0.037}) {
      const double integral = radialIntegral<K>(dim, h);
      std::printf("kernel %d dim %d h %g: radial integral of W - 1 = %.3e\n", static_cast<int>(K), dim, h,
                  integral - 1);
      // 1e-3 as asked; the midpoint rule with 2e5 shells is accurate to ~1e-10, so a wrong
      // normalisation (any O(1) factor) fails by orders of magnitude.
      EXPECT_NEAR(integral, 1.0, 1e-3) << "dim " << dim << " h " << h;
    }
  }
}

TYPED_TEST(KernelTest, LatticeIntegralsAndFirstMoment) {
  constexpr KernelType K = TypeParam::kType;
  for (int dim : {2, 3}) {
    const double h = 0.5;
    const LatticeSums s = latticeSums<K>(dim, h, dim == 2 ? 200 : 50);
    std::printf("kernel %d dim %d lattice: int W - 1 = %.3e; per axis int dW/dx, int x dW/dx + 1:",
                static_cast<int>(K), dim, s.w - 1);
    for (int d = 0; d < dim; ++d) std::printf(" (%.2e, %.2e)", s.gradW[d], s.moment[d] + 1);
    std::printf("\n");
    // Midpoint lattice sums of smooth compactly supported functions converge fast (h/dx = 50 or
    // 200 points per h); 1e-3 leaves a wide margin above the measured ~1e-6 while a wrong gradient
    // factor (e.g. a missing 1/h or a wrong constant) is off by O(1).
    EXPECT_NEAR(s.w, 1.0, 1e-3) << "dim " << dim;
    for (int d = 0; d < dim; ++d) {
      // grad W integrates to 0: scale is |grad W| ~ 1/h, so 1e-3 absolute on h = 0.5.
      EXPECT_NEAR(s.gradW[d], 0.0, 1e-3) << "dim " << dim << " axis " << d;
      // Integration by parts: int x dW/dx dV = -int W dV = -1.
      EXPECT_NEAR(s.moment[d], -1.0, 1e-3) << "dim " << dim << " axis " << d;
    }
  }
}

TYPED_TEST(KernelTest, GradFactorMatchesFiniteDifference) {
  constexpr KernelType K = TypeParam::kType;
  using Kern = Kernel<K>;
  for (int dim : {2, 3}) {
    const double h = 0.8;
    const double aD = Kern::norm(dim, h);
    // Away from q = 1 where the cubic spline's third derivative jumps.
    for (double q : {0.05, 0.3, 0.7, 0.95, 1.05, 1.3, 1.6, 1.9, 1.98}) {
      // Near the support's edge W < 1e-4 aD: a float W cannot resolve its slope by differences.
      if (test::kUlpScale > 1 && q > 1.8) continue;
      const double r = q * h;
      // Float W resolves 6e-8 of aD: a float build differences over 1e-2 h (truncation 1e-4,
      // rounding 1e-5 relative).
      const double dr = (test::kUlpScale > 1 ? 1e-2 : 1e-5) * h;
      const double fd = (Kern::w((r + dr) / h, aD) - Kern::w((r - dr) / h, aD)) / (2 * dr);
      const double an = Kern::gradFactor(q, h, aD) * r;
      // Central differences with dr = 1e-5 h: truncation ~(dr/h)^2 ~ 1e-10, rounding ~1e-11 relative;
      // 1e-3 relative as asked (a wrong slope is O(1) off).
      EXPECT_NEAR(an, fd, 1e-3 * std::fabs(fd)) << "dim " << dim << " q " << q;
      EXPECT_LT(an, 0.0) << "W decreases with r: dim " << dim << " q " << q;
    }
  }
}

TYPED_TEST(KernelTest, ZeroOutsideSupport) {
  constexpr KernelType K = TypeParam::kType;
  using Kern = Kernel<K>;
  for (int dim : {2, 3}) {
    const double h = 1.3;
    const double aD = Kern::norm(dim, h);
    for (double q : {2.0, std::nextafter(2.0, 3.0), 2.5, 3.0, 100.0}) {
      // Exactly zero: the kernel has compact support, so no tolerance.
      EXPECT_EQ(Kern::w(q, aD), 0.0) << "q " << q;
      EXPECT_EQ(Kern::gradFactor(q, h, aD), 0.0) << "q " << q;
    }
    // Just inside the support W is positive and tends to 0 continuously.
    const double qIn = 2.0 - 1e-3;
    EXPECT_GT(Kern::w(qIn, aD), 0.0);
    // W(2 - 1e-3) is at most O((1e-3)^3) times aD (both kernels vanish at least cubically).
    EXPECT_LT(Kern::w(qIn, aD), 1e-8 * aD);
  }
}

TYPED_TEST(KernelTest, ContinuousAcrossPieces) {
  constexpr KernelType K = TypeParam::kType;
  using Kern = Kernel<K>;
  const double h = 1.0;
  const double aD = Kern::norm(3, h);
  // The cubic spline switches formula at q = 1: W and dW/dr must match from both sides to
  // rounding (1e-12 relative of values O(aD)); Wendland has one formula, the check is then trivial.
  const double eps = 1e-13;
  EXPECT_NEAR(Kern::w(1 - eps, aD), Kern::w(1 + eps, aD), test::roundTol(1e-12) * aD);
  EXPECT_NEAR(Kern::gradFactor(1 - eps, h, aD), Kern::gradFactor(1 + eps, h, aD), test::roundTol(1e-12) * aD);
}

TEST(KernelNorm, ClosedForms) {
  for (double h : {1.0, 0.02, 3.5}) {
    // Same closed form evaluated in a different order: equal to a few ulps, 1e-14 relative.
    const double h2 = h * h, h3 = h * h * h;
    EXPECT_NEAR(Kernel<KernelType::Wendland>::norm(2, h), 7 / (4 * kPi * h2),
                test::roundTol(1e-14) * 7 / (4 * kPi * h2));
    EXPECT_NEAR(Kernel<KernelType::Wendland>::norm(3, h), 21 / (16 * kPi * h3),
                test::roundTol(1e-14) * 21 / (16 * kPi * h3));
    EXPECT_NEAR(Kernel<KernelType::Cubic>::norm(2, h), 10 / (7 * kPi * h2),
                test::roundTol(1e-14) * 10 / (7 * kPi * h2));
    EXPECT_NEAR(Kernel<KernelType::Cubic>::norm(3, h), 1 / (kPi * h3),
                test::roundTol(1e-14) * 1 / (kPi * h3));
  }
}

TEST(KernelValues, PeakValues) {
  // W(0) = aD for both kernels (Wendland: (1)^4 (1); cubic: 1); exact, so 1e-15 relative.
  EXPECT_NEAR(Kernel<KernelType::Wendland>::w(0, 2.5), 2.5, test::roundTol(1e-15) * 2.5);
  EXPECT_NEAR(Kernel<KernelType::Cubic>::w(0, 2.5), 2.5, test::roundTol(1e-15) * 2.5);
  // Wendland at q = 1: (1/2)^4 * 3 = 3/16.
  EXPECT_NEAR(Kernel<KernelType::Wendland>::w(1, 1.0), 3.0 / 16.0, test::roundTol(1e-15));
  // Cubic at q = 1: 1 - 1.5 + 0.75 = 0.25.
  EXPECT_NEAR(Kernel<KernelType::Cubic>::w(1, 1.0), 0.25, test::roundTol(1e-15));
}

}  // namespace
}  // namespace vrsph
