#include "app/ProbeSampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "physics/Kernels.h"

namespace vrsph {

namespace {

// The fluid binned in cubic cells at least one support wide (counting sort), so that a point's
// neighbours are in its cell and the 26 around it.
class FluidCells {
 public:
  template <class Keep>
  FluidCells(const SnapshotData& s, real support, bool flatY, Keep&& keep) : flatY_(flatY) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.type[i] == 1 && keep(s.pos[i])) fluid_.push_back(i);
    if (fluid_.empty()) return;
    lo_ = hi_ = s.pos[fluid_[0]];
    for (std::size_t i : fluid_) {
      const Real3 p = s.pos[i];
      lo_ = make3(std::min(lo_.x, p.x), std::min(lo_.y, p.y), std::min(lo_.z, p.z));
      hi_ = make3(std::max(hi_.x, p.x), std::max(hi_.y, p.y), std::max(hi_.z, p.z));
    }
    // Scattered fluid (splashes) could ask for far more cells than particles: widen the cells.
    size_ = support;
    while (true) {
      for (int a = 0; a < 3; ++a) n_[a] = cellsAlong(a);
      if (double(n_[0]) * n_[1] * n_[2] <= 8.0 * double(fluid_.size()) + 64) break;
      size_ *= 2;
    }
    const std::size_t cells = std::size_t(n_[0]) * n_[1] * n_[2];
    start_.assign(cells + 1, 0);
    std::vector<std::size_t> cellOf(fluid_.size());
    for (std::size_t k = 0; k < fluid_.size(); ++k) {
      const Real3 p = s.pos[fluid_[k]];
      cellOf[k] = flat(coord(p.x, 0), coord(p.y, 1), coord(p.z, 2));
      ++start_[cellOf[k] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    order_.resize(fluid_.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < fluid_.size(); ++k) order_[fill[cellOf[k]]++] = fluid_[k];
  }

  /// Calls f(j) for every fluid particle j in the cells around x (a superset of those within
  /// the support).
  template <class F>
  void forNear(Real3 x, F&& f) const {
    if (fluid_.empty()) return;
    std::array<int, 3> c0{}, c1{};
    const real xs[3] = {x.x, x.y, x.z};
    for (int a = 0; a < 3; ++a) {
      const real l = a == 0 ? lo_.x : a == 1 ? lo_.y : lo_.z;
      const real u = std::floor((xs[a] - l) / size_);
      if (flatY_ && a == 1) {
        c0[a] = c1[a] = 0;
        continue;
      }
      if (u < -1 || u > n_[a]) return;  // more than a cell outside: no fluid within reach
      c0[a] = std::max(0, int(u) - 1);
      c1[a] = std::min(n_[a] - 1, int(u) + 1);
    }
    for (int k = c0[2]; k <= c1[2]; ++k)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int i = c0[0]; i <= c1[0]; ++i) {
          const std::size_t c = flat(i, j, k);
          for (std::size_t m = start_[c]; m < start_[c + 1]; ++m) f(order_[m]);
        }
  }

 private:
  int cellsAlong(int a) const {
    if (flatY_ && a == 1) return 1;
    const real extent = a == 0 ? hi_.x - lo_.x : a == 1 ? hi_.y - lo_.y : hi_.z - lo_.z;
    return int(std::floor(extent / size_)) + 1;
  }
  int coord(real v, int a) const {
    if (flatY_ && a == 1) return 0;
    const real l = a == 0 ? lo_.x : a == 1 ? lo_.y : lo_.z;
    return std::min(n_[a] - 1, std::max(0, int(std::floor((v - l) / size_))));
  }
  std::size_t flat(int i, int j, int k) const { return (std::size_t(k) * n_[1] + j) * n_[0] + i; }

  bool flatY_;
  Real3 lo_, hi_;
  real size_ = 1;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::size_t> fluid_, order_, start_;
};

}  // namespace

ProbeSampler::ProbeSampler(const ProbesDef& def, const SimParams& params, KernelType kernel)
    : def_(def), params_(params), kernel_(kernel) {
  for (int p = 0; p < int(def_.probes.size()); ++p) {
    const ProbeDef& d = def_.probes[p];
    const int n = d.line ? d.points : 1;
    for (int i = 0; i < n; ++i) {
      const real f = n > 1 ? real(i) / real(n - 1) : real(0);
      points_.push_back(Point{p, i, d.p1 + f * (d.p2 - d.p1)});
    }
    const Real3 a = d.p1, b = d.line ? d.p2 : d.p1;
    const real r = params_.support;
    boxLo_.push_back(make3(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::min(a.z, b.z) - r));
    boxHi_.push_back(make3(std::max(a.x, b.x) + r, std::max(a.y, b.y) + r, std::max(a.z, b.z) + r));
  }
}

bool ProbeSampler::near(Real3 x) const {
  const bool flatY = params_.dim == 2;
  for (std::size_t p = 0; p < boxLo_.size(); ++p) {
    const Real3 lo = boxLo_[p], hi = boxHi_[p];
    if (x.x >= lo.x && x.x <= hi.x && x.z >= lo.z && x.z <= hi.z && (flatY || (x.y >= lo.y && x.y <= hi.y)))
      return true;
  }
  return false;
}

template <KernelType K>
std::vector<ProbeSampler::Value> ProbeSampler::sampleWith(const SnapshotData& s) const {
  // 2D cases lie in the x-z plane: y is ignored, so a probe's y need not match the particles'.
  const bool flatY = params_.dim == 2;
  const FluidCells cells(s, params_.support, flatY, [this](Real3 x) { return near(x); });
  const real nan = std::numeric_limits<real>::quiet_NaN();
  const real h = params_.h, r2max = params_.support * params_.support;
  std::vector<Value> out(points_.size());
  for (std::size_t n = 0; n < points_.size(); ++n) {
    const Real3 x = points_[n].pos;
    real sw = 0, vx = 0, vy = 0, vz = 0, p = 0, rho = 0;
    cells.forNear(x, [&](std::size_t j) {
      const Real3 d = x - s.pos[j];
      const real r2 = d.x * d.x + (flatY ? real(0) : d.y * d.y) + d.z * d.z;
      if (r2 >= r2max) return;
      const real vw = params_.massFluid / s.rho[j] * Kernel<K>::w(std::sqrt(r2) / h, params_.kernelNorm);
      sw += vw;
      vx += s.vel[j].x * vw;
      vy += s.vel[j].y * vw;
      vz += s.vel[j].z * vw;
      p += s.press[j] * vw;
      rho += s.rho[j] * vw;
    });
    Value& v = out[n];
    v.shepard = sw;
    if (sw < kMinShepard) {
      v.vx = v.vy = v.vz = v.p = v.rho = nan;
    } else {
      v.vx = vx / sw;
      v.vy = vy / sw;
      v.vz = vz / sw;
      v.p = p / sw;
      v.rho = rho / sw;
    }
  }
  return out;
}

std::vector<ProbeSampler::Value> ProbeSampler::sample(const SnapshotData& snap) const {
  return kernel_ == KernelType::Cubic ? sampleWith<KernelType::Cubic>(snap)
                                      : sampleWith<KernelType::Wendland>(snap);
}

const char* ProbeSampler::csvHeader() {
  return "time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard";
}

std::string ProbeSampler::csvRows(double time, const std::vector<Value>& values,
                                  const std::vector<char>* only) const {
  std::string rows;
  char buf[64];
  auto field = [&](double v) {
    // glibc prints a NaN with its sign bit set as "-nan"; readers expect one spelling.
    if (std::isnan(v))
      rows += ",nan";
    else {
      std::snprintf(buf, sizeof buf, ",%.9g", v);
      rows += buf;
    }
  };
  for (std::size_t n = 0; n < points_.size() && n < values.size(); ++n) {
    if (only && !(*only)[n]) continue;
    const Point& pt = points_[n];
    const Value& v = values[n];
    std::snprintf(buf, sizeof buf, "%.15g,", time);
    rows += buf;
    rows += def_.probes[pt.probe].name;
    rows += "," + std::to_string(pt.index);
    for (double f : {double(pt.pos.x), double(pt.pos.y), double(pt.pos.z), double(v.vx), double(v.vy),
                     double(v.vz), double(v.p), double(v.rho), double(v.shepard)})
      field(f);
    rows += '\n';
  }
  return rows;
}

}  // namespace vrsph
