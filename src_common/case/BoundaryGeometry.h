// Geometry the boundary conditions derive from the case and its particles: the mDBC ghost offsets
// of the boundary particles (from the drawing commands: box faces, solid boxes, cylinders, spheres),
// the open-boundary zones and the bodies whose forces are written.
#pragma once
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "case/ParticleSet.h"
#include "core/BoundarySetup.h"
#include "physics/SimParams.h"

namespace vrsph {

/// Offset from each boundary particle to its ghost node, the mirror of the particle across the
/// wall surface. The surface lies dp/2 beyond the innermost particle layer of a face-drawn box
/// (per mk and normal direction, so that several drawn layers share it), dp/2 beyond a solid box's
/// outermost particle layer on each side the fluid wets (through the nearest such side), and
/// on the drawn radius of a cylinder or sphere. A face-drawn wall's particle behind the surfaces of
/// two or three drawn faces (near an edge or corner) is mirrored through that edge or corner, its
/// closest surface point. With <normals><geometryfile>, the file's surface decides instead wherever
/// it is within distanceh * h (case/GeometryFileNormals.h). Particles no command explains (fillbox walls) get
/// no ghost (they keep rho0); their number is reported in `warnings`, as is every face-drawn wall thinner
/// than the kernel support.
std::vector<Real3> boundaryGhosts(const CaseDef& def, const ParticleSet& ps, const SimParams& p,
                                  std::vector<std::string>& warnings);

/// The <inout> zones, from the fluid particles of each zone's mkfluid. Throws CaseError.
std::vector<OpenZoneSpec> buildOpenZones(const CaseDef& def, const ParticleSet& ps, const SimParams& p);

/// The <forces> bodies: their mk and moment centre (the centroid when not given). Throws CaseError.
std::vector<BodySpec> buildBodies(const CaseDef& def, const ParticleSet& ps);

}  // namespace vrsph
