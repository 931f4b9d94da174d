// The interaction phases (IP, IC) of the GPU backend: sort at IP, pressure, the instantiated
// interaction launch chosen once at construction (it also folds the stability maxima in on the
// device), and the bodies' loads.
#include <cub/device/device_reduce.cuh>
#include <string>

#include "core/FeatureDispatch.h"
#include "gpu/GpuCheck.cuh"
#include "gpu/GpuKernels.cuh"
#include "gpu/GpuSubdomain.h"

namespace vrsph::gpu {

namespace {

struct SumBodyTerms {
  __host__ __device__ BodyTerm operator()(const BodyTerm& a, const BodyTerm& b) const {
    return BodyTerm{a.force + b.force, a.moment + b.moment};
  }
};

__global__ void pressureKernel(int n, const freal* __restrict__ rho, PressureOut out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out.write(i, rho[i]);
}

__global__ void pairCountKernel(InteractionView v, int n, unsigned long long* counter) {
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  unsigned long long c = 0;
  auto count = [&](int, Freal3, freal r2) { c += r2 > 0; };
  forEachNeighbour(v.fluidGrid, v.fluidGrid.pos[a], count);
  if (v.bound.count > 0) forEachNeighbour(v.boundGrid, v.fluidGrid.pos[a], count);
  atomicAdd(counter, c);
}

const char* kernelName(KernelType k) {
  return k == KernelType::Wendland ? "Wendland" : "Cubic";
}
const char* viscoName(ViscoType v) {
  return v == ViscoType::None ? "None" : (v == ViscoType::Artificial ? "Artificial" : "Laminar");
}

}  // namespace

InteractionLauncher selectInteraction(const SolverOptions& o) {
  InteractionLauncher fn = nullptr;
  dispatchFeatures(o.kernel, o.visco, o.ddt, o.shifting,
                   [&](auto f) { fn = &launchInteraction<decltype(f)>; });
  if (!fn)
    throw std::runtime_error(std::string("GPU backend: no interaction kernel for kernel ") +
                             kernelName(o.kernel) + ", viscosity " + viscoName(o.visco));
  return fn;
}

void launchPairCount(const InteractionView& v, int nFluid, unsigned long long* counter) {
  if (nFluid == 0) return;
  pairCountKernel<<<blocksFor(nFluid), kBlock>>>(v, nFluid, counter);
  VRSPH_CUDA_LAUNCHED(pairCountKernel);
}

InteractionView GpuSubdomain::view() const {
  InteractionView v;
  v.params = p_;
  v.fluidGrid = grid_;
  v.fluidGrid.cellStart = sort_.cellStart();
  v.fluidGrid.pos = pos_.data();
  v.fluid = ParticleFields{vel_.data(), rho_.data(), press_.data(), static_cast<int>(pos_.size())};
  if (!zone_.empty()) v.fluid.role = zone_.data();
  v.boundGrid = grid_;
  v.boundGrid.cellStart = bCellStart_.data();
  v.boundGrid.pos = bPos_.data();
  v.bound = ParticleFields{bVel_.data(), bRho_.data(), bPress_.data(), static_cast<int>(bPos_.size()),
                           bViscVel_.data()};
  return v;
}

void GpuSubdomain::computePressure() {
  const int nf = static_cast<int>(pos_.size());
  const int nb = static_cast<int>(bPos_.size());
  if (nf > 0 && !fluidPressFresh_) {
    pressureKernel<<<blocksFor(nf), kBlock>>>(nf, rho_.data(), pressureOut(p_, press_.data()));
    VRSPH_CUDA_LAUNCHED(pressureKernel);
  }
  fluidPressFresh_ = false;  // the next interaction's density is not this one's
  if (nb > 0) {
    pressureKernel<<<blocksFor(nb), kBlock>>>(nb, bRho_.data(), pressureOut(p_, bPress_.data()));
    VRSPH_CUDA_LAUNCHED(pressureKernel);
  }
}

void GpuSubdomain::interact(Phase phase) {
  phase_ = phase;
  critHostFresh_ = false;  // the pass folds its maxima into crit_
  if (phase == Phase::IP) {
    sortIfStale();  // a coupler may have sorted since the step's end (a stable sort: same order)
    if (!zones_.empty()) updateBuffers();
  }
  computePressure();
  const int nf = static_cast<int>(pos_.size());
  InteractionArgs a;
  a.view = view();
  a.out = FluidDerivatives{ace_.data(), drho_.data(), viscDt_.data(), nullptr, nullptr};
  if (opt_.shifting) {
    a.out.gradC = gradC_.data();
    a.out.divR = divR_.data();
  }
  a.boundDrho = bDrho_.data();
  a.boundViscVel = bViscVel_.data();
  a.crit = crit_.data();  // the running maximum: the kernel folds its blocks' maxima in
  a.nFluid = nf;
  a.nBound = static_cast<int>(bPos_.size());
  a.mdbcSlip = opt_.mdbcSlip;
  a.ghost = bGhost_.data();
  a.boundRho = bRho_.data();
  a.boundPress = bPress_.data();
  if (!zone_.empty()) a.zone = zone_.data();
  a.lanes = opt_.lanes;
  const bool forcePhase = phase_ == (opt_.integrator == Integrator::Symplectic ? Phase::IC : Phase::IP);
  if (forcePhase && !bodyTerms_.empty()) {
    a.bodyIdx = bodyIdx_.data();
    a.bodyCenter = bodyCenter_.data();
    a.bodyTerms = bodyTerms_.data();
    a.nBodyTerms = static_cast<int>(bodyTerms_.size());
  }
  if (phase_ == Phase::IC && fusedCorrector()) {
    prepareFlags(nf);
    a.corrector =
        FusedCorrector{dtStep_, pos0_.data(), vel0_.data(), rho0_.data(), counts_.data(), sort_.keysFor(nf)};
    corrected_ = true;
  }
  launch_(a);
  if (forcePhase && !opt_.bodies.empty()) sumBodyLoads();
  if (countPairs_) {
    launchPairCount(a.view, nf, pairCounter_.data());
    pairsCounted_ = true;
  }
}

/// One CUB sum per body into bodySums_, then the copy of all sums to the host, queued: COR's
/// read-back completes it (takeBodyLoads), so the force phase costs no round trip.
void GpuSubdomain::sumBodyLoads() {
  const std::size_t nBody = opt_.bodies.size();
  for (std::size_t k = 0; k < nBody; ++k) {
    const int from = bodyStart_[k], n = bodyStart_[k + 1] - from;
    if (n == 0) continue;  // cannot happen (buildBodies checks), but keeps CUB away from empty input
    std::size_t bytes = 0;
    VRSPH_CUDA_CHECK(cub::DeviceReduce::Reduce(nullptr, bytes, bodyTerms_.data() + from, bodySums_.data() + k,
                                               n, SumBodyTerms{}, BodyTerm{}));
    if (bytes > temp_.size()) temp_.resize(bytes);
    VRSPH_CUDA_CHECK(cub::DeviceReduce::Reduce(temp_.data(), bytes, bodyTerms_.data() + from,
                                               bodySums_.data() + k, n, SumBodyTerms{}, BodyTerm{}));
  }
  bodySumsHost_.resize(nBody);
  copyDeviceToHostAsync(bodySumsHost_.data(), bodySums_.data(), nBody * sizeof(BodyTerm));
  bodySumsCopied_.record();
  loadsPending_ = true;
}

void GpuSubdomain::takeBodyLoads(double time) {
  bodySumsCopied_.wait();
  const std::size_t nBody = opt_.bodies.size();
  const BodyTerm* sums = bodySumsHost_.data();
  loads_.resize(nBody);
  for (std::size_t k = 0; k < nBody; ++k)
    loads_[k] = BodyLoad{opt_.bodies[k].mk, time, sums[k].force, sums[k].moment};
  loadsPending_ = false;
}

StabilityCriteria GpuSubdomain::criteria() const {
  if (critHostFresh_) {
    critCopied_.wait();
    return critHost_[0];
  }
  StabilityCriteria c;
  copyDeviceToHost(&c, crit_.data(), sizeof c);
  return c;
}

void GpuSubdomain::resetCriteria() {
  crit_.zero();
  critHostFresh_ = false;
}

std::uint64_t GpuSubdomain::takePairCount() {
  if (!pairsCounted_) return 0;  // no copy back unless a count ran
  pairsCounted_ = false;
  unsigned long long n = 0;
  copyDeviceToHost(&n, pairCounter_.data(), sizeof n);
  pairCounter_.zero();
  return n;
}

}  // namespace vrsph::gpu
