// The interaction with a particle's neighbours split over kInteractionLanes lanes (what the GPU's
// fluidInteractionLanesKernel computes, the CPU's interactParticleInLanes in one pass): the rates
// of the one-thread interaction to rounding, for fluid particles next to walls and for the
// variable-resolution buffer particles' shifting sums, on the coarse subdomain of the VRes tank (walls, and a
// buffer around the refined box).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "FieldPrecision.h"
#include "SimHarness.h"
#include "app/SolverSetup.h"
#include "core/GridGeometry.h"
#include "cpu/CellSort.h"
#include "physics/Eos.h"
#include "physics/LaneSplit.h"
#include "physics/ParticleInteraction.h"
#include "physics/VresZone.h"

namespace vrsph {
namespace {

template <class T>
void applyOrder(const std::vector<int>& perm, std::vector<T>& a) {
  std::vector<T> b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) b[i] = a[static_cast<std::size_t>(perm[i])];
  a.swap(b);
}

struct Arrays {
  std::vector<Real3> pos;
  std::vector<Freal3> vel;
  std::vector<freal> rho, press;
  CellSort sort;
};

/// Positions of [from, to) of the set, sorted by cell; velocities and densities perturbed so that
/// every pair term is non-zero.
Arrays arraysOf(const ParticleSet& s, std::size_t from, std::size_t to, const SimParams& p, const GridView& g,
                std::mt19937_64& rng, bool moving) {
  std::uniform_real_distribution<real> u(-1, 1);
  Arrays a;
  for (std::size_t i = from; i < to; ++i) {
    a.pos.push_back(s.pos[i]);
    a.vel.push_back(moving ? makeF3(freal(0.3 * u(rng)), 0, freal(0.3 * u(rng))) : Freal3{});
    a.rho.push_back(freal(p.rho0 * (1 + 0.01 * u(rng))));
  }
  a.sort.build(g, a.pos.data(), static_cast<int>(a.pos.size()));
  applyOrder(a.sort.permutation(), a.pos);
  applyOrder(a.sort.permutation(), a.vel);
  applyOrder(a.sort.permutation(), a.rho);
  for (freal r : a.rho) a.press.push_back(momentumPressure(r, p.rho0, p.B, p.gamma, p.pBackground));
  return a;
}

template <class F>
void compareLanes(const SubdomainDef& sd) {
  const SimParams& p = sd.params;
  GridView g = makeGridGeometry(p);
  std::mt19937_64 rng(7);
  const ParticleSet& s = sd.particles;
  Arrays fluid = arraysOf(s, s.nBound, s.size(), p, g, rng, true);
  Arrays wall = arraysOf(s, 0, s.nBound, p, g, rng, false);
  std::vector<std::uint8_t> role(fluid.pos.size(), 0);
  vresAssignRoles(sd.interfaces.data(), static_cast<int>(sd.interfaces.size()), p.dim, fluid.pos.data(),
                  role.data(), role.size());
  InteractionView v;
  v.params = p;
  v.fluidGrid = g;
  v.fluidGrid.cellStart = fluid.sort.cellStart().data();
  v.fluidGrid.pos = fluid.pos.data();
  v.fluid = ParticleFields{fluid.vel.data(), fluid.rho.data(), fluid.press.data(),
                           static_cast<int>(fluid.pos.size())};
  v.fluid.role = role.data();
  v.boundGrid = g;
  v.boundGrid.cellStart = wall.sort.cellStart().data();
  v.boundGrid.pos = wall.pos.data();
  v.bound = ParticleFields{wall.vel.data(), wall.rho.data(), wall.press.data(),
                           static_cast<int>(wall.pos.size()), wall.vel.data()};
  const std::size_t n = fluid.pos.size();
  std::vector<Freal3> ace1(n), ace8(n), gc1(n), gc8(n);
  std::vector<freal> drho1(n), drho8(n), visc1(n), visc8(n), div1(n), div8(n);
  const FluidDerivatives one{ace1.data(), drho1.data(), visc1.data(), gc1.data(), div1.data()};
  const FluidDerivatives eight{ace8.data(), drho8.data(), visc8.data(), gc8.data(), div8.data()};
  int buffers = 0;
  freal aceScale = 0, drhoScale = 0, gcScale = 0;
  for (std::size_t a = 0; a < n; ++a) {
    interactParticle<F>(static_cast<int>(a), role[a], v, one);
    interactParticleInLanes<F, kInteractionLanes>(static_cast<int>(a), role[a], v, eight);
    buffers += isVresRole(role[a]);
    aceScale = std::fmax(aceScale, norm(ace1[a] - p.gravity));
    drhoScale = std::fmax(drhoScale, std::fabs(drho1[a]));
    gcScale = std::fmax(gcScale, norm(gc1[a]));
  }
  for (std::size_t a = 0; a < n; ++a) {
    // A sum of some 40 terms in another order: a few ulps of the largest term.
    const double tol = 64 * test::kFieldEps;
    EXPECT_LE(norm(ace8[a] - ace1[a]), tol * aceScale) << a;
    EXPECT_LE(std::fabs(drho8[a] - drho1[a]), tol * drhoScale) << a;
    EXPECT_LE(norm(gc8[a] - gc1[a]), tol * gcScale) << a;
    EXPECT_LE(std::fabs(div8[a] - div1[a]), tol * 3) << a;
    EXPECT_EQ(visc8[a], visc1[a]) << a;  // a maximum: exact in any order
  }
  EXPECT_GT(buffers, 100);  // the buffer and margin particles took the shifting-only path
  EXPECT_GT(aceScale, 0);
  if (F::shifting) {
    EXPECT_GT(gcScale, 0);
  }
}

TEST(InteractionLanes, EightLanesGiveTheOneThreadRatesToRounding) {
  const CaseDef c = readCaseXml(test::sourcePath("examples/vres2d/vres_tank2d.xml"));
  const GeneratedCase g = generateCase(c);
  ASSERT_GE(g.subdomains.size(), 2u);
  const SubdomainDef& root = g.subdomains[0];  // the tank's walls, and its buffer around the box's hole
  ASSERT_FALSE(root.interfaces.empty());
  ASSERT_GT(root.particles.nBound, 0u);
  using F = Features<KernelType::Wendland, ViscoType::Artificial, DensityDiffusionType::Fourtakas, true>;
  compareLanes<F>(root);
  using G = Features<KernelType::Cubic, ViscoType::Laminar, DensityDiffusionType::Molteni, false>;
  compareLanes<G>(root);
}

// Which subdomains take lanes: those of a variable-resolution case up to kLanesMaxParticles fluid
// particles as generated (the GPU's small ones), never a single-resolution case; the choice is the
// generated case's, so a restart (which generates the case again) makes it again.
TEST(InteractionLanes, SmallVariableResolutionSubdomainsTakeLanes) {
  const CaseDef c = readCaseXml(test::sourcePath("examples/vres2d/vres_tank2d.xml"));
  const GeneratedCase g = generateCase(c);
  for (const SubdomainDef& sd : g.subdomains) {
    ASSERT_LE(sd.particles.nFluid(), kLanesMaxParticles);
    EXPECT_EQ(solverOptionsFor(c, sd).lanes, kInteractionLanes) << sd.index;
  }
  CaseDef single = c;
  single.vres = VresDef{};
  const GeneratedCase u = generateCase(single);
  ASSERT_EQ(u.subdomains.size(), 1u);
  EXPECT_EQ(solverOptionsFor(single, u.root()).lanes, 1);
  // A large subdomain (the 3D periodic box's, 5.5e5 particles and up) keeps one thread per particle.
  SubdomainDef big = g.subdomains[0];
  big.particles.pos.resize(kLanesMaxParticles + big.particles.nBound + 1);
  EXPECT_EQ(solverOptionsFor(c, big).lanes, 1);
}

}  // namespace
}  // namespace vrsph
