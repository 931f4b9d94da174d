// Variable resolution on the GPU backend against the CPU one: the same VRes case run N global
// steps on both must give, in every subdomain, the same particles (matched by id) to within
// rounding, the same counts, and the same interface events (created, removed, converted each way);
// a GPU run restarted from its own state (subdomains, coupler, driver) continues bit for bit. With
// local time stepping the levels, local steps and repeated global steps are the same too.
//
// The tolerance is test_gpu_backend's (kTol = 1e-9 of dp, c0, rho0; 1e-3 in the mixed build, as
// that file's header says), for the same reason: both
// backends evaluate the same physics/*.h functions, the interface rules included (VresZone.h,
// PointInterpolation.h), over the same neighbours in the same order, and differ by an ulp at
// most per operation. What VRes adds is threshold decisions (a particle past a buffer's edge, an
// interface point's mass reaching a particle mass, a Shepard sum below 0.05): an ulp flips one
// only when a value sits within an ulp of its threshold, which RoundingGrowthWithVres (CPU only)
// shows does not happen in these runs: a one-ulp change of the start stays far below kTol and
// creates and removes the same particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "SimHarness.h"
#include "TwinCompare.h"
#include "app/SolverSetup.h"
#include "src_mr/VresCoupler.h"

using namespace vrsph;

namespace {

constexpr double kTol = test::kTwinTol;  // on Divergence::worst(); see the file comment

struct VresCase {
  const char* name;
  const char* xml;
  std::function<void(CaseDef&)> adjust;
  int steps;
};

// The tank's box moved down through its bottom wall, mDBC walls at both resolutions.
void boxThroughTheWallMdbc(CaseDef& c) {
  c.vres.boxes[0].point.z = real(-0.1);
  c.vres.boxes[0].size.z = real(0.5);
  c.params.boundary = BoundaryMethod::MDBC;
  c.params.slipMode = 1;
}

std::vector<VresCase> cases() {
  return {
      // Flow through both interfaces: creation upstream, removal downstream, conversions.
      {"UniformFlow", "examples/vres2d/vres_periodic2d.xml", [](CaseDef&) {}, 150},
      // Still water around an interior box, DBC walls in the root only.
      {"StillTank", "examples/vres2d/vres_tank2d.xml", [](CaseDef&) {}, 150},
      // A box through the tank's bottom, mDBC walls at both resolutions.
      {"BoxThroughTheWallMdbc", "examples/vres2d/vres_tank2d.xml", boxThroughTheWallMdbc, 100},
      // The same with RhopOutMax just below the deepest water's density: the box's particles by the
      // bottom are excluded (56 in 100 steps, all in the box), so the corrector's transitions and
      // exclusion flags (one pass on the GPU, two on the CPU) and their compaction are compared.
      {"BoxThroughTheWallMdbcExcluding", "examples/vres2d/vres_tank2d.xml",
       [](CaseDef& c) {
         boxThroughTheWallMdbc(c);
         c.params.rhopOutMax = real(1002.5);
       },
       100},
      // Local time stepping (the box at half the root's step): the coupling at the fine side's
      // step ends and the root's predictor, creation and removal at each side's own step ends.
      {"UniformFlowLts", "examples/vres2d/vres_periodic2d.xml", [](CaseDef& c) { c.lts.active = true; }, 75},
      // The buffers refilled at every half step: the box's mid-step fill interpolated in time
      // toward the root's predicted state (a weight of 1/2), the root's at its own mid-step.
      {"UniformFlowLtsMidStepRefill", "examples/vres2d/vres_periodic2d.xml",
       [](CaseDef& c) {
         c.lts.active = true;
         c.vres.midStepRefill = true;
       },
       75},
      // With no headroom (margin 1) the guard repeats global steps on the criteria's ordinary
      // drift: the GPU keeps and restores its state on the device, the CPU through a host copy.
      {"StillTankLtsRepeating", "examples/vres2d/vres_tank2d.xml",
       [](CaseDef& c) {
         c.lts.active = true;
         c.lts.repeatMargin = 1.0;
       },
       75},
  };
}

struct Prepared {
  CaseDef c;
  GeneratedCase g;
};

Prepared prepare(const VresCase& spec) {
  Prepared p;
  p.c = readCaseXml(test::sourcePath(spec.xml));
  spec.adjust(p.c);
  p.g = generateCase(p.c);
  return p;
}

using test::Divergence;

std::vector<SnapshotData> advance(Solver& s, int steps) {
  for (int k = 0; k < steps; ++k) s.driver->advance();
  std::vector<SnapshotData> out;
  for (const auto& sd : s.subdomains) out.push_back(sd->snapshot(s.driver->time(), s.driver->globalSteps()));
  return out;
}

const std::vector<VresCoupler::InterfaceStats>& statsOf(const Solver& s) {
  const auto* c = dynamic_cast<const VresCoupler*>(s.coupler.get());
  if (!c) throw std::logic_error("the case has no variable-resolution coupler");
  return c->stats();
}

/// The largest divergence over the subdomains; every particle matched and the interface events
/// the same (mass fluxes to within kTol relative).
Divergence compareRuns(const Prepared& p, const Solver& a, const std::vector<SnapshotData>& sa,
                       const Solver& b, const std::vector<SnapshotData>& sb, const char* what) {
  Divergence worst;
  EXPECT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < std::min(sa.size(), sb.size()); ++k) {
    EXPECT_EQ(sa[k].size(), sb[k].size()) << what << ": particles of subdomain " << k;
    const Divergence d = test::compareSnapshots(sa[k], sb[k], p.g.subdomains[k].params);
    worst.pos = std::max(worst.pos, d.pos), worst.vel = std::max(worst.vel, d.vel);
    worst.rho = std::max(worst.rho, d.rho), worst.unmatched += d.unmatched;
  }
  const DriverState &da = a.driver->state(), &db = b.driver->state();
  EXPECT_EQ(da.localSteps, db.localSteps) << what << ": local steps (levels) per subdomain";
  EXPECT_EQ(da.repeats, db.repeats) << what << ": repeated global steps";
  const auto &ea = statsOf(a), &eb = statsOf(b);
  EXPECT_EQ(ea.size(), eb.size());
  for (std::size_t k = 0; k < std::min(ea.size(), eb.size()); ++k) {
    EXPECT_EQ(ea[k].created, eb[k].created) << what << ": interface " << k;
    EXPECT_EQ(ea[k].removed, eb[k].removed) << what << ": interface " << k;
    EXPECT_EQ(ea[k].toBuffer, eb[k].toBuffer) << what << ": interface " << k;
    EXPECT_EQ(ea[k].toFluid, eb[k].toFluid) << what << ": interface " << k;
    EXPECT_EQ(ea[k].sampled, eb[k].sampled) << what << ": interface " << k;
    EXPECT_EQ(ea[k].lowered, eb[k].lowered) << what << ": interface " << k;
    EXPECT_NEAR(ea[k].massIn, eb[k].massIn, kTol * std::max(1.0, ea[k].massIn)) << what;
    EXPECT_NEAR(ea[k].massOut, eb[k].massOut, kTol * std::max(1.0, ea[k].massOut)) << what;
  }
  return worst;
}

std::string eventsLine(const Solver& s) {
  std::string line;
  for (const VresCoupler::InterfaceStats& e : statsOf(s))
    line += " [sd " + std::to_string(e.subdomain) + ": +" + std::to_string(e.created) + " -" +
            std::to_string(e.removed) + " >b " + std::to_string(e.toBuffer) + " >f " +
            std::to_string(e.toFluid) + "]";
  return line;
}

class GpuVsCpuVres : public ::testing::TestWithParam<VresCase> {
 protected:
  void SetUp() override {
    const std::string w = gpuUnavailableReason();
    if (!w.empty()) GTEST_SKIP() << "no CUDA device: " << w;
  }
};

std::string caseName(const ::testing::TestParamInfo<VresCase>& i) {
  return i.param.name;
}

}  // namespace

// CPU only: a one-ulp change of the start grows to far below kTol and changes no interface event.
TEST(RoundingGrowthWithVres, OneUlpStartStaysFarBelowTheGpuTolerance) {
  for (const VresCase& spec : cases()) {
    Prepared a = prepare(spec), b = prepare(spec);
    for (SubdomainDef& sd : b.g.subdomains) test::perturbOneUlp(sd.particles);
    Solver sa = makeCpuSolver(a.c, a.g), sb = makeCpuSolver(b.c, b.g);
    const auto oa = advance(sa, spec.steps), ob = advance(sb, spec.steps);
    const Divergence d = compareRuns(a, sa, oa, sb, ob, spec.name);
    std::printf("%-22s %4d steps: one-ulp start -> pos %.2e dp, vel %.2e c0, rho %.2e rho0; events%s\n",
                spec.name, spec.steps, d.pos, d.vel, d.rho, eventsLine(sa).c_str());
    EXPECT_EQ(d.unmatched, 0u) << spec.name;
    EXPECT_LT(d.worst(), kTol * test::kGrowthShare)
        << spec.name << ": rounding grows faster than the GPU test assumes";
    if (a.c.lts.active) {  // the LTS cases run two levels, and repeat global steps without headroom
      const DriverState &da = sa.driver->state(), &db = sb.driver->state();
      std::printf("%-22s local steps %lld / %lld, %lld global steps repeated\n", spec.name,
                  static_cast<long long>(da.localSteps[0]), static_cast<long long>(da.localSteps[1]),
                  static_cast<long long>(da.repeats));
      EXPECT_EQ(da.localSteps[1], 2 * da.localSteps[0]) << spec.name;
      EXPECT_EQ(da.repeats, db.repeats) << spec.name;
      if (a.c.lts.repeatMargin <= 1.0) {
        EXPECT_GT(da.repeats, 5) << spec.name;
      }
    }
  }
}

// CPU only: the cases exercise what the GPU test compares (creation, removal, both conversions).
TEST(VresTwinCases, UniformFlowCreatesRemovesAndConverts) {
  const VresCase spec = cases().front();
  Prepared p = prepare(spec);
  Solver s = makeCpuSolver(p.c, p.g);
  advance(s, spec.steps);
  std::uint64_t created = 0, removed = 0, toBuffer = 0, toFluid = 0;
  for (const VresCoupler::InterfaceStats& e : statsOf(s))
    created += e.created, removed += e.removed, toBuffer += e.toBuffer, toFluid += e.toFluid;
  EXPECT_GT(created, 10u);
  EXPECT_GT(removed, 10u);
  EXPECT_GT(toBuffer, 10u);
  EXPECT_GT(toFluid, 10u);
  for (const VresCoupler::InterfaceStats& e : statsOf(s)) {
    EXPECT_GT(e.sampled, 0u);  // every fill samples the buffer it refills
    EXPECT_LE(e.lowered, e.sampled);
  }
}

// CPU only: the excluding case excludes particles of the box (subdomain 1) and no more than a few
// per step (a run that excludes more than 5% at once stops as unstable).
TEST(VresTwinCases, ExcludingCaseExcludesInTheBox) {
  const std::vector<VresCase> all = cases();
  const auto spec = std::find_if(all.begin(), all.end(), [](const VresCase& c) {
    return std::string(c.name) == "BoxThroughTheWallMdbcExcluding";
  });
  ASSERT_NE(spec, all.end());
  Prepared p = prepare(*spec);
  Solver s = makeCpuSolver(p.c, p.g);
  advance(s, spec->steps);
  const std::size_t inRoot = s.subdomains[0]->takeExcluded().size();
  const std::size_t inBox = s.subdomains[1]->takeExcluded().size();
  std::printf("excluded in %d steps: root %zu, box %zu\n", spec->steps, inRoot, inBox);
  EXPECT_GT(inBox, 10u);
}

// CPU only: a coupler state saved before the fill's sample counts (12 values per interface) or
// before the momenta (6) still loads: counts and masses as saved, the missing ones zero.
TEST(VresCouplerState, LoadsTheLayoutsOfEarlierCheckpoints) {
  const VresCase spec = cases().front();
  Prepared p = prepare(spec);
  Solver s = makeCpuSolver(p.c, p.g);
  advance(s, spec.steps / 2);
  const std::vector<double> now = s.coupler->saveState();
  const std::vector<VresCoupler::InterfaceStats>& st = statsOf(s);
  const std::size_t nsd = s.subdomains.size();
  for (const std::size_t keep : {std::size_t(12), std::size_t(6)}) {
    // The saved layout: one time per subdomain, then per interface 14 values and its points' masses.
    const auto* coupler = dynamic_cast<const VresCoupler*>(s.coupler.get());
    std::vector<double> old(now.begin(), now.begin() + static_cast<std::ptrdiff_t>(nsd));
    std::size_t at = nsd;
    for (std::size_t k = 0; k < st.size(); ++k) {
      const auto from = now.begin() + static_cast<std::ptrdiff_t>(at);
      old.insert(old.end(), from, from + static_cast<std::ptrdiff_t>(keep));
      const std::size_t points = coupler->pointCount(k);
      old.insert(old.end(), from + 14, from + 14 + static_cast<std::ptrdiff_t>(points));
      at += 14 + points;
    }
    ASSERT_EQ(at, now.size());
    Solver fresh = makeCpuSolver(p.c, p.g);
    fresh.coupler->loadState(old);
    const std::vector<VresCoupler::InterfaceStats>& got = statsOf(fresh);
    ASSERT_EQ(got.size(), st.size());
    for (std::size_t k = 0; k < st.size(); ++k) {
      EXPECT_EQ(got[k].created, st[k].created) << keep;
      EXPECT_EQ(got[k].toFluid, st[k].toFluid) << keep;
      EXPECT_EQ(got[k].massIn, st[k].massIn) << keep;
      EXPECT_EQ(got[k].sampled, 0u) << keep;
      EXPECT_EQ(got[k].momentumIn.x, keep >= 12 ? st[k].momentumIn.x : 0.0) << keep;
    }
  }
}

TEST_P(GpuVsCpuVres, SameParticlesAndInterfaceEventsAfterNSteps) {
  const VresCase& spec = GetParam();
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  Solver gpu = makeGpuSolver(p.c, p.g);
  const auto oc = advance(cpu, spec.steps), og = advance(gpu, spec.steps);
  EXPECT_NEAR(gpu.driver->time(), cpu.driver->time(), kTol * cpu.driver->time());
  const Divergence d = compareRuns(p, cpu, oc, gpu, og, spec.name);
  std::printf("%s: %d steps, GPU - CPU = pos %.2e dp, vel %.2e c0, rho %.2e rho0; events%s\n", spec.name,
              spec.steps, d.pos, d.vel, d.rho, eventsLine(gpu).c_str());
  EXPECT_EQ(d.unmatched, 0u);
  EXPECT_LT(d.worst(), kTol);
}

// Subdomain states, the coupler's interface masses and counters and the driver's state taken half
// way and loaded into a fresh GPU solver: it ends where the uninterrupted run does, bit for bit.
TEST_P(GpuVsCpuVres, RestartFromGpuStateIsBitIdentical) {
  const VresCase& spec = GetParam();
  Prepared p = prepare(spec);
  Solver straight = makeGpuSolver(p.c, p.g);
  const auto os = advance(straight, spec.steps);
  Solver first = makeGpuSolver(p.c, p.g);
  advance(first, spec.steps / 2);
  Solver second = makeGpuSolver(p.c, p.g);
  for (std::size_t k = 0; k < first.subdomains.size(); ++k)
    second.subdomains[k]->loadState(first.subdomains[k]->saveState());
  second.coupler->loadState(first.coupler->saveState());
  second.driver->setState(first.driver->state());
  second.ids->setNext(first.ids->next());
  const auto o2 = advance(second, spec.steps - spec.steps / 2);
  const double t1 = straight.driver->time(), t2 = second.driver->time();
  EXPECT_EQ(std::memcmp(&t1, &t2, sizeof(double)), 0);
  ASSERT_EQ(os.size(), o2.size());
  for (std::size_t k = 0; k < os.size(); ++k) {
    ASSERT_EQ(os[k].size(), o2[k].size());
    EXPECT_EQ(os[k].id, o2[k].id);
    EXPECT_EQ(std::memcmp(os[k].pos.data(), o2[k].pos.data(), os[k].size() * sizeof(Real3)), 0);
    EXPECT_EQ(std::memcmp(os[k].vel.data(), o2[k].vel.data(), os[k].size() * sizeof(Real3)), 0);
    EXPECT_EQ(std::memcmp(os[k].rho.data(), o2[k].rho.data(), os[k].size() * sizeof(real)), 0);
  }
}

// A CPU state continues on the GPU with the same interface bookkeeping.
TEST_P(GpuVsCpuVres, ContinuesFromCpuState) {
  const VresCase& spec = GetParam();
  Prepared p = prepare(spec);
  Solver cpu = makeCpuSolver(p.c, p.g);
  advance(cpu, spec.steps / 2);
  Solver gpu = makeGpuSolver(p.c, p.g);
  for (std::size_t k = 0; k < cpu.subdomains.size(); ++k)
    gpu.subdomains[k]->loadState(cpu.subdomains[k]->saveState());
  gpu.coupler->loadState(cpu.coupler->saveState());
  gpu.driver->setState(cpu.driver->state());
  gpu.ids->setNext(cpu.ids->next());
  const auto oc = advance(cpu, spec.steps - spec.steps / 2), og = advance(gpu, spec.steps - spec.steps / 2);
  const Divergence d = compareRuns(p, cpu, oc, gpu, og, spec.name);
  EXPECT_EQ(d.unmatched, 0u);
  EXPECT_LT(d.worst(), kTol);
}

INSTANTIATE_TEST_SUITE_P(Cases, GpuVsCpuVres, ::testing::ValuesIn(cases()), caseName);
