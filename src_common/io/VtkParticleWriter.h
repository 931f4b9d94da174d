// Particle output for ParaView: one .vtp (VTK XML PolyData) per subdomain and output time.
#pragma once
#include <string>

#include "core/SnapshotData.h"

namespace vrsph {

// Whether this build can write VTK files (VTK was found at configure time).
bool vtkAvailable();

// Writes data to path (atomically) as a .vtp: points = pos, one vertex cell per point, point
// arrays Vel, Rhop, Press, Type (uint8), Mk (int32), Idp (uint64), Subdomain (int32), and field
// data TimeValue; binary appended data, zlib-compressed. Throws std::runtime_error on failure,
// and always in a build without VTK.
void writeVtkParticles(const std::string& path, const SnapshotData& data);

}  // namespace vrsph
