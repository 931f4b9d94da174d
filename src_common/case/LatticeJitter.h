// A disordered start: every fluid particle of a generated case moved off its lattice site.
#pragma once
#include <cstdint>

#include "case/GeneratedCase.h"

namespace vrsph {

/// Moves every fluid particle of every subdomain by a uniform random offset of up to `fraction`
/// of its subdomain's dp along each axis of the case's plane or space, from the seeded generator
/// (the same start every run of the same seed). A perfect lattice is symmetric, and a symmetric
/// start can keep errors cancelling that any rounding would let grow; jittered, a run is the
/// generic one. `vrsph run --jitter` (the stability suite's disordered starts) and the tests use it.
void jitterFluid(GeneratedCase& g, double fraction, std::uint32_t seed);

}  // namespace vrsph
