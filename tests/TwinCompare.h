// Test helper for the GPU-vs-CPU twin tests: the largest difference of two snapshots of the same
// particles (matched by id), in the units the numerics work at.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <unordered_map>

#include "FieldPrecision.h"
#include "case/ParticleSet.h"
#include "core/SnapshotData.h"
#include "physics/SimParams.h"

namespace vrsph::test {

/// The twin tests' bound on Divergence::worst(), and the share of it that RoundingGrowth lets a
/// one-ulp start grow to; tests/test_gpu_backend.cpp's header says why, for each precision.
inline constexpr double kTwinTol = kUlpScale > 1 ? 1e-3 : 1e-9;
inline constexpr double kGrowthShare = kUlpScale > 1 ? 0.05 : 1e-3;

/// Field differences in units of dp, c0 and rho0; particles of a not found in b (or of another
/// type there) are counted as unmatched.
struct Divergence {
  double pos = 0, vel = 0, rho = 0;
  std::size_t unmatched = 0;
  double worst() const { return std::max(pos, std::max(vel, rho)); }
};

inline Divergence compareSnapshots(const SnapshotData& a, const SnapshotData& b, const SimParams& p) {
  std::unordered_map<ParticleId, std::size_t> at;
  for (std::size_t i = 0; i < b.size(); ++i) at[b.id[i]] = i;
  Divergence d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id[i]);
    if (it == at.end() || b.type[it->second] != a.type[i]) {
      ++d.unmatched;
      continue;
    }
    const std::size_t j = it->second;
    d.pos = std::max(d.pos, double(norm(a.pos[i] - b.pos[j])) / p.dp);
    d.vel = std::max(d.vel, double(norm(a.vel[i] - b.vel[j])) / p.c0);
    d.rho = std::max(d.rho, std::fabs(double(a.rho[i] - b.rho[j])) / p.rho0);
  }
  return d;
}

/// The one-ulp start of the RoundingGrowth tests: every fluid particle's position moved by one ulp
/// of real (x and z) and its density by one ulp of freal, the precision the fields are rounded to
/// (in the mixed build a position ulp of double vanishes in the float offsets).
inline void perturbOneUlp(ParticleSet& s) {
  for (std::size_t i = s.nBound; i < s.size(); ++i) {
    s.pos[i].x = std::nextafter(s.pos[i].x, real(1e30));
    s.pos[i].z = std::nextafter(s.pos[i].z, real(1e30));
    s.rho[i] = real(std::nextafter(freal(s.rho[i]), freal(1e30)));
  }
}

}  // namespace vrsph::test
