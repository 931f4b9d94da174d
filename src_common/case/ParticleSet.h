// Particles as generated from a case, on the host, before a backend takes them.
// Boundary particles come first, then fluid: the solvers keep the two ranges apart.
#pragma once
#include <cstdint>
#include <vector>

#include "physics/ParticleId.h"
#include "physics/Real3.h"

namespace vrsph {

/// Buffer: a fluid-array particle inside an open-boundary zone (snapshots and VTK only; the case
/// generates Bound and Fluid).
enum class ParticleType : std::uint8_t { Bound = 0, Fluid = 1, Buffer = 2 };

struct ParticleSet {
  std::vector<Real3> pos;
  std::vector<Real3> vel;
  std::vector<real> rho;
  std::vector<std::int32_t> mk;
  std::vector<ParticleId> id;
  std::vector<Real3> ghost;  // mDBC only: boundary particle -> its ghost node (nBound entries)
  std::size_t nBound = 0;    // particles [0, nBound) are boundary, [nBound, size) fluid

  std::size_t size() const { return pos.size(); }
  std::size_t nFluid() const { return pos.size() - nBound; }
  ParticleType type(std::size_t i) const { return i < nBound ? ParticleType::Bound : ParticleType::Fluid; }
};

}  // namespace vrsph
