#include <cuda_runtime.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "bench/GpuBenchTools.h"
#include "core/FieldConvert.h"
#include "core/GridGeometry.h"
#include "gpu/GpuCellSort.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuDevice.h"
#include "gpu/GpuInteraction.h"
#include "gpu/GpuKernels.cuh"

namespace vrsph::bench::gpu {

using vrsph::gpu::DeviceArray;

DeviceProps deviceProps() {
  DeviceProps d;
  const vrsph::gpu::DeviceInfo info = vrsph::gpu::queryDevice();
  d.name = info.name;
  d.major = info.major;
  d.minor = info.minor;
  d.totalBytes = info.memoryBytes;
  d.count = info.count;
  if (!info.usable) {
    d.reason = info.reason.empty() ? "no CUDA device" : info.reason;
    return d;
  }
  int v = 0;
  if (cudaDeviceGetAttribute(&v, cudaDevAttrMultiProcessorCount, 0) == cudaSuccess) d.sms = v;
  if (cudaDeviceGetAttribute(&v, cudaDevAttrClockRate, 0) == cudaSuccess) d.clockGHz = v * 1e-6;
  if (cudaDeviceGetAttribute(&v, cudaDevAttrMemoryClockRate, 0) == cudaSuccess) d.memClockGHz = v * 1e-6;
  if (cudaDeviceGetAttribute(&v, cudaDevAttrGlobalMemoryBusWidth, 0) == cudaSuccess) d.busWidthBits = v;
  cudaGetLastError();
  // FP64 FMA lanes per SM: 64 on the data-centre parts GA100 (8.0: 32), GH100 (9.0) and GB100
  // (10.0); elsewhere FP32 lanes (128) / the FP32:FP64 ratio the driver reports.
  const int cc = d.major * 10 + d.minor;
  if (cc == 90 || cc == 100) {
    d.fp64LanesPerSm = 64;
    d.peakNote = "64 FP64 FMA lanes/SM (GH100/GB100 data sheet)";
  } else if (cc == 80) {
    d.fp64LanesPerSm = 32;
    d.peakNote = "32 FP64 FMA lanes/SM (GA100 data sheet)";
  } else {
    int ratio = 0;
    if (cudaDeviceGetAttribute(&ratio, cudaDevAttrSingleToDoublePrecisionPerfRatio, 0) != cudaSuccess ||
        ratio <= 0)
      ratio = 64;
    cudaGetLastError();
    d.fp64LanesPerSm = std::max(1, 128 / ratio);
    d.peakNote = "128 FP32 lanes/SM / FP32:FP64 ratio " + std::to_string(ratio) + " (assumed)";
  }
  d.fp64VectorPeak = double(d.sms) * d.fp64LanesPerSm * 2.0 * d.clockGHz * 1e9;
  // DMMA (FP64 tensor cores) doubles the FP64 rate on GA100/GH100; the solver's scalar pair
  // loop cannot use it, it is stated for completeness only.
  if (cc == 80 || cc == 90) d.fp64TensorPeak = 2 * d.fp64VectorPeak;
  d.usable = true;
  return d;
}

void memInfo(std::size_t& freeBytes, std::size_t& totalBytes) {
  VRSPH_CUDA_CHECK(cudaMemGetInfo(&freeBytes, &totalBytes));
}

void synchronize() {
  VRSPH_CUDA_CHECK(cudaDeviceSynchronize());
}

double copyBandwidth(std::size_t bytes, int reps, std::string& why) {
  void* a = nullptr;
  void* b = nullptr;
  if (cudaMalloc(&a, bytes) != cudaSuccess || cudaMalloc(&b, bytes) != cudaSuccess) {
    why = std::string("cannot allocate 2 x ") + std::to_string(bytes) +
          " bytes: " + cudaGetErrorString(cudaGetLastError());
    cudaFree(a);
    cudaFree(b);
    return 0;
  }
  cudaEvent_t e0, e1;
  VRSPH_CUDA_CHECK(cudaEventCreate(&e0));
  VRSPH_CUDA_CHECK(cudaEventCreate(&e1));
  VRSPH_CUDA_CHECK(cudaMemset(a, 1, bytes));
  VRSPH_CUDA_CHECK(cudaMemcpy(b, a, bytes, cudaMemcpyDeviceToDevice));  // warm-up
  float best = 0;
  for (int r = 0; r < reps; ++r) {
    VRSPH_CUDA_CHECK(cudaEventRecord(e0));
    VRSPH_CUDA_CHECK(cudaMemcpy(b, a, bytes, cudaMemcpyDeviceToDevice));
    VRSPH_CUDA_CHECK(cudaEventRecord(e1));
    VRSPH_CUDA_CHECK(cudaEventSynchronize(e1));
    float ms = 0;
    VRSPH_CUDA_CHECK(cudaEventElapsedTime(&ms, e0, e1));
    if (r == 0 || ms < best) best = ms;
  }
  cudaEventDestroy(e0);
  cudaEventDestroy(e1);
  cudaFree(a);
  cudaFree(b);
  return best > 0 ? 2.0 * double(bytes) / (best * 1e-3) : 0;
}

// ---------------------------------------------------------------------------------------------

struct PhaseEvents::Impl {
  struct Mark {
    int phase;
    cudaEvent_t start, stop;
  };
  std::vector<Mark> pool;
  std::size_t used = 0;
  int open = -1;
  ~Impl() {
    for (Mark& m : pool) {
      cudaEventDestroy(m.start);
      cudaEventDestroy(m.stop);
    }
  }
};

PhaseEvents::PhaseEvents() : impl_(std::make_unique<Impl>()) {}
PhaseEvents::~PhaseEvents() = default;

void PhaseEvents::begin(int phase) {
  Impl& m = *impl_;
  if (m.used == m.pool.size()) {
    Impl::Mark k{phase, nullptr, nullptr};
    VRSPH_CUDA_CHECK(cudaEventCreate(&k.start));
    VRSPH_CUDA_CHECK(cudaEventCreate(&k.stop));
    m.pool.push_back(k);
  }
  m.pool[m.used].phase = phase;
  VRSPH_CUDA_CHECK(cudaEventRecord(m.pool[m.used].start));
  m.open = phase;
}

void PhaseEvents::end(int phase) {
  Impl& m = *impl_;
  if (m.open != phase) throw std::logic_error("PhaseEvents: end without begin");
  VRSPH_CUDA_CHECK(cudaEventRecord(m.pool[m.used].stop));
  ++m.used;
  m.open = -1;
}

void PhaseEvents::collect() {
  Impl& m = *impl_;
  if (m.used == 0) return;
  VRSPH_CUDA_CHECK(cudaEventSynchronize(m.pool[m.used - 1].stop));
  for (std::size_t i = 0; i < m.used; ++i) {
    float ms = 0;
    VRSPH_CUDA_CHECK(cudaEventElapsedTime(&ms, m.pool[i].start, m.pool[i].stop));
    sec_[static_cast<std::size_t>(m.pool[i].phase)] += 1e-3 * ms;
  }
  float ms = 0;
  VRSPH_CUDA_CHECK(cudaEventElapsedTime(&ms, m.pool[0].start, m.pool[m.used - 1].stop));
  stepSec_ += 1e-3 * ms;
  m.used = 0;
}

// ---------------------------------------------------------------------------------------------

namespace {

template <class T>
std::vector<T> part(const std::vector<T>& a, std::size_t from, std::size_t to) {
  return std::vector<T>(a.begin() + static_cast<std::ptrdiff_t>(from),
                        a.begin() + static_cast<std::ptrdiff_t>(to));
}

std::size_t freeBytes() {
  std::size_t f = 0, t = 0;
  memInfo(f, t);
  return f;
}

}  // namespace

double timeInteraction(const Subdomain& sd, const SolverOptions& opt, int calls, std::size_t& extraBytes,
                       double* fullBlockSeconds) {
  const SnapshotData s = sd.snapshot(0, 0);  // boundary particles first, then fluid
  const SimParams p = sd.params();
  const std::size_t n = s.size(), nb = sd.particleCount() - sd.fluidCount();
  const int nf = static_cast<int>(n - nb), nbi = static_cast<int>(nb);
  const GridView grid = makeGridGeometry(p);
  const std::size_t free0 = freeBytes();
  float ms = 0;
  {
    DeviceArray<Real3> bPos(part(s.pos, 0, nb)), fPos(part(s.pos, nb, n)), scratch3;
    DeviceArray<Freal3> bVel(nb), bViscVel(nb), fVel(convertRange<Freal3>(s.vel, nb, n)), scratchV;
    DeviceArray<freal> bRho(convertRange<freal>(s.rho, 0, nb)), bPress(convertRange<freal>(s.press, 0, nb)),
        fRho(convertRange<freal>(s.rho, nb, n)), fPress(convertRange<freal>(s.press, nb, n)), scratchR;
    bVel.zero();
    bViscVel.zero();
    vrsph::gpu::GpuCellSort bSort, fSort;
    bSort.build(grid, bPos.data(), nbi);
    vrsph::gpu::gather(bSort.permutation(), nbi, bPos, scratch3);
    vrsph::gpu::gather(bSort.permutation(), nbi, bRho, scratchR);
    vrsph::gpu::gather(bSort.permutation(), nbi, bPress, scratchR);
    fSort.build(grid, fPos.data(), nf);
    vrsph::gpu::gather(fSort.permutation(), nf, fPos, scratch3);
    vrsph::gpu::gather(fSort.permutation(), nf, fVel, scratchV);
    vrsph::gpu::gather(fSort.permutation(), nf, fRho, scratchR);
    vrsph::gpu::gather(fSort.permutation(), nf, fPress, scratchR);
    DeviceArray<Freal3> ace(static_cast<std::size_t>(nf)), gradC(opt.shifting ? nf : 0);
    DeviceArray<freal> drho(static_cast<std::size_t>(nf)), viscDt(static_cast<std::size_t>(nf)),
        divR(opt.shifting ? nf : 0), bDrho(nb);
    DeviceArray<StabilityCriteria> crit(static_cast<std::size_t>(vrsph::gpu::blocksFor(nf)));

    vrsph::gpu::InteractionArgs a;
    InteractionView& v = a.view;
    v.params = p;
    v.fluidGrid = grid;
    v.fluidGrid.cellStart = fSort.cellStart();
    v.fluidGrid.pos = fPos.data();
    v.fluid = ParticleFields{fVel.data(), fRho.data(), fPress.data(), nf};
    v.boundGrid = grid;
    v.boundGrid.cellStart = bSort.cellStart();
    v.boundGrid.pos = bPos.data();
    v.bound = ParticleFields{bVel.data(), bRho.data(), bPress.data(), nbi, bViscVel.data()};
    a.out = FluidDerivatives{ace.data(), drho.data(), viscDt.data(), opt.shifting ? gradC.data() : nullptr,
                             opt.shifting ? divR.data() : nullptr};
    a.boundDrho = bDrho.data();
    a.boundViscVel = bViscVel.data();
    a.crit = crit.data();
    a.nFluid = nf;
    a.nBound = nbi;
    const vrsph::gpu::InteractionLauncher launch = vrsph::gpu::selectInteraction(opt);
    launch(a);  // untimed: first touch
    synchronize();
    const std::size_t free1 = freeBytes();
    extraBytes = free0 > free1 ? free0 - free1 : 0;
    cudaEvent_t e0, e1;
    VRSPH_CUDA_CHECK(cudaEventCreate(&e0));
    VRSPH_CUDA_CHECK(cudaEventCreate(&e1));
    auto timed = [&] {
      float t = 0;
      VRSPH_CUDA_CHECK(cudaEventRecord(e0));
      for (int k = 0; k < calls; ++k) launch(a);
      VRSPH_CUDA_CHECK(cudaEventRecord(e1));
      VRSPH_CUDA_CHECK(cudaEventSynchronize(e1));
      VRSPH_CUDA_CHECK(cudaEventElapsedTime(&t, e0, e1));
      return t;
    };
    ms = timed();
    if (fullBlockSeconds) {
      // A trim radius of 10 supports keeps every row and every cell of the block.
      v.fluidGrid.trim2 = v.boundGrid.trim2 = 100 * grid.support2;
      *fullBlockSeconds = calls > 0 ? 1e-3 * timed() / calls : 0;
    }
    cudaEventDestroy(e0);
    cudaEventDestroy(e1);
    synchronize();
  }
  return calls > 0 ? 1e-3 * ms / calls : 0;
}

// ---------------------------------------------------------------------------------------------

namespace {

/// What the bare loop reads: the solver's cell table with float geometry.
struct BareArgs {
  const float4* posRho = nullptr;  // x, y, z, rho in cell order
  const float4* velP = nullptr;    // vx, vy, vz, p
  const int* cellStart = nullptr;
  int nc[3] = {1, 1, 1};
  float origin[3] = {0, 0, 0}, invCell[3] = {0, 0, 0}, period[3] = {0, 0, 0};
  int reach = 1, n = 0;
  float support2 = 0, invH = 0, gradNorm = 0, mass = 0, h = 0, alphaC0 = 0, eta2 = 0;
  float4* out = nullptr;      // ace, drho
  float* viscDt = nullptr;    // max h v.r / (r^2 + eta2)
  unsigned* pairs = nullptr;  // per particle, when counting
};

__device__ int bareCell(const BareArgs& a, float x, int d) {
  const int c = static_cast<int>((x - a.origin[d]) * a.invCell[d]);
  return c < 0 ? 0 : (c >= a.nc[d] ? a.nc[d] - 1 : c);
}

/// Neighbour cell along axis d: the wrapped index and the image shift, or -1 beyond a wall.
__device__ int bareStep(const BareArgs& a, int c, int d, float& shift) {
  shift = 0;
  if (c >= 0 && c < a.nc[d]) return c;
  if (a.period[d] <= 0) return -1;
  shift = c < 0 ? -a.period[d] : a.period[d];
  return c < 0 ? c + a.nc[d] : c - a.nc[d];
}

template <bool Count>
__global__ void barePairKernel(BareArgs a) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const float4 pa = a.posRho[i], va = a.velP[i];
  const int c[3] = {bareCell(a, pa.x, 0), bareCell(a, pa.y, 1), bareCell(a, pa.z, 2)};
  float ax = 0, ay = 0, az = 0, drho = 0, visc = 0;
  unsigned count = 0;
  const float pOverRho2 = va.w / (pa.w * pa.w);
  for (int dz = -a.reach; dz <= a.reach; ++dz) {
    float sz;
    const int cz = bareStep(a, c[2] + dz, 2, sz);
    if (cz < 0) continue;
    for (int dy = -a.reach; dy <= a.reach; ++dy) {
      float sy;
      const int cy = bareStep(a, c[1] + dy, 1, sy);
      if (cy < 0) continue;
      const int row = (cz * a.nc[1] + cy) * a.nc[0];
      for (int dx = -a.reach; dx <= a.reach; ++dx) {
        float sx;
        const int cx = bareStep(a, c[0] + dx, 0, sx);
        if (cx < 0) continue;
        for (int j = a.cellStart[row + cx]; j < a.cellStart[row + cx + 1]; ++j) {
          const float4 pb = a.posRho[j];
          const float rx = pa.x - (pb.x + sx), ry = pa.y - (pb.y + sy), rz = pa.z - (pb.z + sz);
          const float r2 = rx * rx + ry * ry + rz * rz;
          if (r2 >= a.support2 || r2 <= 0) continue;
          if (Count) ++count;
          const float4 vb = a.velP[j];
          const float t = 1 - 0.5f * sqrtf(r2) * a.invH;
          const float fac = -5 * a.gradNorm * t * t * t;
          const float vx = va.x - vb.x, vy = va.y - vb.y, vz = va.z - vb.z;
          const float vr = vx * rx + vy * ry + vz * rz;
          float term = pOverRho2 + vb.w / (pb.w * pb.w);
          if (vr < 0) {
            const float mu = a.h * vr / (r2 + a.eta2);
            visc = fmaxf(visc, -mu);
            term -= a.alphaC0 * mu / (0.5f * (pa.w + pb.w));
          }
          const float s = -a.mass * term * fac;
          ax += s * rx;
          ay += s * ry;
          az += s * rz;
          drho += a.mass * vr * fac;
        }
      }
    }
  }
  a.out[i] = make_float4(ax, ay, az, drho);
  a.viscDt[i] = visc;
  if (Count) a.pairs[i] = count;
}

__global__ void packBareKernel(int n, const Real3* pos, const Freal3* vel, const freal* rho,
                               const freal* press, float4* posRho, float4* velP) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  posRho[i] = make_float4(float(pos[i].x), float(pos[i].y), float(pos[i].z), float(rho[i]));
  velP[i] = make_float4(float(vel[i].x), float(vel[i].y), float(vel[i].z), float(press[i]));
}

}  // namespace

double timeBarePairLoop(const Subdomain& sd, int calls, std::uint64_t& pairs) {
  const SnapshotData s = sd.snapshot(0, 0);  // boundary particles first, then fluid
  const SimParams p = sd.params();
  const std::size_t n = s.size(), nb = sd.particleCount() - sd.fluidCount();
  const int nf = static_cast<int>(n - nb);
  const GridView grid = makeGridGeometry(p);
  DeviceArray<Real3> pos(part(s.pos, nb, n)), scratch3;
  DeviceArray<Freal3> vel(convertRange<Freal3>(s.vel, nb, n)), scratchV;
  DeviceArray<freal> rho(convertRange<freal>(s.rho, nb, n)), press(convertRange<freal>(s.press, nb, n)),
      scratchR;
  vrsph::gpu::GpuCellSort sort;
  sort.build(grid, pos.data(), nf);
  vrsph::gpu::gather(sort.permutation(), nf, pos, scratch3);
  vrsph::gpu::gather(sort.permutation(), nf, vel, scratchV);
  vrsph::gpu::gather(sort.permutation(), nf, rho, scratchR);
  vrsph::gpu::gather(sort.permutation(), nf, press, scratchR);
  DeviceArray<float4> posRho(static_cast<std::size_t>(nf)), velP(static_cast<std::size_t>(nf)),
      out(static_cast<std::size_t>(nf));
  DeviceArray<float> viscDt(static_cast<std::size_t>(nf));
  DeviceArray<unsigned> count(static_cast<std::size_t>(nf));
  const int blocks = vrsph::gpu::blocksFor(nf);
  packBareKernel<<<blocks, vrsph::gpu::kBlock>>>(nf, pos.data(), vel.data(), rho.data(), press.data(),
                                                 posRho.data(), velP.data());
  VRSPH_CUDA_LAUNCHED(packBareKernel);
  BareArgs a;
  a.posRho = posRho.data();
  a.velP = velP.data();
  a.cellStart = sort.cellStart();
  for (int d = 0; d < 3; ++d) {
    a.nc[d] = grid.nc[d];
    a.origin[d] = float(component(grid.origin, d));
    a.invCell[d] = float(grid.invCell[d]);
    a.period[d] = float(grid.period[d]);
  }
  a.reach = grid.reach;
  a.n = nf;
  a.support2 = float(grid.support2);
  a.invH = float(p.invH);
  a.gradNorm = float(p.gradNorm);
  a.mass = float(p.massFluid);
  a.h = float(p.h);
  a.alphaC0 = float(p.alpha) * float(p.c0);
  a.eta2 = float(p.eta2);
  a.out = out.data();
  a.viscDt = viscDt.data();
  a.pairs = count.data();
  barePairKernel<true><<<blocks, vrsph::gpu::kBlock>>>(a);  // untimed: first touch and the count
  VRSPH_CUDA_LAUNCHED(barePairKernel);
  pairs = 0;
  for (unsigned c : count.download()) pairs += c;
  cudaEvent_t e0, e1;
  VRSPH_CUDA_CHECK(cudaEventCreate(&e0));
  VRSPH_CUDA_CHECK(cudaEventCreate(&e1));
  VRSPH_CUDA_CHECK(cudaEventRecord(e0));
  for (int k = 0; k < calls; ++k) barePairKernel<false><<<blocks, vrsph::gpu::kBlock>>>(a);
  VRSPH_CUDA_CHECK(cudaEventRecord(e1));
  VRSPH_CUDA_CHECK(cudaEventSynchronize(e1));
  VRSPH_CUDA_LAUNCHED(barePairKernel);
  float ms = 0;
  VRSPH_CUDA_CHECK(cudaEventElapsedTime(&ms, e0, e1));
  cudaEventDestroy(e0);
  cudaEventDestroy(e1);
  return calls > 0 ? 1e-3 * ms / calls : 0;
}

}  // namespace vrsph::bench::gpu
