#include "ProbeStats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <sstream>
#include <tuple>

namespace vrsph::post {
namespace {

// Welford's running mean and sum of squared deviations: one pass, no cancellation.
struct Accumulator {
  std::size_t n = 0;
  double mean = 0.0, m2 = 0.0;
  void add(double v) {
    ++n;
    const double d = v - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (v - mean);
  }
  FieldStats stats() const {
    FieldStats s;
    s.samples = n;
    if (n > 0) {
      s.mean = mean;
      s.rms = std::sqrt(m2 / static_cast<double>(n));
    }
    return s;
  }
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

nlohmann::ordered_json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::vector<ProbePointStats> computeProbeStats(const ProbeSeries& s, double t0) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time[i] >= t0) rows.push_back(i);
  }
  const auto key = [&](std::size_t i) { return std::make_tuple(s.probe[i], s.index[i], s.time[i]); };
  std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });

  std::vector<ProbePointStats> out;
  std::array<Accumulator, kProbeFields.size()> acc;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::size_t i = rows[r];
    const bool newPoint = r == 0 || s.probe[rows[r - 1]] != s.probe[i] || s.index[rows[r - 1]] != s.index[i];
    if (newPoint) {
      if (!out.empty()) {
        for (std::size_t f = 0; f < acc.size(); ++f) out.back().fields[f] = acc[f].stats();
      }
      acc = {};
      ProbePointStats p;
      p.probe = s.names[s.probe[i]];
      p.index = s.index[i];
      p.x = s.x[i];
      p.y = s.y[i];
      p.z = s.z[i];
      out.push_back(p);
    }
    if (r + 1 < rows.size() && key(rows[r + 1]) == key(i)) continue;  // a later row repeats this time
    bool any = false;
    for (std::size_t f = 0; f < acc.size(); ++f) {
      const double v = s.fields[f][i];
      if (std::isnan(v)) continue;
      acc[f].add(v);
      any = true;
    }
    if (any) ++out.back().samples;
  }
  if (!out.empty()) {
    for (std::size_t f = 0; f < acc.size(); ++f) out.back().fields[f] = acc[f].stats();
  }
  return out;
}

void writeProbeStatsCsv(std::ostream& out, const std::vector<ProbePointStats>& stats) {
  out << "probe,index,x,y,z,samples";
  for (const char* f : kProbeFields) out << "," << f << "_mean," << f << "_rms";
  out << "\n" << std::setprecision(10);
  for (const ProbePointStats& p : stats) {
    out << p.probe << "," << p.index << "," << p.x << "," << p.y << "," << p.z << "," << p.samples;
    // Spelled out: the stream's own spelling of nan is platform-dependent.
    for (const FieldStats& f : p.fields) {
      for (double v : {f.mean, f.rms}) {
        out << ",";
        if (std::isnan(v)) {
          out << "nan";
        } else {
          out << v;
        }
      }
    }
    out << "\n";
  }
}

std::string probeSummary(const std::vector<ProbePointStats>& stats) {
  std::ostringstream out;
  for (std::size_t begin = 0; begin < stats.size();) {
    std::size_t end = begin;
    while (end < stats.size() && stats[end].probe == stats[begin].probe) ++end;
    const ProbePointStats& first = stats[begin];
    const ProbePointStats& last = stats[end - 1];
    std::size_t minSamples = first.samples, maxSamples = first.samples, unsampled = 0;
    for (std::size_t i = begin; i < end; ++i) {
      minSamples = std::min(minSamples, stats[i].samples);
      maxSamples = std::max(maxSamples, stats[i].samples);
      if (stats[i].samples == 0) ++unsampled;
    }
    out << "probe " << first.probe << ": " << (end - begin) << " point(s), index " << first.index << ".."
        << last.index << ", (" << fmt(first.x) << ", " << fmt(first.y) << ", " << fmt(first.z) << ") to ("
        << fmt(last.x) << ", " << fmt(last.y) << ", " << fmt(last.z) << "), samples per point " << minSamples;
    if (maxSamples != minSamples) out << ".." << maxSamples;
    if (unsampled > 0) out << " (" << unsampled << " never in the fluid)";
    out << "\n";
    out << "  " << std::left << std::setw(6) << "field" << std::right << std::setw(14) << "mean min"
        << std::setw(7) << "index" << std::setw(14) << "mean max" << std::setw(7) << "index" << std::setw(14)
        << "rms max" << std::setw(7) << "index"
        << "\n";
    for (std::size_t f = 0; f < kProbeFields.size(); ++f) {
      // Points never sampled (nan) take no part in the extremes.
      std::optional<std::size_t> lo, hi, rmsHi;
      for (std::size_t i = begin; i < end; ++i) {
        const FieldStats& fs = stats[i].fields[f];
        if (fs.samples == 0) continue;
        if (!lo || fs.mean < stats[*lo].fields[f].mean) lo = i;
        if (!hi || fs.mean > stats[*hi].fields[f].mean) hi = i;
        if (!rmsHi || fs.rms > stats[*rmsHi].fields[f].rms) rmsHi = i;
      }
      out << "  " << std::left << std::setw(6) << kProbeFields[f] << std::right;
      if (!lo) {
        out << std::setw(14) << "no samples"
            << "\n";
        continue;
      }
      out << std::setw(14) << fmt(stats[*lo].fields[f].mean) << std::setw(7) << stats[*lo].index
          << std::setw(14) << fmt(stats[*hi].fields[f].mean) << std::setw(7) << stats[*hi].index
          << std::setw(14) << fmt(stats[*rmsHi].fields[f].rms) << std::setw(7) << stats[*rmsHi].index << "\n";
    }
    begin = end;
  }
  return out.str();
}

nlohmann::ordered_json probeStatsJson(const std::vector<ProbePointStats>& stats) {
  nlohmann::ordered_json probes = nlohmann::ordered_json::array();
  for (const ProbePointStats& p : stats) {
    if (probes.empty() || probes.back()["name"] != p.probe) {
      probes.push_back({{"name", p.probe}, {"points", nlohmann::ordered_json::array()}});
    }
    nlohmann::ordered_json point;
    point["index"] = p.index;
    point["x"] = p.x;
    point["y"] = p.y;
    point["z"] = p.z;
    point["samples"] = p.samples;
    for (std::size_t f = 0; f < kProbeFields.size(); ++f) {
      point[kProbeFields[f]] = {{"mean", numberOrNull(p.fields[f].mean)},
                                {"rms", numberOrNull(p.fields[f].rms)},
                                {"samples", p.fields[f].samples}};
    }
    probes.back()["points"].push_back(point);
  }
  return {{"probes", probes}};
}

}  // namespace vrsph::post
