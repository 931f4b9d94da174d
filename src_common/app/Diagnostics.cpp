#include "app/Diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/AtomicFile.h"

namespace vrsph {

namespace {
const char* kHeader = "time,step,subdomain,fluid,ekin,vmax,rhop_min,rhop_max,xmin,xmax,ymin,ymax,zmin,zmax";
}

void Diagnostics::add(const SnapshotData& s, double mass) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double ekin = 0, vmax = 0, rmin = inf, rmax = -inf;
  double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != 1) continue;
    ++n;
    const double v2 = norm2(s.vel[i]);
    ekin += 0.5 * mass * v2;
    vmax = std::max(vmax, v2);
    rmin = std::min(rmin, double(s.rho[i]));
    rmax = std::max(rmax, double(s.rho[i]));
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], double(component(s.pos[i], d)));
      hi[d] = std::max(hi[d], double(component(s.pos[i], d)));
    }
  }
  char row[512];
  const int head = std::snprintf(row, sizeof row, "%.9g,%lld,%d,%zu,%.9g,%.9g", s.time,
                                 static_cast<long long>(s.step), s.subdomain, n, ekin, std::sqrt(vmax));
  // A subdomain without fluid (a box the flow has not reached) has no density or extent: empty
  // fields, not the infinities of an empty minimum.
  if (n > 0)
    std::snprintf(row + head, sizeof row - head, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", rmin, rmax,
                  lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
  else
    std::snprintf(row + head, sizeof row - head, ",,,,,,,,");
  rows_.push_back(row);
  times_.push_back(s.time);
  std::string text = std::string(kHeader) + "\n";
  for (const std::string& r : rows_) text += r + "\n";
  writeTextAtomically(path_, text);
}

void Diagnostics::resume(double t) {
  std::ifstream in(path_);
  std::string line;
  if (!std::getline(in, line)) return;  // no file or empty: nothing to keep
  while (std::getline(in, line)) {
    const double time = std::strtod(line.c_str(), nullptr);
    if (time > t) break;
    rows_.push_back(line);
    times_.push_back(time);
  }
}

}  // namespace vrsph
