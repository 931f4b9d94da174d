// Turns a CaseDef into particles on a cubic lattice and derives the solver constants, following
// the DualSPHysics (GenCase) rules so that its cases give the same particles and constants.
#pragma once
#include <cstddef>
#include <cstdint>

#include "case/CaseDef.h"
#include "case/CaseError.h"
#include "case/GeneratedCase.h"

namespace vrsph {

/// Host bytes one particle is assumed to cost across the solver's arrays (state, predictor
/// copies, derivatives, cell indices, output staging), used to refuse cases that cannot fit.
std::size_t estimateBytesPerParticle();

/// Number of lattice nodes of the definition box: pointmin + (i,j,k) dp inside [pointmin, pointmax].
std::uint64_t latticeNodeCount(const CaseDef& def);

/// Draws the geometry commands in file order, emits boundary particles then fluid particles (each in
/// lattice order, x fastest, ids 0..N-1), sets initial density and velocity, and derives h, c0, B,
/// masses and the simulation domain. Throws CaseError pointing at the command or element at fault.
///
/// Initial density (constantsdef rhopgradient): 1 rho0; 3 hydrostatic below the highest fluid
/// particle; 2 hydrostatic below the top fluid node of the particle's own lattice column. Boundary
/// particles use the depth below the highest fluid particle for 2 and 3 (rho0 above it), so that a
/// tank wall holds the pressure of the water next to it.
GeneratedCase generateCase(const CaseDef& def);

}  // namespace vrsph
