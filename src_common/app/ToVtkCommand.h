// `vrsph tovtk OUT`: turns a run's own binary snapshots (written where VTK is not available, as on
// the GPU machine) into .vtp files and a parts.pvd collection for ParaView.
#pragma once
#include <string>

namespace vrsph {

/// Exit codes: 0 done, 4 I/O error or VTK not built.
int tovtkCommand(const std::string& outDir);

}  // namespace vrsph
