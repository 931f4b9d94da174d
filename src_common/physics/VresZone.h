// Where a particle lies relative to the variable-resolution interfaces of its subdomain (fluid,
// buffer, fixed margin, out), the interface normal, and the mass-flux rule that creates buffer
// particles at the buffer's far edge (docs/design.md, variable resolution). Written once for both
// backends.
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "physics/BufferRole.h"
#include "physics/HostDevice.h"
#include "physics/PointInterpolation.h"
#include "physics/Real3.h"
#include "physics/VresBox.h"

namespace vrsph {

/// Signed L-infinity distance of x from the boundary of b, positive on the side away from the
/// subdomain's fluid: 0 < beyond <= width is the buffer, width < beyond <= width + margin the fixed
/// margin, beyond > width + margin outside the subdomain. The flat axis (y) of 2D is ignored.
VRSPH_HD real vresBeyond(const VresBox& b, Real3 x, int dim) {
  real m = b.lo.x - x.x;  // axis 0 is never flat
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    const real xa = component(x, a);
    const real lo = component(b.lo, a) - xa, hi = xa - component(b.hi, a);
    m = lo > m ? lo : m;
    m = hi > m ? hi : m;
  }
  return b.inside > 0 ? m : -m;
}

enum VresKind : int { kVresFluid = 0, kVresBuffer = 1, kVresFixed = 2, kVresOut = 3 };

struct VresPlace {
  int kind = kVresFluid;
  int iface = -1;   // the deciding interface (-1 for fluid)
  real beyond = 0;  // its vresBeyond (fluid: the largest over the interfaces, <= 0; 0 when none)
};

/// Place of x among the n interfaces b: fluid when no interface has it beyond its boundary, else
/// the interface with the largest beyond decides (ties: the lowest index).
VRSPH_HD VresPlace vresClassify(const VresBox* b, int n, Real3 x, int dim) {
  VresPlace s;
  for (int i = 0; i < n; ++i) {
    const real d = vresBeyond(b[i], x, dim);
    if (i == 0 || d > s.beyond) s.beyond = d, s.iface = i;
  }
  if (n == 0 || s.beyond <= 0) {
    s.iface = -1;
    return s;
  }
  const VresBox& w = b[s.iface];
  s.kind = s.beyond <= w.width ? kVresBuffer : (s.beyond <= w.width + w.margin ? kVresFixed : kVresOut);
  return s;
}

/// Unit normal of the face of b nearest to x in the L-infinity sense (the face whose signed
/// distance decides vresBeyond), pointing from the buffer toward the fluid: into a child's box,
/// out of a hole. Faces are tried in the order x lo, x hi, y lo, ... and the first of equals wins,
/// so corners are deterministic (lowest axis, then its lower face).
VRSPH_HD Real3 vresNormal(const VresBox& b, Real3 x, int dim) {
  real m = b.lo.x - x.x;  // the x lo face first
  int axis = 0;
  real sign = 1;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    const real xa = component(x, a);
    const real lo = component(b.lo, a) - xa, hi = xa - component(b.hi, a);
    if (lo > m) m = lo, axis = a, sign = 1;   // the lower face: into the box is +axis
    if (hi > m) m = hi, axis = a, sign = -1;  // the upper face: into the box is -axis
  }
  Real3 n;
  setComponent(n, axis, b.inside > 0 ? sign : -sign);
  return n;
}

/// shift without its component along the unit normal n: buffer particles move along the
/// interface only, so shifting neither pushes them into the fluid nor out through the far edge.
template <class T>
VRSPH_HD Vec3<T> vresTangential(Vec3<T> shift, Vec3<T> n) {
  return shift - dot(shift, n) * n;
}

/// Mass that crosses an interface point's area in dt into the buffer. Sign convention: n points
/// from the buffer's far edge into the buffer (toward the subdomain's fluid, as vresNormal), so the
/// result is positive for inflow (the partner's fluid moving, relative to the point, toward the
/// fluid region) and negative for outflow. (Written with an outward normal n_out = -n this is the
/// -rho (v - v_point) . n_out form.)
VRSPH_HD real interfaceMassFlux(real rho, Real3 vel, Real3 vPoint, Real3 n, real area, real dt) {
  return rho * dot(vel - vPoint, n) * area * dt;
}

/// The creation rule at one interface point: returns 1 and takes particleMass off the accumulated
/// mass when it has reached particleMass (at most one particle per call, so a large step spawns
/// over the following calls rather than stacking particles at one position), else 0. Outflow debt
/// is clamped at -particleMass: the outflowing particles leave through the far edge and are removed
/// there, so the accumulator only has to remember the one particle that straddles the edge at a
/// point spaced dp; an unbounded debt would hold back creation for as long as the flow had been
/// leaving once it turns back, and leave a void in the buffer.
VRSPH_HD int interfaceSpawn(real& mass, real particleMass) {
  if (mass >= particleMass) {
    mass -= particleMass;
    return 1;
  }
  if (mass < -particleMass) mass = -particleMass;
  return 0;
}

/// Where the particle spawned at interface point x (normal n) appears: half a dp inside the
/// buffer, at the centre of the layer the accumulated mass fills.
VRSPH_HD Real3 interfaceSpawnPosition(Real3 x, Real3 n, real dp) {
  return x + real(0.5) * dp * n;
}

/// Below this Shepard sum a point has left the partner's fluid (DualSPHysics' 0.05): a buffer
/// particle there is removed, and an interface point there counts no inflow.
constexpr real kVresMinShepard = real(0.05);

/// Whether an interpolation at a point found the partner's fluid.
VRSPH_HD bool vresSampleUsable(const PointSample& s) {
  return s.order >= 0 && s.shepard >= kVresMinShepard;
}

/// The share of an interface point's area that the partner's fluid wets. The corrected
/// interpolation gives the fluid's density and velocity at any point that sees fluid at all
/// (Shepard sum >= 0.05), also above a free surface or inside a wall, so without a share every
/// point within a support of the fluid counted a full point's inflow: a thin surge crossing an
/// interface brought in 8% more mass than the dam break holds. The share is a ramp of the smoothed
/// fluid indicator S (samplePoint<K, true>'s wet sum over all the partner's fluid-array particles, its
/// buffers too, since they continue its fluid toward a third subdomain): 0 below S = 1/4, 1 above 3/4, linear
/// between. It is odd about the surface value S = 1/2 (share(S) + share(1 - S) = 1), so across a free
/// surface, or a wall's face, where S falls symmetrically about 1/2, the points' shares add up to the wetted
/// length (area in 3D); inside the fluid it is exactly 1, whatever the lattice's few per cent of Shepard
/// error, so a full interface counts what it always did. A film thinner than about h never reaches S = 3/4
/// and is undercounted.
VRSPH_HD real vresWettedShare(const PointSample& s) {
  const real r = 2 * s.wet - real(0.5);
  return r < 0 ? real(0) : (r > 1 ? real(1) : r);
}

/// What the coupler takes of an interface point's sample: the partner's density and velocity
/// there and the wetted share of the point's area, nothing where the sample found no fluid (a
/// third of a PointSample, which is what crosses from a device to the host per point and VR).
struct InterfaceSample {
  real rho = 0;
  Real3 vel;
  real share = 0;       // vresWettedShare
  bool usable = false;  // vresSampleUsable; the rest is zero without
};

VRSPH_HD InterfaceSample interfaceSampleOf(const PointSample& s) {
  InterfaceSample o;
  if (!vresSampleUsable(s)) return o;
  o.rho = s.value[0];
  o.vel = s.vel();
  o.share = vresWettedShare(s);
  o.usable = true;
  return o;
}

/// The refill of a buffer particle whose subdomain is at its own mid-step (local time stepping: a
/// coarse predictor meets a finer level's step end). The symplectic corrector rebuilds the step
/// from the stored start values with the buffer's zero rates, so those take the sample too, and the
/// step ends with v = the mid-step sample and x = x^n + dt v (the midpoint rule); written to the
/// predicted values alone the refill would be lost at COR. Nothing is removed at a mid-step (the
/// stored start arrays are not compacted there): a particle whose sample fails keeps its values
/// until the fill at its step end decides.
VRSPH_HD void vresRefillMidStep(const PointSample& s, real w, Freal3& vel, freal& rho, Freal3& velStart,
                                freal& rhoStart);

/// A buffer particle's refill from its partner's sample, a share w of the way from its present
/// values to the sample's: w = 1 takes the sample; w < 1 is the linear interpolation in time
/// toward a partner ahead of the buffer (VResMidStepRefill, docs/design.md "Refill at every half
/// step"). False when the particle is to be removed (then nothing is written).
VRSPH_HD bool vresRefill(const PointSample& s, real w, Freal3& vel, freal& rho) {
  if (!vresSampleUsable(s)) return false;
  if (w == 1) {
    vel = toFreal3(s.vel());
    rho = freal(s.value[0]);
  } else {
    const Real3 v = toReal3(vel);
    vel = toFreal3(v + w * (s.vel() - v));
    rho = freal(real(rho) + w * (s.value[0] - real(rho)));
  }
  return true;
}

VRSPH_HD void vresRefillMidStep(const PointSample& s, real w, Freal3& vel, freal& rho, Freal3& velStart,
                                freal& rhoStart) {
  if (vresRefill(s, w, vel, rho)) velStart = vel, rhoStart = rho;
}

/// Whether the margin of interface b may take Shepard's values: no fluid particle's support (radius
/// `support`) reaches past the buffer (to rounding: buffsizeh 2 is a support exactly).
VRSPH_HD bool vresShepardMargin(const VresBox& b, real support) {
  return b.width >= support * (1 - real(1e-9));
}

/// The partner's sample that refills the buffer or margin particle of role `role` at x: in the
/// buffer, of the case's order (VResOrder: 2 quadratic, 1 first-order corrected, 0 Shepard); in the
/// margin, Shepard's zeroth order when `shepardMargin` (the buffer is at least a kernel support
/// wide, so no fluid particle reaches the margin), else first order: a margin's values only carry
/// its particles along and enter no integrated rate (a buffer particle takes only shifting from the
/// interaction, the walls take no margin donors), and Shepard costs a quarter of the corrected form
/// per neighbour for half of the buffers' particles.
VRSPH_HD int vresBufferOrder(int role, bool shepardMargin, int order) {
  const bool margin = isVresMarginRole(role);
  if (order == 0 || (shepardMargin && margin)) return 0;
  return order == 2 && !margin ? 2 : 1;
}

/// The partner's sample of order kOrder (0 Shepard, 1 first-order corrected) at x as sums over a
/// lane's share of the neighbours (add) and the sample from their total (finish); kWet as
/// samplePoint's (the interface points' fluid indicator). kLanes: the sampling subdomain's lanes
/// (SolverOptions::lanes, physics/LaneSplit.h). A buffer is a thin shell, so its fill (and an
/// interface's sampling) is a short list of points with some 40 (2D) to 200 (3D) neighbours each,
/// and in a small subdomain one GPU thread per point leaves the card waiting on one chain of loads
/// per point (docs/results/vres.md, "Cost of the coupling (GPU)"). The host sums the same shares in
/// the same tree, so both backends give the same bits.
template <KernelType K, int kOrder, int kLanes, bool kWet = false>
struct VresLaneSampler {
  static_assert(kOrder == 0 || kOrder == 1, "the quadratic fit is sampled by one thread");
  static_assert(kOrder == 1 || !kWet, "the wet sum is the corrected form's");
  using Sums = std::conditional_t<kOrder == 0, ShepardSums, CorrectedSums>;
  VRSPH_HD static void add(Real3 x, const GridView& g, const freal* rho, const Freal3* vel,
                           const SimParams& partner, const std::uint8_t* donorRole, int lane, Sums& s) {
    if constexpr (kOrder == 0)
      addShepardSums<K, kLanes>(g, rho, vel, partner, x, donorRole, lane, &s);
    else
      addCorrectedSums<K, kWet, kLanes>(g, rho, vel, partner, x, donorRole, 1, lane, &s);
  }
  VRSPH_HD static PointSample finish(const Sums& s, const SimParams& partner) {
    if constexpr (kOrder == 0)
      return shepardSample(s);
    else
      return correctedSample(s, partner);
  }
  /// Every lane's share in one pass, summed in the GPU group's tree (the host's way).
  VRSPH_HD static PointSample sample(Real3 x, const GridView& g, const freal* rho, const Freal3* vel,
                                     const SimParams& partner, const std::uint8_t* donorRole) {
    Sums s[kLanes];
    if constexpr (kOrder == 0)
      addShepardSums<K, kLanes, true>(g, rho, vel, partner, x, donorRole, 0, s);
    else
      addCorrectedSums<K, kWet, kLanes, true>(g, rho, vel, partner, x, donorRole, 1, 0, s);
    combineLanes<kLanes>(s);
    return finish(s[0], partner);
  }
};

/// The partner's sample at x of order kOrder (VResOrder's values); a GPU kernel takes the order
/// as a template argument so that it holds only that order's sums (the quadratic's 10x10 system
/// would otherwise set every thread's register count and stack).
template <KernelType K, int kOrder, int kLanes>
VRSPH_HD PointSample vresSampleOfOrder(Real3 x, const GridView& g, const freal* rho, const Freal3* vel,
                                       const SimParams& partner, const std::uint8_t* donorRole) {
  static_assert(kOrder >= 0 && kOrder <= 2, "VResOrder is 0, 1 or 2");
  if constexpr (kOrder == 2)
    return samplePointQuadratic<K>(g, rho, vel, partner, x, donorRole);
  else
    return VresLaneSampler<K, kOrder, kLanes>::sample(x, g, rho, vel, partner, donorRole);
}

/// An interface point's sample (its density, velocity and wetted share: interfaceSampleOf).
template <KernelType K, int kLanes>
VRSPH_HD PointSample vresInterfaceSample(Real3 x, const GridView& g, const freal* rho, const Freal3* vel,
                                         const SimParams& partner, const std::uint8_t* role) {
  return VresLaneSampler<K, 1, kLanes, true>::sample(x, g, rho, vel, partner, role);
}

/// The sample of a buffer or margin particle (the order vresBufferOrder gives).
template <KernelType K, int kLanes>
VRSPH_HD PointSample vresBufferSample(int role, bool shepardMargin, int order, Real3 x, const GridView& g,
                                      const freal* rho, const Freal3* vel, const SimParams& partner,
                                      const std::uint8_t* donorRole) {
  switch (vresBufferOrder(role, shepardMargin, order)) {
    case 0:
      return vresSampleOfOrder<K, 0, kLanes>(x, g, rho, vel, partner, donorRole);
    case 2:
      return vresSampleOfOrder<K, 2, kLanes>(x, g, rho, vel, partner, donorRole);
    default:
      return vresSampleOfOrder<K, 1, kLanes>(x, g, rho, vel, partner, donorRole);
  }
}

/// The shifting displacement d of a particle of role `role` at x (the step's start): a buffer
/// particle of interface j is shifted along that interface only; any other particle as it is.
VRSPH_HD Freal3 vresShift(const VresBox* b, int role, Real3 x, int dim, Freal3 d) {
  if (!isVresRole(role)) return d;
  return vresTangential(d, toFreal3(vresNormal(b[vresInterfaceOf(role)], x, dim)));
}

/// What a step end does to a fluid-array particle against its subdomain's interfaces.
enum VresEvent : int { kVresStay = 0, kVresToBuffer = 1, kVresToFluid = 2, kVresRemove = 3 };

struct VresTransition {
  int event = kVresStay;
  int iface = -1;  // the interface the event is counted at (the one left, else the one entered)
  int role = 0;    // the particle's role afterwards (physics/BufferRole.h)
};

/// The role of place at (fluid, a buffer or a margin).
VRSPH_HD int vresRoleOf(const VresPlace& at) {
  if (at.kind == kVresFluid) return 0;
  return (at.kind == kVresFixed ? kVresMarginRole : kVresRole) + at.iface;
}

/// The step-end rule of a particle of role `role` (not an open-boundary one) at x: past a
/// margin's far edge it is removed, else it takes the role of the place it is in. Moving between
/// an interface's buffer and its margin is no event.
VRSPH_HD VresTransition vresTransition(const VresBox* b, int n, int role, Real3 x, int dim) {
  const VresPlace at = vresClassify(b, n, x, dim);
  VresTransition t;
  t.role = role;
  if (at.kind == kVresOut) {
    t.event = kVresRemove;
    t.iface = at.iface;
    return t;
  }
  t.role = vresRoleOf(at);
  const int was = role == 0 ? -1 : vresInterfaceOf(role);
  if (t.role == role || (t.role != 0 && was == at.iface)) return t;
  t.event = t.role == 0 ? kVresToFluid : kVresToBuffer;
  t.iface = role == 0 ? at.iface : was;
  return t;
}

/// The roles of a subdomain's particles at the start: each not in an open-boundary zone is fluid
/// or a buffer particle of the interface it lies beyond (margins included).
inline void vresAssignRoles(const VresBox* b, int n, int dim, const Real3* pos, std::uint8_t* role,
                            std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (isOpenRole(role[i])) continue;
    const VresPlace at = vresClassify(b, n, pos[i], dim);
    role[i] = static_cast<std::uint8_t>(vresRoleOf(at));
  }
}

}  // namespace vrsph
