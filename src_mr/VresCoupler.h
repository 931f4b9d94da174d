// The VR phase of variable resolution (docs/design.md): at each VR event, across every interface
// whose two subdomains are at the event's tick, (1) at the subdomain's own step end, the mass
// that flowed into its buffer since its last VR accumulates on the interface points and makes new
// buffer particles, then (2) the buffers take velocity and density from the partner's fluid by
// corrected interpolation. With VResMidStepRefill a buffer whose partner is ahead in time moves
// toward the partner's state linearly in time (docs/design.md, "Refill at every half step").
// Conversions and removals at the interfaces happen in each subdomain's own corrector
// (physics/VresZone.h). The coupler only orders calls to the Subdomain coupling surface, so it runs
// unchanged on any backend that implements it.
#pragma once
#include <cstdint>
#include <vector>

#include "case/GeneratedCase.h"
#include "core/Coupler.h"
#include "core/Subdomain.h"
#include "src_mr/InterfacePoints.h"

namespace vrsph {

class VresCoupler : public Coupler {
 public:
  /// What happened at one interface (subdomain's side) since the start of the run.
  struct InterfaceStats {
    int subdomain = 0, iface = 0, partner = 0;
    std::uint64_t created = 0;  // from the accumulated inflow
    std::uint64_t removed = 0;  // past the far edge, or left the partner's fluid (Shepard)
    std::uint64_t toBuffer = 0, toFluid = 0;
    double massIn = 0, massOut = 0;  // mass that flowed into / out of the buffer through its far edge
    Real3 momentumIn, momentumOut;   // the momentum it carried: sum of |dm| times the partner's velocity
    std::uint64_t sampled = 0, lowered = 0;  // buffer samples, and those below the order asked
  };

  /// At events of a schedule with a VR at every half step (CouplingEvent::everyHalfStep,
  /// VResMidStepRefill) a buffer whose partner is ahead of it in time (a coarser level between its
  /// half-step ends) moves toward the partner's state linearly in time; otherwise it waits for an
  /// event where both sides are at the same tick.
  VresCoupler(std::vector<Subdomain*> subdomains, const GeneratedCase& g);

  /// Fills every buffer from its partner at the present state, the run's start time t0.
  void prime(double t0);
  void couple(const CouplingEvent& e) override;
  std::vector<double> saveState() const override;
  void loadState(const std::vector<double>& s) override;

  /// Wall seconds of the VR calls so far, by part: sampling the interface points, accumulating
  /// their inflow and creating particles, filling the buffers. The backends' coupling calls return
  /// with their device work done, so on the GPU the parts hold their kernels.
  struct Profile {
    double sample = 0, spawn = 0, fill = 0;
  };

  const std::vector<InterfaceStats>& stats() const { return stats_; }
  const Profile& profile() const { return profile_; }
  /// Interface points (where inflow accumulates) of interface k, in stats() order.
  std::size_t pointCount(std::size_t k) const { return ifaces_.at(k).points.size(); }

 private:
  struct Interface {
    int sd = 0, j = 0, partner = 0;
    real dp = 0, particleMass = 0;
    std::vector<InterfacePoint> points;  // on the far edge of buffer and margin
    int pointSet = -1;                   // their handle at the partner (Subdomain::addSamplePoints)
    std::vector<real> mass;              // accumulated inflow per point
  };
  void fill(const CouplingEvent& e);

  std::vector<Subdomain*> sd_;
  std::vector<Interface> ifaces_;
  std::vector<InterfaceStats> stats_;  // one per interface, in ifaces_ order
  std::vector<double> lastTime_;       // per subdomain: its last VR at a step end
  Profile profile_;
};

}  // namespace vrsph
