// Shepard-corrected SPH interpolation of the fluid's velocity, pressure and density at the probe
// points of a case (<special><probes>), on the host and independent of the backend.
#pragma once
#include <string>
#include <vector>

#include "case/ProbeDef.h"
#include "core/SnapshotData.h"
#include "physics/PhysicsOptions.h"
#include "physics/SimParams.h"

namespace vrsph {

class ProbeSampler {
 public:
  /// One sample point: probe `probe` (index into the ProbesDef), `index` along its line.
  struct Point {
    int probe = 0;
    int index = 0;
    Real3 pos;
  };
  /// Interpolated fields at one point; NaN (all but shepard) where shepard < kMinShepard.
  struct Value {
    real vx = 0, vy = 0, vz = 0, p = 0, rho = 0;
    real shepard = 0;  // sum_j V_j W: about 1 inside the fluid, 0 far outside it
  };
  /// Below this kernel sum the point is out of the fluid and the ratio would be noise.
  static constexpr real kMinShepard = real(0.1);

  ProbeSampler(const ProbesDef& def, const SimParams& params, KernelType kernel);

  /// Every sample point, probe by probe, evenly spaced from p1 to p2 along lines.
  const std::vector<Point>& points() const { return points_; }
  /// Whether a particle at x can reach a sample point: inside the box of some probe's points
  /// grown by the support (y ignored in 2D). sample() looks at those particles only, so a caller
  /// may pass just them.
  bool near(Real3 x) const;
  /// f(x) = sum_j f_j V_j W(x - x_j) / sum_j V_j W over the fluid particles (type 1) of snap,
  /// V_j = massFluid / rho_j; p from snap.press (the EOS pressure). One value per point().
  std::vector<Value> sample(const SnapshotData& snap) const;

  /// The probes.csv header and one row per point: time with 15 digits (CsvLog::resume compares
  /// it with the restart time), the rest with "%.9g", "nan" outside the fluid.
  static const char* csvHeader();
  /// only: when given, the rows of the points n with only[n] != 0 alone.
  std::string csvRows(double time, const std::vector<Value>& values,
                      const std::vector<char>* only = nullptr) const;

 private:
  template <KernelType K>
  std::vector<Value> sampleWith(const SnapshotData& snap) const;

  ProbesDef def_;
  SimParams params_;
  KernelType kernel_;
  std::vector<Point> points_;
  std::vector<Real3> boxLo_, boxHi_;  // per probe
};

}  // namespace vrsph
