// Particle output at the case's output times: one file per subdomain and time (VTK .vtp when
// built with VTK, VRSPH's own .vrs snapshot otherwise) and a .pvd collection for ParaView.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/Diagnostics.h"
#include "core/Subdomain.h"
#include "io/PvdCollection.h"

namespace vrsph {

class FrameOutput {
 public:
  FrameOutput(std::string outDir, double timeOut);

  /// Output is due when t has reached the next output time (index * TimeOut, no float sums).
  bool due(double t) const { return t >= timeOut_ * static_cast<double>(nextIndex_) * (1 - 1e-12); }
  /// Writes every subdomain's particles as frame nextIndex and advances the index.
  void write(const std::vector<Subdomain*>& sds, double t, std::int64_t step);

  int nextIndex() const { return nextIndex_; }
  void setNextIndex(int i) { nextIndex_ = i; }
  int framesWritten() const { return written_; }
  /// Continue an existing collection after a restart (entries later than t are dropped).
  void resumeCollection(double t);
  bool vtk() const { return vtk_; }

 private:
  std::string dir_;
  double timeOut_;
  int nextIndex_ = 0;
  int written_ = 0;
  bool vtk_;
  PvdCollection pvd_;
  Diagnostics diag_;
};

}  // namespace vrsph
