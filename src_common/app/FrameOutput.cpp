#include "app/FrameOutput.h"

#include <cstdio>
#include <filesystem>

#include "io/SnapshotIO.h"
#include "io/VtkParticleWriter.h"

namespace vrsph {

FrameOutput::FrameOutput(std::string outDir, double timeOut)
    : dir_(std::move(outDir)), timeOut_(timeOut), vtk_(vtkAvailable()), diag_(dir_ + "/diagnostics.csv") {
  std::filesystem::create_directories(dir_ + "/particles");
}

void FrameOutput::write(const std::vector<Subdomain*>& sds, double t, std::int64_t step) {
  for (Subdomain* s : sds) {
    char name[64];
    std::snprintf(name, sizeof name, "particles/parts_sd%d_%05d.%s", s->index(), nextIndex_,
                  vtk_ ? "vtp" : "vrs");
    const SnapshotData snap = s->snapshot(t, step);
    diag_.add(snap, s->params().massFluid);
    if (vtk_) {
      writeVtkParticles(dir_ + "/" + name, snap);
      pvd_.add(t, s->index(), name);
    } else {
      writeSnapshot(dir_ + "/" + name, snap);
    }
  }
  if (vtk_) pvd_.write(dir_ + "/parts.pvd");
  ++nextIndex_;
  ++written_;
}

void FrameOutput::resumeCollection(double t) {
  diag_.resume(t);
  const std::string path = dir_ + "/parts.pvd";
  if (vtk_ && std::filesystem::exists(path)) {
    pvd_ = PvdCollection::read(path);
    pvd_.truncateAfter(t);
  }
}

}  // namespace vrsph
