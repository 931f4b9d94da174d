// The GPU's timeline of any VRSPH program, to measure what kernel launches and host round trips
// cost (docs/results/lts.md, "Launch overhead"): a CUPTI injection library. The CUDA driver loads it
// when CUDA_INJECTION64_PATH names it, before the program's first CUDA call, so the program itself
// is unchanged:
//   CUDA_INJECTION64_PATH=libvrsph-gpu-timeline.so VRSPH_TIMELINE_OUT=t.json vrsph run case.xml --gpu
// It records every kernel, copy and memset on the device (start and end on the GPU's clock) and the
// host's CUDA runtime calls, and at exit writes what the timeline says: the span from the first
// device operation to the last, how much of it the device was busy (the union of the operations'
// intervals) and idle, the idle gaps by length, the busiest kernels, and the host's time in each
// runtime call (a launch's own cost, and the waits of synchronising calls). VRSPH_TIMELINE_SKIP
// (seconds, default 0) leaves out what starts that long after the first operation: the set-up.
#include <cupti.h>
#include <cxxabi.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

struct DeviceOp {
  std::uint64_t start, end;
  std::uint32_t stream;
  int kind;  // 0 kernel, 1 copy, 2 memset
  std::string name;
};

struct HostCall {
  std::uint64_t count = 0, nanoseconds = 0;
};

std::mutex mutex;
std::vector<DeviceOp> ops;
std::map<std::string, HostCall> hostCalls;
std::uint64_t dropped = 0;

constexpr std::size_t kBufferBytes = 8u << 20;

void check(CUptiResult r, const char* what) {
  if (r == CUPTI_SUCCESS) return;
  const char* msg = nullptr;
  cuptiGetResultString(r, &msg);
  std::fprintf(stderr, "vrsph-gpu-timeline: %s failed: %s\n", what, msg ? msg : "?");
}

// A kernel's name without its arguments and template arguments: the table's key.
std::string shortName(const char* mangled) {
  if (!mangled) return "?";
  int status = 0;
  char* d = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  std::string s = status == 0 && d ? d : mangled;
  std::free(d);
  std::string out;
  int depth = 0;
  for (char c : s) {
    if (c == '<' || c == '(') ++depth;
    if (depth == 0) out += c;
    if ((c == '>' || c == ')') && depth > 0) --depth;
  }
  const std::size_t space = out.rfind(' ');
  if (space != std::string::npos) out = out.substr(space + 1);  // the return type
  return out.empty() ? s : out;
}

void CUPTIAPI bufferRequested(std::uint8_t** buffer, std::size_t* size, std::size_t* maxRecords) {
  *buffer = static_cast<std::uint8_t*>(std::aligned_alloc(8, kBufferBytes));
  *size = kBufferBytes;
  *maxRecords = 0;
}

void CUPTIAPI bufferCompleted(CUcontext ctx, std::uint32_t streamId, std::uint8_t* buffer, std::size_t,
                              std::size_t validSize) {
  CUpti_Activity* record = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  while (cuptiActivityGetNextRecord(buffer, validSize, &record) == CUPTI_SUCCESS) {
    switch (record->kind) {
      case CUPTI_ACTIVITY_KIND_CONCURRENT_KERNEL:
      case CUPTI_ACTIVITY_KIND_KERNEL: {
        const auto* k = reinterpret_cast<const CUpti_ActivityKernel10*>(record);
        ops.push_back({k->start, k->end, k->streamId, 0, shortName(k->name)});
        break;
      }
      case CUPTI_ACTIVITY_KIND_MEMCPY: {
        const auto* m = reinterpret_cast<const CUpti_ActivityMemcpy6*>(record);
        ops.push_back({m->start, m->end, m->streamId, 1, "[copy]"});
        break;
      }
      case CUPTI_ACTIVITY_KIND_MEMSET: {
        const auto* m = reinterpret_cast<const CUpti_ActivityMemset4*>(record);
        ops.push_back({m->start, m->end, m->streamId, 2, "[memset]"});
        break;
      }
      case CUPTI_ACTIVITY_KIND_RUNTIME: {
        const auto* a = reinterpret_cast<const CUpti_ActivityAPI*>(record);
        const char* name = nullptr;
        cuptiGetCallbackName(CUPTI_CB_DOMAIN_RUNTIME_API, a->cbid, &name);
        HostCall& h = hostCalls[name ? name : "?"];
        ++h.count;
        h.nanoseconds += a->end - a->start;
        break;
      }
      default:
        break;
    }
  }
  std::size_t lost = 0;
  if (cuptiActivityGetNumDroppedRecords(ctx, streamId, &lost) == CUPTI_SUCCESS) dropped += lost;
  std::free(buffer);
}

void report() {
  check(cuptiActivityFlushAll(CUPTI_ACTIVITY_FLAG_FLUSH_FORCED), "cuptiActivityFlushAll");
  std::lock_guard<std::mutex> lock(mutex);
  if (ops.empty()) {
    std::fprintf(stderr, "vrsph-gpu-timeline: no device operation recorded\n");
    return;
  }
  std::sort(ops.begin(), ops.end(), [](const DeviceOp& a, const DeviceOp& b) { return a.start < b.start; });
  const char* skipEnv = std::getenv("VRSPH_TIMELINE_SKIP");
  const std::uint64_t from =
      ops.front().start + static_cast<std::uint64_t>((skipEnv ? std::atof(skipEnv) : 0) * 1e9);
  // Gap bins in microseconds: below 2 is the device's own spacing of back-to-back launches.
  const double binEdges[] = {2, 5, 10, 20, 50, 100, 1e300};
  std::vector<double> binSeconds(std::size(binEdges), 0.0);
  std::vector<std::uint64_t> binCount(std::size(binEdges), 0);
  std::map<std::string, HostCall> kernels;
  std::uint64_t first = 0, last = 0, busy = 0, segEnd = 0, nOps = 0, nKernels = 0, kernelNs = 0;
  int maxConcurrent = 0;
  std::vector<std::uint64_t> running;  // ends of the operations still running at a start
  for (const DeviceOp& o : ops) {
    if (o.start < from) continue;
    if (nOps == 0) first = segEnd = o.start;
    ++nOps;
    if (o.kind == 0) ++nKernels, kernelNs += o.end - o.start;
    HostCall& k = kernels[o.name];
    ++k.count, k.nanoseconds += o.end - o.start;
    if (o.start > segEnd) {  // an idle gap
      const double us = double(o.start - segEnd) * 1e-3;
      std::size_t b = 0;
      while (us >= binEdges[b]) ++b;
      binSeconds[b] += us * 1e-6, ++binCount[b];
      busy += o.end - o.start;
      segEnd = o.end;
    } else if (o.end > segEnd) {
      busy += o.end - segEnd;
      segEnd = o.end;
    }
    last = std::max(last, o.end);
    running.erase(
        std::remove_if(running.begin(), running.end(), [&](std::uint64_t e) { return e <= o.start; }),
        running.end());
    running.push_back(o.end);
    maxConcurrent = std::max(maxConcurrent, static_cast<int>(running.size()));
  }
  if (nOps == 0) {
    std::fprintf(stderr, "vrsph-gpu-timeline: nothing after VRSPH_TIMELINE_SKIP\n");
    return;
  }
  const double span = double(last - first) * 1e-9, busyS = double(busy) * 1e-9;
  nlohmann::json j;
  j["span_s"] = span;
  j["busy_s"] = busyS;
  j["idle_s"] = span - busyS;
  j["idle_share"] = span > 0 ? (span - busyS) / span : 0.0;
  j["device_operations"] = nOps;
  j["kernels"] = nKernels;
  j["kernel_seconds"] = double(kernelNs) * 1e-9;
  j["mean_kernel_us"] = nKernels ? double(kernelNs) * 1e-3 / double(nKernels) : 0.0;
  j["max_concurrent_operations"] = maxConcurrent;
  j["dropped_records"] = dropped;
  nlohmann::json gaps = nlohmann::json::array();
  double lo = 0;
  for (std::size_t b = 0; b < binSeconds.size(); ++b) {
    gaps.push_back({{"from_us", lo},
                    {"to_us", binEdges[b] > 1e299 ? -1.0 : binEdges[b]},
                    {"count", binCount[b]},
                    {"seconds", binSeconds[b]}});
    lo = binEdges[b];
  }
  j["idle_gaps"] = gaps;
  std::vector<std::pair<std::string, HostCall>> byTime(kernels.begin(), kernels.end());
  std::sort(byTime.begin(), byTime.end(),
            [](const auto& a, const auto& b) { return a.second.nanoseconds > b.second.nanoseconds; });
  nlohmann::json top = nlohmann::json::array();
  for (std::size_t i = 0; i < byTime.size() && i < 25; ++i)
    top.push_back({{"name", byTime[i].first},
                   {"count", byTime[i].second.count},
                   {"seconds", double(byTime[i].second.nanoseconds) * 1e-9}});
  j["device_time_by_name"] = top;
  nlohmann::json host = nlohmann::json::object();
  for (const auto& [name, h] : hostCalls)
    host[name] = {{"count", h.count}, {"seconds", double(h.nanoseconds) * 1e-9}};
  j["host_runtime_calls"] = host;  // over the whole run (the host's clock is not the device's)

  std::fprintf(stderr,
               "vrsph-gpu-timeline: span %.4f s, device busy %.4f s, idle %.4f s (%.1f%%); %llu operations "
               "(%llu kernels, mean %.1f us); gaps: ",
               span, busyS, span - busyS, 100 * (span - busyS) / span, static_cast<unsigned long long>(nOps),
               static_cast<unsigned long long>(nKernels), j["mean_kernel_us"].get<double>());
  lo = 0;
  for (std::size_t b = 0; b < binSeconds.size(); ++b) {
    std::fprintf(stderr, "%s[%g, %s us) %llu = %.4f s", b ? ", " : "", lo,
                 binEdges[b] > 1e299 ? "inf" : std::to_string(int(binEdges[b])).c_str(),
                 static_cast<unsigned long long>(binCount[b]), binSeconds[b]);
    lo = binEdges[b];
  }
  std::fprintf(stderr, "\n");
  if (const char* out = std::getenv("VRSPH_TIMELINE_OUT")) {
    const std::string tmp = std::string(out) + ".tmp";
    {
      std::ofstream f(tmp);
      f << j.dump(1) << "\n";
      if (!f) {
        std::fprintf(stderr, "vrsph-gpu-timeline: cannot write %s\n", tmp.c_str());
        return;
      }
    }
    std::rename(tmp.c_str(), out);
  }
}

}  // namespace

extern "C" int InitializeInjection() {
  check(cuptiActivityRegisterCallbacks(bufferRequested, bufferCompleted), "cuptiActivityRegisterCallbacks");
  for (CUpti_ActivityKind k : {CUPTI_ACTIVITY_KIND_CONCURRENT_KERNEL, CUPTI_ACTIVITY_KIND_MEMCPY,
                               CUPTI_ACTIVITY_KIND_MEMSET, CUPTI_ACTIVITY_KIND_RUNTIME})
    check(cuptiActivityEnable(k), "cuptiActivityEnable");
  std::atexit(report);
  return 1;
}
