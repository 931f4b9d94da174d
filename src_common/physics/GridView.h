// The cell-linked list as both backends see it: particles sorted by cell, cellStart[c] the first
// particle of cell c (cellStart has ncell + 1 entries). forEachNeighbour is the one neighbour loop
// of the project; periodic axes wrap by cell with a position shift, never per pair.
#pragma once
#include "physics/HostDevice.h"
#include "physics/Real3.h"

namespace vrsph {

struct GridView {
  const int* cellStart = nullptr;
  const Real3* pos = nullptr;  // positions in cell order
  int nc[3] = {1, 1, 1};
  Real3 origin;                 // domain minimum
  real invCell[3] = {0, 0, 0};  // 1 / cell size per axis
  real period[3] = {0, 0, 0};   // domain length on periodic axes, 0 elsewhere
  freal support2 = 0;           // (kernel support)^2
  real cell[3] = {0, 0, 0};     // cell size per axis
  real trim2 = 0;               // (support + slack)^2: rows and row ends beyond it are not scanned
  int reach = 1;                // cells scanned on each side: cells are >= support / reach

  VRSPH_HD int cellCoord(real x, int axis) const {
    int c = static_cast<int>((x - component(origin, axis)) * invCell[axis]);
    c = c < 0 ? 0 : c;
    return c >= nc[axis] ? nc[axis] - 1 : c;
  }
  VRSPH_HD int cellOf(Real3 p) const {
    return (cellCoord(p.z, 2) * nc[1] + cellCoord(p.y, 1)) * nc[0] + cellCoord(p.x, 0);
  }
  VRSPH_HD int cellCount() const { return nc[0] * nc[1] * nc[2]; }
};

/// Distance across axis d from a point at offset f inside its cell (of size cell) to the cell dc
/// cells away: to its near face, 0 for the point's own cell.
VRSPH_HD float boxGap(int dc, float f, float cell) {
  const float e = dc > 0 ? dc * cell - f : (dc < 0 ? f - (dc + 1) * cell : 0.0f);
  return e > 0 ? e : 0.0f;
}

VRSPH_HD float sq(float x) {
  return x * x;
}

/// Calls f(j, rab, r2) for the particles j in [begin, end) within the support of paShift. The
/// offset is taken between real positions and then rounded to freal (physics/Real3.h).
/// On the GPU the next candidate's position is loaded before the current one's pair is evaluated,
/// so that its memory latency overlaps the pair's arithmetic instead of following it (a thread's
/// loop is a chain of dependent loads: in a small subdomain, with few warps per SM, that chain is
/// the kernel's time). The host's out-of-order core does that by itself, and the explicit carry
/// cost it 4% of the interaction (docs/results/cost-when-off.md): it loads each position where
/// it is used. Either way the candidates and their order are the same.
/// With kLanes > 1 only the candidates begin + lane, begin + lane + kLanes, ... (one lane's share
/// of a group of kLanes that splits a point's neighbours, forEachNeighbour); with kDealt, all of
/// them, each with its lane: f(j, rab, r2, lane) (the host's way of summing the lanes' shares).
template <int kLanes = 1, bool kDealt = false, class F>
VRSPH_HD void scanRange(const GridView& g, int begin, int end, Real3 paShift, F& f, int lane = 0) {
  constexpr int kStride = kDealt ? 1 : kLanes;
  const int first = kStride == 1 ? begin : begin + lane;
  if (first >= end) return;
#ifdef __CUDA_ARCH__
  Real3 pj = g.pos[first];
#endif
  int dealt = 0;
  for (int j = first; j < end; j += kStride) {
#ifdef __CUDA_ARCH__
    const Real3 next = j + kStride < end ? g.pos[j + kStride] : pj;
#else
    const Real3 pj = g.pos[j];
#endif
    const Freal3 rab = toFreal3(paShift - pj);
    const freal r2 = norm2(rab);
    if constexpr (kDealt) {
      if (r2 < g.support2) f(j, rab, r2, dealt);
      if (++dealt == kLanes) dealt = 0;
    } else {
      if (r2 < g.support2) f(j, rab, r2);
    }
#ifdef __CUDA_ARCH__
    pj = next;
#endif
  }
}

/// Calls f(j, rab, r2) for every particle j of the grid within the support of point pa
/// (j == self included when pa is one of the grid's particles; the pair terms vanish at r = 0).
/// With kLanes > 1, for lane's share of them only: each row's candidates are dealt out in turn to
/// kLanes lanes, so that a group of GPU threads can split one point's neighbours and sum their
/// shares in a fixed tree (combineLanes, physics/PointInterpolation.h); the lanes' calls together
/// visit what one call with kLanes = 1 visits. With kDealt, one call visits them all and tells f
/// each one's lane (f(j, rab, r2, lane); lane is not read).
template <int kLanes = 1, bool kDealt = false, class F>
VRSPH_HD void forEachNeighbour(const GridView& g, Real3 pa, F&& f, int lane = 0) {
  const int c[3] = {g.cellCoord(pa.x, 0), g.cellCoord(pa.y, 1), g.cellCoord(pa.z, 2)};
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    // Periodic axes have at least 2 reach + 1 cells (the generator checks), so one wrap suffices.
    const bool wrap = g.period[d] > 0 && g.nc[d] > 1;
    lo[d] = wrap ? -g.reach : (c[d] < g.reach ? -c[d] : -g.reach);
    hi[d] = wrap ? g.reach : (g.nc[d] - 1 - c[d] < g.reach ? g.nc[d] - 1 - c[d] : g.reach);
  }
  // Offset of pa inside its cell (outside [0, cell) only for a point beyond the grid, whose edge
  // cell extends to infinity: the gaps below stay lower bounds, and the own cell is never dropped).
  // In float: the trim only drops cells wholly beyond trim2, which has a slack of 1% of the support
  // over float rounding, so the neighbours found (and their order) are those of an untrimmed scan.
  const float fx = float((pa.x - g.origin.x) - c[0] * g.cell[0]),
              fy = float((pa.y - g.origin.y) - c[1] * g.cell[1]),
              fz = float((pa.z - g.origin.z) - c[2] * g.cell[2]);
  const float cellX = float(g.cell[0]), cellY = float(g.cell[1]), cellZ = float(g.cell[2]),
              trim2 = float(g.trim2);
  for (int dz = lo[2]; dz <= hi[2]; ++dz) {
    int cz = c[2] + dz, wz = 0;  // wz: periodic image, -1, 0 or 1 periods along z
    if (cz < 0) cz += g.nc[2], wz = -1;
    if (cz >= g.nc[2]) cz -= g.nc[2], wz = 1;
    const float ez = boxGap(dz, fz, cellZ);
    for (int dy = lo[1]; dy <= hi[1]; ++dy) {
      int cy = c[1] + dy, wy = 0;
      if (cy < 0) cy += g.nc[1], wy = -1;
      if (cy >= g.nc[1]) cy -= g.nc[1], wy = 1;
      const float ey = boxGap(dy, fy, cellY);
      // The row lies at least sqrt(ey^2 + ez^2) from pa: skip it when that is beyond the support,
      // else drop its end cells that are (in 3D a third of the 5x5x5 block's cells go). Squares
      // only: a square root per row costs the CPU more than the candidates it saves.
      const float e2 = ey * ey + ez * ez;
      if (e2 >= trim2) continue;
      int d0 = lo[0], d1 = hi[0];
      while (d0 < 0 && sq(boxGap(d0, fx, cellX)) + e2 >= trim2) ++d0;
      while (d1 > 0 && sq(boxGap(d1, fx, cellX)) + e2 >= trim2) --d1;
      const int x0 = c[0] + d0, x1 = c[0] + d1;
      // wy * period is exactly -period, 0 or period: the same shifts as adding them.
      const Real3 paRow = make3(pa.x, pa.y - wy * g.period[1], pa.z - wz * g.period[2]);
      const int row = (cz * g.nc[1] + cy) * g.nc[0];
      // The x-neighbours of one row are contiguous in memory: one range, in the same order as cell
      // by cell, unless the row wraps around a periodic x boundary.
      if (x0 >= 0 && x1 < g.nc[0]) {
        scanRange<kLanes, kDealt>(g, g.cellStart[row + x0], g.cellStart[row + x1 + 1], paRow, f, lane);
        continue;
      }
      for (int cx = x0; cx <= x1; ++cx) {
        int wx = cx;
        real sx = 0;
        if (wx < 0) wx += g.nc[0], sx = -g.period[0];
        if (wx >= g.nc[0]) wx -= g.nc[0], sx = g.period[0];
        // b seen from a through the periodic image: rab = pa - (pb + shift)
        scanRange<kLanes, kDealt>(g, g.cellStart[row + wx], g.cellStart[row + wx + 1],
                                  make3(paRow.x - sx, paRow.y, paRow.z), f, lane);
      }
    }
  }
}

}  // namespace vrsph
