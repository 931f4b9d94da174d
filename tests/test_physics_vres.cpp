// Variable resolution (CPU, or the GPU with VRSPH_TEST_BACKEND=gpu): two subdomains (dpratio 2) coupled
// through their buffers by the VR phase (src_mr/VresCoupler). examples/vres2d/vres_tank2d.xml is still water,
// 0.8 m deep, with a refinement box in the interior: the coupling must keep it still and hydrostatic,
// conserve the fluid mass, and neither create nor lose particles.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "SimHarness.h"
#include "physics/BufferRole.h"
#include "physics/VresZone.h"
#include "src_mr/VresCoupler.h"

using namespace vrsph;

namespace {

const char* kTank = "examples/vres2d/vres_tank2d.xml";
constexpr double kG = 9.81, kDepth = 0.8, kDpRoot = 0.02;
constexpr double kStillEnd = 0.25;

/// Over the fluid (role 0) particles of every subdomain: mass, the largest speed and the largest
/// pressure error against rho0 g (H - z), the latter away from the free surface (z < H - 0.1).
struct FluidState {
  double mass = 0, maxSpeed = 0, maxPressErr = 0;
  Real3 worstAt;  // where the pressure error is largest
  int worstSd = 0;
  std::size_t particles = 0;
};

FluidState fluidState(test::Sim& s) {
  FluidState f;
  for (std::size_t k = 0; k < s.solver.subdomains.size(); ++k) {
    Subdomain& sd = *s.solver.subdomains[k];
    const SnapshotData d = sd.snapshot(s.time(), 0);
    f.particles += d.size();
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (d.type[i] != 1) continue;  // boundary (0) and buffer (2) particles left out
      f.mass += sd.params().massFluid;
      f.maxSpeed = std::max(f.maxSpeed, double(norm(d.vel[i])));
      if (d.pos[i].z < kDepth - 0.1) {
        // The free surface is the root's: half a coarse dp above the top coarse particles.
        const double p = sd.params().rho0 * kG * (kDepth + kDpRoot / 2 - d.pos[i].z);
        const double err = std::abs(double(d.press[i]) - p);
        if (err > f.maxPressErr) f.maxPressErr = err, f.worstAt = d.pos[i], f.worstSd = int(k);
      }
    }
  }
  return f;
}

/// The box from z = -0.1: it crosses the bottom wall, each subdomain with its own wall particles.
void boxThroughTheBottom(CaseDef& c) {
  c.vres.boxes[0].point.z = real(-0.1);
  c.vres.boxes[0].size.z = real(0.5);
}
void mdbc(CaseDef& c) {
  c.params.boundary = BoundaryMethod::MDBC;
  c.params.slipMode = 1;
}

FluidState runTank(double t, bool vres, const std::function<void(CaseDef&)>& adjust = {}) {
  test::Sim s = test::makeSim(kTank, [&](CaseDef& c) {
    if (adjust) adjust(c);
    if (!vres) c.vres = VresDef{};
  });
  s.runTo(t);
  const FluidState f = fluidState(s);
  std::printf(
      "%s tank at t=%.2f: %zu particles, fluid mass %.4f, max speed %.4g m/s, max pressure error %.4g Pa\n",
      vres ? "vres" : "uniform", s.time(), f.particles, f.mass, f.maxSpeed, f.maxPressErr);
  return f;
}

/// Fluid mass (role 0 particles) over all subdomains.
double fluidMass(test::Sim& s) {
  double m = 0;
  for (const auto& sd : s.solver.subdomains) {
    const SnapshotData d = sd->snapshot(s.time(), 0);
    m += sd->params().massFluid * double(std::count(d.type.begin(), d.type.end(), 1));
  }
  return m;
}

/// Largest |v - (1, 0, 0)| over every particle of every subdomain (uniform flow U = 1 along x).
double maxDeviationFromU(test::Sim& s) {
  double m = 0;
  for (const auto& sd : s.solver.subdomains) {
    const SnapshotData d = sd->snapshot(s.time(), 0);
    for (std::size_t i = 0; i < d.size(); ++i) m = std::max(m, double(norm(d.vel[i] - Real3{1, 0, 0})));
  }
  return m;
}

}  // namespace

TEST(VresCoupling, StillTankStaysStill) {
  test::Sim s = test::makeSim(kTank);
  ASSERT_EQ(s.solver.subdomains.size(), 2u);
  const FluidState f0 = fluidState(s);
  s.runTo(kStillEnd);
  const FluidState f = fluidState(s);
  const FluidState coarse = runTank(kStillEnd, false);
  std::printf(
      "vres tank at t=%.2f: %zu particles (%zu at t=0), fluid mass %.4f (%.4f at t=0), max speed %.4g m/s, "
      "max pressure error %.4g Pa\n",
      kStillEnd, f.particles, f0.particles, f.mass, f0.mass, f.maxSpeed, f.maxPressErr);
  std::printf("largest pressure error in subdomain %d at (%.3f, %.3f)\n", f.worstSd, f.worstAt.x,
              f.worstAt.z);
  const double drift = std::abs(f.mass - f0.mass) / f0.mass;
  EXPECT_LT(drift, 1e-3);  // the bound: 0.1%
  // Spurious velocities no more than twice the uniform coarse run's, relative to sqrt(g H).
  EXPECT_LE(f.maxSpeed, 2 * std::max(coarse.maxSpeed, 1e-3 * std::sqrt(kG * kDepth)));
  EXPECT_LE(f.maxPressErr, 2 * coarse.maxPressErr);
}

// A box crossing the bottom wall, with mDBC walls: the wall surface is where the geometry puts it
// at both resolutions (with DBC it sits half a particle spacing off the wall particles, so the
// coarse and fine walls disagree, and the case generator refuses it). Still water stays still.
TEST(VresCoupling, BoxThroughTheWallMdbcStaysStill) {
  const FluidState coarse = runTank(kStillEnd, false, mdbc);
  const FluidState f0 = [] {
    test::Sim s = test::makeSim(kTank, [](CaseDef& c) { boxThroughTheBottom(c), mdbc(c); });
    return fluidState(s);
  }();
  const FluidState f = runTank(kStillEnd, true, [](CaseDef& c) { boxThroughTheBottom(c), mdbc(c); });
  EXPECT_LT(std::abs(f.mass - f0.mass) / f0.mass, 1e-3);
  EXPECT_LE(f.maxSpeed, 2 * std::max(coarse.maxSpeed, 1e-3 * std::sqrt(kG * kDepth)));
  EXPECT_LE(f.maxPressErr, 2 * coarse.maxPressErr);
}

// Uniform flow U = 1 through a periodic square with a refinement box (examples/vres2d/vres_periodic2d.xml):
// the flow crosses the box in 0.4 s. It must stay uniform, and what enters each buffer must leave:
// the fluid mass and the fluid count inside the box stay constant.
TEST(VresCoupling, UniformFlowCrossesTheInterfaces) {
  test::Sim s = test::makeSim("examples/vres2d/vres_periodic2d.xml");
  ASSERT_EQ(s.solver.subdomains.size(), 2u);
  const auto state = [&] {
    struct {
      double mass = 0, maxDev = 0;
      std::size_t boxFluid = 0;
    } r;
    for (std::size_t k = 0; k < 2; ++k) {
      Subdomain& sd = *s.solver.subdomains[k];
      const SnapshotData d = sd.snapshot(s.time(), 0);
      for (std::size_t i = 0; i < d.size(); ++i) {
        if (d.type[i] != 1) continue;
        r.mass += sd.params().massFluid;
        r.maxDev = std::max(r.maxDev, double(norm(d.vel[i] - Real3{1, 0, 0})));
        r.boxFluid += k == 1;
      }
    }
    return r;
  };
  const auto s0 = state();
  s.runTo(0.6);
  const auto s1 = state();
  const auto& stats = dynamic_cast<const VresCoupler&>(*s.solver.coupler).stats();
  for (const VresCoupler::InterfaceStats& st : stats)
    std::printf(
        "subdomain %d interface %d: created %llu, removed %llu, to buffer %llu, to fluid %llu, mass in "
        "%.6f, out %.6f\n",
        st.subdomain, st.iface, static_cast<unsigned long long>(st.created),
        static_cast<unsigned long long>(st.removed), static_cast<unsigned long long>(st.toBuffer),
        static_cast<unsigned long long>(st.toFluid), st.massIn, st.massOut);
  std::printf(
      "uniform flow at t=%.2f: fluid mass %.6f (%.6f at t=0), box fluid %zu (%zu), max |v - U| %.4g\n",
      s.time(), s1.mass, s0.mass, s1.boxFluid, s0.boxFluid, s1.maxDev);
  for (const VresCoupler::InterfaceStats& st : stats) {
    EXPECT_GT(st.created, 0u);
    EXPECT_EQ(st.created, st.removed);  // steady: each buffer passes on what it takes in
    EXPECT_EQ(st.toBuffer, st.toFluid);
    EXPECT_NEAR(st.massIn, st.massOut, 1e-9 * st.massIn);
    // The momentum carried through the far edge: the mass times U, in and out alike.
    EXPECT_NEAR(st.momentumIn.x, st.massIn * 1.0, 1e-9 * st.massIn);
    EXPECT_NEAR(st.momentumOut.x, st.massOut * 1.0, 1e-9 * st.massOut);
    EXPECT_NEAR(st.momentumIn.z, 0.0, 1e-9 * st.massIn);
  }
  EXPECT_LT(std::abs(s1.mass - s0.mass) / s0.mass, 1e-12);
  EXPECT_LE(std::abs(double(s1.boxFluid) - double(s0.boxFluid)), 41.0);  // one column of the box
  EXPECT_LT(s1.maxDev, 0.05);
}

// The periodic uniform flow in 3D (a periodic cube of side 1.2 at dp 0.05, h = 1.2 dp, a box of 0.6
// refined to 0.025): the interface points cover faces, the flow crosses the x faces of the box, and
// the bookkeeping must balance as in 2D, to within the one layer of particles in transit (creation
// starts once a point has gathered a particle mass, dp / U after the start; the initial lattice
// leaves at once downstream).
/// vres_periodic2d made 3D: a periodic cube of side 1.2 at dp 0.05, a box of 0.6 at dp 0.025.
void uniformFlow3D(CaseDef& c) {
  constexpr real kDp = real(0.05), kPeriod = real(1.2);
  c.dim = 3;
  c.dp = kDp;
  c.constants.hdp = real(1.2);  // a 2D-like support keeps the test small; the hole needs 4 h + 4 h
  c.pointMax = make3(kPeriod, kPeriod, kPeriod);
  for (GeoCommand& g : c.commands)
    if (g.kind == GeoCommandKind::DrawBox) g.size = make3(kPeriod - kDp, kPeriod - kDp, kPeriod - kDp);
  c.params.periodic = {true, true, true};
  c.vres.boxes[0].point = make3(0.3, 0.3, 0.3);
  c.vres.boxes[0].size = make3(0.6, 0.6, 0.6);
}

TEST(VresCoupling, UniformFlowCrossesTheInterfacesIn3D) {
  constexpr double kEnd = 0.1;
  test::Sim s = test::makeSim("examples/vres2d/vres_periodic2d.xml", uniformFlow3D);
  ASSERT_EQ(s.solver.subdomains.size(), 2u);
  const double m0 = fluidMass(s);
  s.runTo(kEnd);
  const double m1 = fluidMass(s);
  const double maxDev = maxDeviationFromU(s);
  const auto& stats = dynamic_cast<const VresCoupler&>(*s.solver.coupler).stats();
  for (const VresCoupler::InterfaceStats& st : stats)
    std::printf(
        "3D subdomain %d: created %llu, removed %llu, to buffer %llu, to fluid %llu, mass in %.6g, out "
        "%.6g\n",
        st.subdomain, static_cast<unsigned long long>(st.created),
        static_cast<unsigned long long>(st.removed), static_cast<unsigned long long>(st.toBuffer),
        static_cast<unsigned long long>(st.toFluid), st.massIn, st.massOut);
  std::printf("3D uniform flow at t=%.3f: fluid mass %.9g (%.9g at t=0), max |v - U| %.3g\n", s.time(), m1,
              m0, maxDev);
  for (const VresCoupler::InterfaceStats& st : stats) {
    EXPECT_GT(st.created, 0u);
    // One layer of the inflow face: what it creates in the time U takes to cross a dp.
    const double layer = double(st.created) * s.g.subdomains[st.subdomain].params.dp / (1.0 * s.time());
    EXPECT_LE(std::abs(double(st.created) - double(st.removed)), 1.05 * layer);
    EXPECT_NEAR(st.massIn, st.massOut, 1e-9 * st.massIn);
  }
  EXPECT_LT(std::abs(m1 - m0) / m0, 1e-3);
  EXPECT_LT(maxDev, 0.05);
}

// The coupler's inflow loop runs over fixed chunks of interface points on the OpenMP threads
// (src_mr/VresCoupler.cpp): its sums, the particles it creates and so the whole run must not
// depend on how many threads there are. The box's interface in the 3D uniform flow has more points
// than a chunk (4096), and creation starts after dp / U = 0.025 s.
TEST(VresCoupling, InflowDoesNotDependOnTheThreadCount) {
  if (test::testOnGpu()) GTEST_SKIP() << "a CPU thread count";
  struct Run {
    std::vector<VresCoupler::InterfaceStats> stats;
    std::vector<SnapshotData> snaps;
    std::size_t maxPoints = 0;
  };
  const auto run = [](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    test::Sim s = test::makeSim("examples/vres2d/vres_periodic2d.xml", uniformFlow3D);
    s.runTo(0.03);
    omp_set_num_threads(before);
    Run r;
    const auto& c = dynamic_cast<const VresCoupler&>(*s.solver.coupler);
    r.stats = c.stats();
    for (std::size_t k = 0; k < r.stats.size(); ++k) r.maxPoints = std::max(r.maxPoints, c.pointCount(k));
    for (const auto& sd : s.solver.subdomains) r.snaps.push_back(sd->snapshot(s.time(), 0));
    return r;
  };
  const Run one = run(1), two = run(2);
  ASSERT_GT(one.maxPoints, 4096u);  // more than one chunk
  ASSERT_EQ(one.stats.size(), two.stats.size());
  for (std::size_t k = 0; k < one.stats.size(); ++k) {
    const VresCoupler::InterfaceStats &a = one.stats[k], &b = two.stats[k];
    std::printf("interface %zu: created %llu / %llu, mass in %.17g / %.17g\n", k,
                static_cast<unsigned long long>(a.created), static_cast<unsigned long long>(b.created),
                a.massIn, b.massIn);
    EXPECT_GT(a.massIn, 0.0);
    EXPECT_EQ(a.created, b.created);
    EXPECT_EQ(a.massIn, b.massIn);
    EXPECT_EQ(a.massOut, b.massOut);
    EXPECT_EQ(a.momentumIn.x, b.momentumIn.x);
    EXPECT_EQ(a.momentumOut.x, b.momentumOut.x);
  }
  EXPECT_GT(one.stats[0].created + one.stats[1].created, 0u);
  for (std::size_t k = 0; k < one.snaps.size(); ++k) {
    const SnapshotData &a = one.snaps[k], &b = two.snaps[k];
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      differ += !(a.id[i] == b.id[i] && a.pos[i].x == b.pos[i].x && a.pos[i].y == b.pos[i].y &&
                  a.pos[i].z == b.pos[i].z && a.vel[i].x == b.vel[i].x && a.vel[i].z == b.vel[i].z &&
                  a.rho[i] == b.rho[i]);
    EXPECT_EQ(differ, 0u) << "subdomain " << k;
  }
}

// Three levels (a box in a box, dpratio 2 each): the middle subdomain has two interfaces (its own
// box's and the hole of the inner box), and the uniform flow must cross all four interface sides
// with the same bookkeeping as with two levels.
TEST(VresCoupling, UniformFlowCrossesThreeNestedLevels) {
  test::Sim s = test::makeSim("examples/vres2d/vres_periodic2d.xml", [](CaseDef& c) {
    c.vres.boxes[0].point = make3(0.2, 0, 0.2);
    c.vres.boxes[0].size = make3(0.6, 0, 0.6);
    VresBoxDef inner;
    inner.dpRatio = 2;
    inner.point = make3(0.35, 0, 0.35);
    inner.size = make3(0.3, 0, 0.3);
    c.vres.boxes[0].children.push_back(inner);
  });
  ASSERT_EQ(s.solver.subdomains.size(), 3u);
  EXPECT_EQ(s.g.subdomains[1].interfaces.size(), 2u);
  const double m0 = fluidMass(s);
  s.runTo(0.2);
  const double m1 = fluidMass(s);
  const double maxDev = maxDeviationFromU(s);
  const auto& stats = dynamic_cast<const VresCoupler&>(*s.solver.coupler).stats();
  ASSERT_EQ(stats.size(), 4u);
  for (const VresCoupler::InterfaceStats& st : stats) {
    std::printf(
        "3 levels, subdomain %d interface %d (partner %d): created %llu, removed %llu, to buffer %llu, "
        "to fluid %llu, mass in %.6g, out %.6g\n",
        st.subdomain, st.iface, st.partner, static_cast<unsigned long long>(st.created),
        static_cast<unsigned long long>(st.removed), static_cast<unsigned long long>(st.toBuffer),
        static_cast<unsigned long long>(st.toFluid), st.massIn, st.massOut);
    EXPECT_GT(st.created, 0u);
    const double layer = double(st.created) * s.g.subdomains[st.subdomain].params.dp / s.time();
    EXPECT_LE(std::abs(double(st.created) - double(st.removed)), 1.05 * layer);
    EXPECT_NEAR(st.massIn, st.massOut, 1e-9 * st.massIn);
  }
  std::printf("3 levels at t=%.3f: fluid mass %.12g (%.12g at t=0), max |v - U| %.3g\n", s.time(), m1, m0,
              maxDev);
  EXPECT_LT(std::abs(m1 - m0) / m0, 1e-9);
  EXPECT_LT(maxDev, 0.05);
}
