// Open boundaries (inlet / outlet) as buffer zones of fluid-array particles (Tafuni et al. 2018):
// a buffer particle moves with its velocity but takes no forces; its velocity and density are
// imposed or extrapolated from the fluid at its mirror point across the zone's interface. A buffer
// particle that crosses the interface becomes fluid and a new one appears one buffer length behind
// it; fluid that enters a zone becomes buffer; buffer that leaves the outer edge is removed.
// Variable-resolution coupling reuses the same buffer with interpolated instead of imposed values.
#pragma once
#include <cstdint>

#include "physics/PointInterpolation.h"

namespace vrsph {

enum OpenValueMode : int { kOpenImposed = 0, kOpenExtrapolated = 2 };

/// One zone as the physics sees it. The buffer is { x : plane - length <= x.n < plane } within the
/// lateral box [lo, hi] (axis-aligned normal: the box's bounds along the normal are not used).
struct OpenZone {
  Real3 normal;     // unit, axis-aligned, from the buffer into the fluid
  real plane = 0;   // the interface: x . normal = plane
  real length = 0;  // buffer thickness along the normal (a whole number of dp: keeps the lattice)
  Real3 lo, hi;     // lateral extent
  int velocityMode = kOpenImposed;
  real velocity = 0;  // imposed normal velocity at the current time
  int rhoMode = kOpenExtrapolated;
  real rhoImposed = 0;
  // Non-reflecting (Riemann) zone: the characteristic entering the fluid, u.n + c0 (rho/rho0 - 1),
  // takes its value from the imposed state (velocity, rhoImposed); the one leaving it is
  // extrapolated from the fluid. Acoustic waves then pass out instead of ringing between the ends.
  int nonReflecting = 0;
};

/// Depth of x inside the buffer, measured from the interface (> 0 on the buffer side).
VRSPH_HD real zoneDepth(const OpenZone& z, Real3 x) {
  return z.plane - dot(x, z.normal);
}

VRSPH_HD bool inZoneLateral(const OpenZone& z, Real3 x) {
  for (int a = 0; a < 3; ++a) {
    if (component(z.normal, a) != 0) continue;
    const real c = component(x, a);
    if (c < component(z.lo, a) || c > component(z.hi, a)) return false;
  }
  return true;
}

/// Zone number (1-based) whose buffer holds x, or 0.
VRSPH_HD int zoneContaining(const OpenZone* zones, int n, Real3 x) {
  for (int k = 0; k < n; ++k) {
    const real d = zoneDepth(zones[k], x);
    if (d > 0 && d <= zones[k].length && inZoneLateral(zones[k], x)) return k + 1;
  }
  return 0;
}

/// What happens to a particle at the end of a step.
enum ZoneEvent : int { kZoneStay = 0, kZoneToFluid = 1, kZoneToBuffer = 2, kZoneRemove = 3 };

/// The event for a particle of zone `zone` (0: fluid) at x; *next is its zone afterwards. A buffer
/// particle that becomes fluid leaves a new buffer particle at x - length n (kZoneToFluid).
VRSPH_HD int zoneTransition(const OpenZone* zones, int n, int zone, Real3 x, int* next) {
  *next = zone;
  if (zone == 0) {
    const int k = zoneContaining(zones, n, x);
    if (k == 0) return kZoneStay;
    *next = k;
    return kZoneToBuffer;
  }
  const OpenZone& z = zones[zone - 1];
  const real d = zoneDepth(z, x);
  if (d <= 0) {
    *next = 0;
    return kZoneToFluid;
  }
  return d > z.length ? kZoneRemove : kZoneStay;
}

/// Where the new buffer particle appears when a particle at x leaves zone z into the fluid: one
/// buffer length behind it, so the buffer's lattice is kept.
VRSPH_HD Real3 zoneSpawnPosition(const OpenZone& z, Real3 x) {
  return x - z.length * z.normal;
}

/// Velocity and density of a buffer particle at x: imposed, or extrapolated linearly from the
/// fluid (zone 0 only) at the mirror point x + 2 d n.
template <KernelType K>
VRSPH_HD void openBufferState(const OpenZone& z, const GridView& g, const freal* rho, const Freal3* vel,
                              const std::uint8_t* zone, const SimParams& p, Real3 x, Freal3& velOut,
                              freal& rhoOut) {
  // Worked out in real, as the sample is (physics/PointInterpolation.h); stored as freal.
  const bool needSample =
      z.nonReflecting || z.velocityMode == kOpenExtrapolated || z.rhoMode == kOpenExtrapolated;
  PointSample s;
  const Real3 toGhost = 2 * zoneDepth(z, x) * z.normal;
  if (needSample) s = samplePoint<K>(g, rho, vel, p, x + toGhost, zone);
  const bool have = s.order >= 0;
  if (z.nonReflecting) {
    if (!have) return;
    const Real3 ve = s.velAt(-toGhost);
    const real une = dot(ve, z.normal);
    const real out = une - p.c0 * (s.rhoAt(-toGhost) / p.rho0 - 1);   // leaves the fluid
    const real in = z.velocity + p.c0 * (z.rhoImposed / p.rho0 - 1);  // enters it
    const real un = real(0.5) * (in + out);
    const Real3 tangential = z.velocityMode == kOpenImposed ? Real3{} : ve - une * z.normal;
    velOut = toFreal3(un * z.normal + tangential);
    rhoOut = freal(p.rho0 * (1 + (in - out) / (2 * p.c0)));
    return;
  }
  if (z.velocityMode == kOpenImposed)
    velOut = toFreal3(z.velocity * z.normal);
  else if (have)
    velOut = toFreal3(s.velAt(-toGhost));
  if (z.rhoMode == kOpenImposed)
    rhoOut = freal(z.rhoImposed);
  else if (have)
    rhoOut = freal(s.rhoAt(-toGhost));
}

}  // namespace vrsph
