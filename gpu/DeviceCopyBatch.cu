#include <algorithm>
#include <cstdint>

#include "gpu/DeviceCopyBatch.h"
#include "gpu/GpuCheck.cuh"

namespace vrsph::gpu {

namespace {

struct Segments {
  unsigned char* dst[DeviceCopyBatch::kMaxSegments];
  const unsigned char* src[DeviceCopyBatch::kMaxSegments];
  std::size_t bytes[DeviceCopyBatch::kMaxSegments];
};

/// Segment blockIdx.y: 8-byte words where both ends are 8-byte aligned (device allocations are),
/// then the tail (and a misaligned segment) byte by byte.
__global__ void copySegmentsKernel(Segments s) {
  const int k = blockIdx.y;
  const std::size_t bytes = s.bytes[k];
  const bool aligned =
      ((reinterpret_cast<std::uintptr_t>(s.dst[k]) | reinterpret_cast<std::uintptr_t>(s.src[k])) & 7) == 0;
  const std::size_t words = aligned ? bytes / 8 : 0;
  const std::size_t stride = static_cast<std::size_t>(gridDim.x) * blockDim.x;
  const std::size_t first = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  auto* d = reinterpret_cast<std::uint64_t*>(s.dst[k]);
  const auto* r = reinterpret_cast<const std::uint64_t*>(s.src[k]);
  for (std::size_t w = first; w < words; w += stride) d[w] = r[w];
  for (std::size_t b = words * 8 + first; b < bytes; b += stride) s.dst[k][b] = s.src[k][b];
}

}  // namespace

void DeviceCopyBatch::add(void* dst, const void* src, std::size_t bytes) {
  if (bytes > 0) seg_.push_back(Segment{dst, src, bytes});
}

void DeviceCopyBatch::run() {
  for (std::size_t from = 0; from < seg_.size(); from += kMaxSegments) {
    const std::size_t n = std::min<std::size_t>(kMaxSegments, seg_.size() - from);
    Segments s{};
    std::size_t most = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Segment& g = seg_[from + k];
      s.dst[k] = static_cast<unsigned char*>(g.dst);
      s.src[k] = static_cast<const unsigned char*>(g.src);
      s.bytes[k] = g.bytes;
      most = std::max(most, g.bytes);
    }
    // Enough blocks for a word per thread of the largest segment, at most 1024 (about 8 per SM of
    // an H100; the rest by striding).
    const std::size_t words = (most + 7) / 8;
    const unsigned blocks = static_cast<unsigned>(std::min<std::size_t>((words + kBlock - 1) / kBlock, 1024));
    copySegmentsKernel<<<dim3(blocks, static_cast<unsigned>(n)), kBlock>>>(s);
    VRSPH_CUDA_LAUNCHED(copySegmentsKernel);
  }
  seg_.clear();
}

}  // namespace vrsph::gpu
