// A subdomain's fluid as a partner reads it for variable-resolution coupling: the cell grid
// current for its positions and the fields, on the backend where they live (host pointers on the
// CPU, device pointers on the GPU), with the partner's own constants (h, mass, kernel).
#pragma once
#include <cstdint>

#include "physics/GridView.h"
#include "physics/PhysicsOptions.h"
#include "physics/SimParams.h"

namespace vrsph {

struct CouplingSource {
  GridView grid;  // fluid-array particles in cell order (buffers included, filtered by role)
  const freal* rho = nullptr;
  const Freal3* vel = nullptr;
  const std::uint8_t* role = nullptr;  // physics/BufferRole.h; only role 0 particles are donors
  SimParams params;
  KernelType kernel = KernelType::Wendland;
};

/// A backend's view of its fluid arrays (pointers where they live) on its grid geometry.
inline CouplingSource couplingSourceOf(const GridView& geometry, const int* cellStart, const Real3* pos,
                                       const freal* rho, const Freal3* vel, const std::uint8_t* role,
                                       const SimParams& params, KernelType kernel) {
  CouplingSource s;
  s.grid = geometry;
  s.grid.cellStart = cellStart;
  s.grid.pos = pos;
  s.rho = rho;
  s.vel = vel;
  s.role = role;
  s.params = params;
  s.kernel = kernel;
  return s;
}

}  // namespace vrsph
