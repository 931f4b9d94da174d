// The GPU backend against the CPU one: the same case run N steps on both must give the same
// particles (matched by id) to within rounding, the same count and the same excluded particles;
// a GPU run restarted from its own state (or from a CPU checkpoint) continues as it should.
//
// Why the tolerance is what it is. Both backends are double precision and evaluate the same
// functions (physics/*.h) over the same neighbours in the same order: the GPU's CUB radix sort is
// stable like the CPU's counting sort, each particle's gather is one thread running the CPU's
// loop body, and the maxima for the time step are exact in any order. The device code is built
// without FMA contraction (VRSPH_CUDA_FMAD=OFF), so +, -, *, / and sqrt round exactly as on the
// CPU. What differs is the library pow() (Fourtakas density diffusion; CUDA's is within 2 ulp,
// glibc's within 1), and a particle within an ulp of a cell face may fall in the other cell,
// which reorders a sum. So the two runs start apart by ~1e-16 relative and the dynamics amplify
// that. RoundingGrowth below measures the amplification on the CPU alone, by starting a second
// run with every fluid position moved by one ulp: after the same N steps the two runs differ by
// D_ulp (printed by that test; at most 5e-14 of dp, c0 or rho0 here). The GPU run injects such a
// difference at every step, not once, so its divergence may reach N * D_ulp ~ 1e-11; kTol = 1e-9
// leaves a factor 100 over that, and RoundingGrowth fails if D_ulp ever exceeds kTol / 1000. It is
// still far below what a real discrepancy gives (a missing pair term or a wrong neighbour changes
// the fields at 1e-6 of these scales or more within a few steps). With VRSPH_CUDA_FMAD=ON every
// operation may differ by an ulp, which is the same starting size.
// Taylor-Green runs 50 steps: near step 70 a threshold decision of the shifting (free-surface
// test or cap) flips under a one-ulp change and runs split at 1e-10 dp, which is no discrepancy
// of the backends but would need a looser bound.
//
// In the mixed build (fields, pair terms and their sums in float; tests/FieldPrecision.h) the
// argument is the same: the same functions in the same order, float +, -, *, / and sqrt correctly
// rounded on both backends, no contraction. But an ulp is now 6e-8, and a position ulp of double
// no longer moves anything (pair offsets are rounded to float), so RoundingGrowth also moves every
// density by one ulp of float (test::perturbOneUlp): that start grows to 9e-6 dp at most here
// (Hydrostatic, 200 steps), 2e-5 in test_gpu_vres's still tank: about 150 ulps of float, the
// amplification double shows. kTol is 1e-3 in mixed (test::kTwinTol), 50x that growth, and
// RoundingGrowth fails above kTol / 20. The mixed twins are the coarser check, then: a wrong
// neighbour or a missing term must move a field by 1e-3 of its scale within the steps run to
// show; the exact comparison of the two backends is the double build's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "SimHarness.h"
#include "TwinCompare.h"
#include "app/RunCommand.h"
#include "app/SolverSetup.h"
#include "core/GridGeometry.h"
#include "cpu/CellSort.h"
#ifdef VRSPH_HAVE_CUDA
#include "gpu/DeviceCopyBatch.h"
#include "gpu/GpuCellSort.h"
#include "gpu/GpuSubdomain.h"
#endif

using namespace vrsph;

namespace {

using test::Divergence;

constexpr double kTol = test::kTwinTol;  // on Divergence::worst(); see the file comment

struct CaseSpec {
  const char* name;
  const char* xml;
  std::function<void(CaseDef&)> adjust;
  int steps;
};

/// For gtest's and ctest's test names: the case's name, not its bytes.
void PrintTo(const CaseSpec& c, std::ostream* os) {
  *os << c.name;
}

void coarse(CaseDef& c, double dp) {
  c.dp = dp;
}

// A 2D channel, 10 dp high between three-layer walls, with an inlet (imposed velocity, density
// extrapolated) and an outlet (velocity extrapolated, density imposed), each 4 dp deep; the fluid
// starts at the inflow speed so that particles cross both interfaces within the test's steps. The
// bottom wall is a <forces> body.
constexpr const char* kChannelXml = R"(<?xml version="1.0" encoding="UTF-8" ?>
<case>
  <casedef>
    <constantsdef>
      <lattice bound="1" fluid="1" />
      <gravity x="0" y="0" z="0" />
      <rhop0 value="1000" />
      <rhopgradient value="1" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="2" auto="false" />
      <coefh value="1.2" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="0.01">
        <pointmin x="-0.055" y="0" z="-0.035" />
        <pointmax x="0.535" y="0" z="0.135" />
      </definition>
      <commands>
        <mainlist>
          <setmkfluid mk="1" />
          <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0" /><size x="0.04" y="0" z="0.1" /></drawbox>
          <setmkfluid mk="0" />
          <drawbox><boxfill>solid</boxfill><point x="0.04" y="0" z="0" /><size x="0.4" y="0" z="0.1" /></drawbox>
          <setmkfluid mk="2" />
          <drawbox><boxfill>solid</boxfill><point x="0.44" y="0" z="0" /><size x="0.04" y="0" z="0.1" /></drawbox>
          <setmkbound mk="0" />
          <drawbox><boxfill>solid</boxfill><point x="-0.05" y="0" z="-0.03" /><size x="0.58" y="0" z="0.03" /></drawbox>
          <setmkbound mk="1" />
          <drawbox><boxfill>solid</boxfill><point x="-0.05" y="0" z="0.1" /><size x="0.58" y="0" z="0.03" /></drawbox>
        </mainlist>
      </commands>
    </geometry>
    <initials>
      <velocity mkfluid="0" x="0.1" />
      <velocity mkfluid="1" x="0.1" />
      <velocity mkfluid="2" x="0.1" />
    </initials>
  </casedef>
  <execution>
    <special>
      <inout>
        <zone2d>
          <particles mkfluid="1" direction="right" />
          <imposevelocity mode="0"><velocity v="0.1" /></imposevelocity>
          <imposerhop mode="2" />
        </zone2d>
        <zone2d>
          <particles mkfluid="2" direction="left" />
          <imposevelocity mode="2" />
          <imposerhop mode="0" />
        </zone2d>
      </inout>
      <forces>
        <body mkbound="0" refvelocity="0.1" refarea="0.4" />
      </forces>
    </special>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="1" />
      <parameter key="Visco" value="0.05" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="1" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="TimeMax" value="1.0" />
      <parameter key="TimeOut" value="0.05" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <simulationdomain>
        <posmin x="-0.2" y="default" z="default" />
        <posmax x="0.7" y="default" z="default" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
)";

constexpr int kChannelSteps = 150;

std::vector<CaseSpec> cases() {
  return {
      {"Hydrostatic", "examples/hydrostatic2d/hydrostatic2d.xml", [](CaseDef& c) { coarse(c, 0.01); }, 200},
      {"HydrostaticVerlet", "examples/hydrostatic2d/hydrostatic2d.xml",
       [](CaseDef& c) {
         coarse(c, 0.02);
         c.params.stepAlgorithm = StepAlgorithm::Verlet;
       },
       100},
      {"Poiseuille", "examples/poiseuille2d/poiseuille2d.xml", [](CaseDef&) {}, 200},
      {"TaylorGreen", "examples/taylorgreen2d/taylorgreen2d.xml",
       [](CaseDef& c) {
         c.dp = 1.0 / 25;
         for (GeoCommand& g : c.commands)
           if (g.kind == GeoCommandKind::DrawBox) g.size = make3(1 - c.dp, 0, 1 - c.dp);
       },
       50},
      {"DamBreak", "examples/dambreak2d/dambreak2d.xml", [](CaseDef& c) { coarse(c, 0.02); }, 150},
      {"DamBreakCubicMolteniShift", "examples/dambreak2d/dambreak2d.xml",
       [](CaseDef& c) {
         coarse(c, 0.02);
         c.params.kernel = KernelType::Cubic;
         c.params.densityDT = DensityDiffusionType::Molteni;
         c.params.shifting = ShiftingMode::Full;
       },
       100},
      {"HydrostaticMdbc", "examples/hydrostatic2d/hydrostatic2d.xml",
       [](CaseDef& c) {
         coarse(c, 0.02);
         c.params.boundary = BoundaryMethod::MDBC;
         c.params.slipMode = 2;
       },
       100},
      {"ChannelInout", kChannelXml, [](CaseDef&) {}, kChannelSteps},
      // RhopOutMax just above the hydrostatic density at the bottom: particles are excluded as
      // the column presses down, so the GPU's rare path (flags written, compaction, cell keys
      // recomputed) runs; ExclusionCase checks that it does.
      {"DamBreakExcluded", "examples/dambreak2d/dambreak2d.xml",
       [](CaseDef& c) {
         coarse(c, 0.02);
         c.params.rhopOutMax = real(1.002) * c.constants.rho0;
       },
       100},
  };
}

const CaseSpec& caseNamed(const std::string& name) {
  static const std::vector<CaseSpec> all = cases();
  for (const CaseSpec& c : all)
    if (name == c.name) return c;
  throw std::invalid_argument("no test case " + name);
}

/// The case file: a path under the source tree, or inline XML (starting with '<') written to a
/// temporary file.
std::string casePath(const CaseSpec& spec) {
  if (spec.xml[0] != '<') return test::sourcePath(spec.xml);
  const auto path = std::filesystem::temp_directory_path() /
                    ("vrsph_gpu_" + std::string(spec.name) + "_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << spec.xml;
  return path.string();
}

struct Prepared {
  CaseDef c;
  GeneratedCase g;
};

Prepared prepare(const CaseSpec& spec) {
  Prepared p;
  const std::string path = casePath(spec);
  p.c = readCaseXml(path);
  if (spec.xml[0] == '<') std::filesystem::remove(path);
  spec.adjust(p.c);
  p.g = generateCase(p.c);
  return p;
}

struct Outcome {
  SnapshotData snap;
  std::set<std::uint32_t> excluded;
  double time = 0;
};

Outcome advance(Solver& s, int steps, Outcome o = {}) {
  for (int k = 0; k < steps; ++k) {
    s.driver->advance();
    for (const ExcludedParticle& e : s.subdomains.front()->takeExcluded()) o.excluded.insert(e.id);
  }
  o.time = s.driver->time();
  o.snap = s.subdomains.front()->snapshot(o.time, s.driver->globalSteps());
  return o;
}

Divergence compare(const SnapshotData& a, const SnapshotData& b, const SimParams& p) {
  return test::compareSnapshots(a, b, p);
}

std::string why() {
  return gpuUnavailableReason();
}

class GpuVsCpu : public ::testing::TestWithParam<CaseSpec> {
 protected:
  void SetUp() override {
    const std::string w = why();
    if (!w.empty()) GTEST_SKIP() << "no CUDA device: " << w;
  }
};

std::string caseName(const ::testing::TestParamInfo<CaseSpec>& i) {
  return i.param.name;
}

}  // namespace

// CPU only: the exclusion case does exclude particles, and leaves most of them.
TEST(ExclusionCase, ExcludesSomeParticlesOnTheCpu) {
  const CaseSpec& spec = caseNamed("DamBreakExcluded");
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  const std::size_t n0 = cpu.subdomains[0]->fluidCount();
  const Outcome o = advance(cpu, spec.steps);
  std::printf("DamBreakExcluded: %zu of %zu fluid particles excluded in %d steps\n", o.excluded.size(), n0,
              spec.steps);
  EXPECT_GE(o.excluded.size(), 3u);
  EXPECT_GT(cpu.subdomains[0]->fluidCount(), n0 / 2);
}

// CPU only: how far a one-ulp change of the start grows in N steps (the scale kTol must clear).
TEST(RoundingGrowth, OneUlpStartStaysFarBelowTheGpuTolerance) {
  for (const CaseSpec& spec : cases()) {
    Prepared a = prepare(spec);
    Prepared b = prepare(spec);
    test::perturbOneUlp(b.g.root().particles);
    Solver sa = makeCpuSolver(a.c, a.g), sb = makeCpuSolver(b.c, b.g);
    const Outcome oa = advance(sa, spec.steps), ob = advance(sb, spec.steps);
    const Divergence d = compare(oa.snap, ob.snap, a.g.root().params);
    std::printf("%-26s %4d steps, %6zu particles: one-ulp start -> pos %.2e dp, vel %.2e c0, rho %.2e rho0\n",
                spec.name, spec.steps, oa.snap.size(), d.pos, d.vel, d.rho);
    EXPECT_LT(d.worst(), kTol * test::kGrowthShare)
        << spec.name << ": rounding grows faster than the GPU test assumes";
  }
}

TEST_P(GpuVsCpu, SameParticlesAfterNSteps) {
  const CaseSpec& spec = GetParam();
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  Solver gpu = makeGpuSolver(p.c, p.g);
  const Outcome oc = advance(cpu, spec.steps), og = advance(gpu, spec.steps);
  EXPECT_EQ(cpu.subdomains[0]->particleCount(), gpu.subdomains[0]->particleCount());
  EXPECT_EQ(cpu.subdomains[0]->fluidCount(), gpu.subdomains[0]->fluidCount());
  EXPECT_EQ(oc.excluded, og.excluded);
  EXPECT_NEAR(og.time, oc.time, kTol * oc.time);  // the same time steps, to rounding
  const Divergence d = compare(oc.snap, og.snap, p.g.root().params);
  std::printf(
      "%s: %d steps, %zu particles, %zu excluded: GPU - CPU = pos %.2e dp, vel %.2e c0, rho %.2e rho0\n",
      spec.name, spec.steps, oc.snap.size(), oc.excluded.size(), d.pos, d.vel, d.rho);
  EXPECT_EQ(d.unmatched, 0u);
  EXPECT_LT(d.worst(), kTol);
}

// A GPU checkpoint taken half way and loaded into a fresh GPU solver continues bit for bit.
TEST_P(GpuVsCpu, RestartFromGpuStateIsBitIdentical) {
  const CaseSpec& spec = GetParam();
  Prepared p = prepare(spec);
  Solver straight = makeGpuSolver(p.c, p.g);
  const Outcome os = advance(straight, spec.steps);
  Solver first = makeGpuSolver(p.c, p.g);
  advance(first, spec.steps / 2);
  const SubdomainState mid = first.subdomains[0]->saveState();
  const DriverState drv = first.driver->state();
  Solver second = makeGpuSolver(p.c, p.g);
  second.subdomains[0]->loadState(mid);
  second.driver->setState(drv);
  const Outcome o2 = advance(second, spec.steps - spec.steps / 2);
  EXPECT_EQ(std::memcmp(&os.time, &o2.time, sizeof(double)), 0);
  ASSERT_EQ(os.snap.size(), o2.snap.size());
  EXPECT_EQ(os.snap.id, o2.snap.id);
  EXPECT_EQ(std::memcmp(os.snap.pos.data(), o2.snap.pos.data(), os.snap.size() * sizeof(Real3)), 0);
  EXPECT_EQ(std::memcmp(os.snap.vel.data(), o2.snap.vel.data(), os.snap.size() * sizeof(Real3)), 0);
  EXPECT_EQ(std::memcmp(os.snap.rho.data(), o2.snap.rho.data(), os.snap.size() * sizeof(real)), 0);
}

// A CPU checkpoint continues on the GPU: the states are the same host layout.
TEST_P(GpuVsCpu, ContinuesFromCpuState) {
  const CaseSpec& spec = GetParam();
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  advance(cpu, spec.steps / 2);
  Solver gpu = makeGpuSolver(p.c, p.g);
  gpu.subdomains[0]->loadState(cpu.subdomains[0]->saveState());
  gpu.driver->setState(cpu.driver->state());
  const Outcome oc = advance(cpu, spec.steps - spec.steps / 2);
  const Outcome og = advance(gpu, spec.steps - spec.steps / 2);
  const Divergence d = compare(oc.snap, og.snap, p.g.root().params);
  EXPECT_EQ(d.unmatched, 0u);
  EXPECT_LT(d.worst(), kTol);
}

// The corrector fused into the IC pass (FusedCorrector) against the separate pass at COR: the
// same functions on the same inputs, so without FMA contraction (the default) the particles are the
// same bit for bit; with VRSPH_CUDA_FMAD the two kernels may contract differently (kTol then).
TEST_P(GpuVsCpu, FusedCorrectorEqualsTheSeparatePass) {
#ifdef VRSPH_HAVE_CUDA
  const CaseSpec& spec = GetParam();
  Prepared p = prepare(spec);
  Solver fused = makeGpuSolver(p.c, p.g);
  Solver separate = makeGpuSolver(p.c, p.g);
  auto* f = dynamic_cast<gpu::GpuSubdomain*>(fused.subdomains[0].get());
  auto* s = dynamic_cast<gpu::GpuSubdomain*>(separate.subdomains[0].get());
  ASSERT_TRUE(f && s);
  f->setFusedCorrector(true);
  if (!f->fusedCorrector())
    GTEST_SKIP() << spec.name << ": the case does not fuse (Verlet, shifting or open boundaries)";
  s->setFusedCorrector(false);
  ASSERT_FALSE(s->fusedCorrector());
  const Outcome of = advance(fused, spec.steps), os = advance(separate, spec.steps);
  EXPECT_EQ(of.excluded, os.excluded);
  ASSERT_EQ(of.snap.size(), os.snap.size());
  const Divergence d = compare(os.snap, of.snap, p.g.root().params);
  std::printf("%s: %d steps, fused - separate corrector = pos %.2e dp, vel %.2e c0, rho %.2e rho0\n",
              spec.name, spec.steps, d.pos, d.vel, d.rho);
  EXPECT_EQ(d.unmatched, 0u);
#ifdef VRSPH_CUDA_FMAD
  EXPECT_LT(d.worst(), kTol);
#else
  EXPECT_EQ(std::memcmp(&of.time, &os.time, sizeof(double)), 0);
  EXPECT_EQ(of.snap.id, os.snap.id);
  EXPECT_EQ(std::memcmp(of.snap.pos.data(), os.snap.pos.data(), os.snap.size() * sizeof(Real3)), 0);
  EXPECT_EQ(std::memcmp(of.snap.vel.data(), os.snap.vel.data(), os.snap.size() * sizeof(Real3)), 0);
  EXPECT_EQ(std::memcmp(of.snap.rho.data(), os.snap.rho.data(), os.snap.size() * sizeof(real)), 0);
#endif
#else
  GTEST_SKIP() << "no CUDA device: built without the CUDA backend";
#endif
}

INSTANTIATE_TEST_SUITE_P(Cases, GpuVsCpu, ::testing::ValuesIn(cases()), caseName);

namespace {

/// Largest relative difference of the body loads: force against |F|, moment against
/// max(|M|, |F| * the domain size) (a moment about the centroid may be near zero).
double loadDivergence(const std::vector<BodyLoad>& a, const std::vector<BodyLoad>& b, const SimParams& p) {
  if (a.size() != b.size()) return 1e300;
  const double size = norm(p.domainMax - p.domainMin);
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].mk != b[k].mk || a[k].time != b[k].time) return 1e300;
    const double f = norm(a[k].force);
    d = std::max(d, double(norm(a[k].force - b[k].force)) / std::max(f, 1e-300));
    d = std::max(
        d, double(norm(a[k].moment - b[k].moment)) / std::max({double(norm(a[k].moment)), f * size, 1e-300}));
  }
  return d;
}

class GpuVsCpuFeature : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string w = why();
    if (!w.empty()) GTEST_SKIP() << "no CUDA device: " << w;
  }
};

}  // namespace

// Body loads (the <forces> bottom wall of the channel, symplectic: summed at IC; the dam break's
// walls with Verlet: summed at IP) agree at every step.
TEST_F(GpuVsCpuFeature, SameBodyLoadsEveryStep) {
  const CaseSpec verletDamBreak{"DamBreakVerletBody", "examples/dambreak2d/dambreak2d.xml",
                                [](CaseDef& c) {
                                  coarse(c, 0.02);
                                  c.params.stepAlgorithm = StepAlgorithm::Verlet;
                                  BodyDef b;
                                  b.mkBound = 0;
                                  c.bodies.push_back(b);
                                },
                                100};
  for (const CaseSpec* spec : {&caseNamed("ChannelInout"), &verletDamBreak}) {
    Prepared p = prepare(*spec);
    ASSERT_FALSE(p.g.root().bodies.empty()) << spec->name;
    Solver cpu = makeCpuSolver(p.c, p.g);
    Solver gpu = makeGpuSolver(p.c, p.g);
    double worst = 0;
    for (int k = 0; k < spec->steps; ++k) {
      cpu.driver->advance();
      gpu.driver->advance();
      const std::vector<BodyLoad> lc = cpu.subdomains[0]->bodyLoads(), lg = gpu.subdomains[0]->bodyLoads();
      ASSERT_EQ(lc.size(), p.g.root().bodies.size()) << spec->name << " step " << k;
      worst = std::max(worst, loadDivergence(lc, lg, p.g.root().params));
    }
    const BodyLoad last = cpu.subdomains[0]->bodyLoads().front();
    std::printf("%s: %d steps, body mk %d, F = (%.4e, %.4e, %.4e): GPU - CPU load %.2e relative\n",
                spec->name, spec->steps, last.mk, last.force.x, last.force.y, last.force.z, worst);
    EXPECT_GT(norm(last.force), 0) << spec->name;
    EXPECT_LT(worst, 1e-9) << spec->name;
  }
}

// CPU only: the channel case does exercise what the GPU comparisons below rely on (particles
// created and removed by the zones, a non-zero load on the body).
TEST(ChannelCase, CreatesAndRemovesParticlesAndLoadsTheBody) {
  const CaseSpec& spec = caseNamed("ChannelInout");
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  advance(cpu, spec.steps);
  const Subdomain& sd = *cpu.subdomains[0];
  std::printf("%s: %d steps on the CPU: created %llu, removed %llu, fluid %zu\n", spec.name, spec.steps,
              (unsigned long long)sd.openCreated(), (unsigned long long)sd.openRemoved(), sd.fluidCount());
  EXPECT_GT(sd.openCreated(), 0u);
  EXPECT_GT(sd.openRemoved(), 0u);
  ASSERT_EQ(sd.bodyLoads().size(), 1u);
  EXPECT_GT(norm(sd.bodyLoads()[0].force), 0);
}

// The open boundaries create and remove the same particles (same ids) on both backends.
TEST_F(GpuVsCpuFeature, SameOpenBoundaryCreationsAndRemovals) {
  const CaseSpec& spec = caseNamed("ChannelInout");
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  Solver gpu = makeGpuSolver(p.c, p.g);
  const Outcome oc = advance(cpu, spec.steps), og = advance(gpu, spec.steps);
  const Subdomain &sc = *cpu.subdomains[0], &sg = *gpu.subdomains[0];
  std::printf("%s: %d steps: created %llu, removed %llu (CPU), %llu, %llu (GPU)\n", spec.name, spec.steps,
              (unsigned long long)sc.openCreated(), (unsigned long long)sc.openRemoved(),
              (unsigned long long)sg.openCreated(), (unsigned long long)sg.openRemoved());
  EXPECT_GT(sc.openCreated(), 0u);
  EXPECT_GT(sc.openRemoved(), 0u);
  EXPECT_EQ(sc.openCreated(), sg.openCreated());
  EXPECT_EQ(sc.openRemoved(), sg.openRemoved());
  EXPECT_EQ(sc.fluidCount(), sg.fluidCount());
  EXPECT_EQ(std::set<ParticleId>(oc.snap.id.begin(), oc.snap.id.end()),
            std::set<ParticleId>(og.snap.id.begin(), og.snap.id.end()));
  const Divergence d = compare(oc.snap, og.snap, p.g.root().params);
  EXPECT_EQ(d.unmatched, 0u);
  EXPECT_LT(d.worst(), kTol);
}

// End to end through `vrsph run --gpu`'s code path: frames, run.json and the checkpoint written.
TEST(GpuRunCommand, WritesTheUsualOutput) {
  const std::string w = why();
  if (!w.empty()) GTEST_SKIP() << "no CUDA device: " << w;
  const auto out = std::filesystem::temp_directory_path() / ("vrsph_gpu_run_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  RunOptions o;
  o.caseFile = test::sourcePath("examples/hydrostatic2d/hydrostatic2d.xml");
  o.outDir = out.string();
  o.timeMax = 0.02;
  o.quiet = true;
  o.gpu = true;
  ASSERT_EQ(runCommand(o), 0);
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "checkpoint.vrc"));
  std::filesystem::remove_all(out);
}

// One launch for many copies (the LTS guard's state): segments of any length, more than one
// launch's worth of them, and one that starts off the 8-byte words, each copied to the byte and
// nothing written past its end.
TEST(GpuCopyBatch, CopiesSegmentsOfAnyLengthAndAlignment) {
#ifdef VRSPH_HAVE_CUDA
  const std::string w = why();
  if (!w.empty()) GTEST_SKIP() << "no CUDA device: " << w;
  std::mt19937 rng(7u);
  const std::vector<std::size_t> lengths = {1,  7,  8,       9, 255, 4096, 100003, 3,  0, 17,
                                            64, 65, 1 << 20, 5, 6,   11,   12,     13, 2};
  std::vector<gpu::DeviceArray<unsigned char>> src, dst;
  std::vector<std::vector<unsigned char>> want;
  gpu::DeviceCopyBatch batch;
  for (std::size_t n : lengths) {
    std::vector<unsigned char> v(n + 16);
    for (unsigned char& b : v) b = static_cast<unsigned char>(rng());
    src.emplace_back(v);
    dst.emplace_back(std::vector<unsigned char>(n + 16, 0xAB));
    want.push_back(v);
  }
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    const std::size_t off = k == 3 ? 1 : 0;  // a segment off the 8-byte words on both sides
    batch.add(dst[k].data() + off, src[k].data() + off, lengths[k]);
  }
  batch.run();
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    const std::size_t off = k == 3 ? 1 : 0;
    const std::vector<unsigned char> got = dst[k].download();
    for (std::size_t i = 0; i < got.size(); ++i) {
      const bool copied = i >= off && i < off + lengths[k];
      ASSERT_EQ(got[i], copied ? want[k][i] : 0xAB)
          << "segment " << k << " (" << lengths[k] << " bytes), byte " << i;
    }
  }
  // The typed form sizes the destination to the source.
  gpu::DeviceArray<double> a(std::vector<double>{1.5, -2.25, 3.0}), b;
  batch.add(b, a);
  batch.run();
  EXPECT_EQ(b.download(), (std::vector<double>{1.5, -2.25, 3.0}));
#else
  GTEST_SKIP() << "no CUDA device: built without the CUDA backend";
#endif
}

// The GPU cell table against the CPU's, for clumps with runs of empty cells both short and long
// (cellStart comes from the particles for short runs and from a search for long ones), particles
// only in the first or only in the last cell, and no particle at all.
TEST(GpuCellSortTable, EqualsTheCpuTableForShortAndLongEmptyRuns) {
#ifdef VRSPH_HAVE_CUDA
  const std::string w = why();
  if (!w.empty()) GTEST_SKIP() << "no CUDA device: " << w;
  SimParams p;
  p.dim = 3;
  p.support = 0.04;
  p.h = p.support / 2;
  p.domainMin = make3(0, 0, 0);
  p.domainMax = make3(1, 1, 1);
  const GridView grid = makeGridGeometry(p);
  std::mt19937_64 rng(4242u);
  const auto inBox = [&](Real3 lo, Real3 hi, int n, std::vector<Real3>& out) {
    for (int i = 0; i < n; ++i) {
      Real3 x;
      for (int d = 0; d < 3; ++d)
        setComponent(x, d, std::uniform_real_distribution<real>(component(lo, d), component(hi, d))(rng));
      out.push_back(x);
    }
  };
  std::vector<std::vector<Real3>> sets(5);
  inBox(make3(0, 0, 0), make3(0.1, 0.1, 0.1), 800, sets[0]);
  inBox(make3(0.6, 0, 0.45), make3(0.9, 1, 0.5), 1500, sets[0]);
  inBox(make3(0, 0, 0), make3(1, 1, 1), 20000, sets[1]);   // dense: mostly short runs
  sets[2] = {make3(0, 0, 0), make3(0.001, 0, 0)};          // the first cell only: a long tail
  sets[3] = {make3(1, 1, 1), make3(0.999, 0.999, 0.999)};  // the last cell only: a long head
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const std::vector<Real3>& pos = sets[k];
    const int n = static_cast<int>(pos.size());
    CellSort cpu;
    cpu.build(grid, pos.data(), n);
    gpu::DeviceArray<Real3> dpos(pos);
    gpu::GpuCellSort g;
    g.build(grid, dpos.data(), n);
    std::vector<int> start(grid.cellCount() + 1), perm(n);
    gpu::copyDeviceToHost(start.data(), g.cellStart(), start.size() * sizeof(int));
    if (n > 0) gpu::copyDeviceToHost(perm.data(), g.permutation(), perm.size() * sizeof(int));
    EXPECT_EQ(start, cpu.cellStart()) << "set " << k;
    EXPECT_EQ(perm, cpu.permutation()) << "set " << k;
  }
#else
  GTEST_SKIP() << "no CUDA device: built without the CUDA backend";
#endif
}
