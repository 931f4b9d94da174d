#include "ForceSeries.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>

#include "CsvReader.h"
#include "Spectrum.h"

namespace vrsph::post {
namespace {

constexpr std::array<const char*, 6> kColumns = {"time", "fx", "fy", "fz", "cd", "cl"};

struct Row {
  std::array<double, 6> v;
  std::size_t order;
};

}  // namespace

ForceSeries readForcesCsv(std::istream& in, const std::string& name, const std::optional<std::string>& body) {
  CsvReader csv(in, name);
  std::array<std::size_t, 6> index{};
  for (std::size_t c = 0; c < kColumns.size(); ++c) index[c] = csv.required(kColumns[c]);
  std::optional<std::size_t> bodyIndex = csv.find("body");
  if (!bodyIndex) bodyIndex = csv.find("mk");
  if (body && !bodyIndex) throw InputError(name + ": --body given but the file has no 'body' or 'mk' column");

  std::vector<Row> rows;
  std::set<std::string> bodiesSeen;
  while (csv.next()) {
    if (bodyIndex) {
      const std::string& b = csv.field(*bodyIndex);
      if (body && b != *body) continue;
      bodiesSeen.insert(b);
    }
    Row row{};
    row.order = rows.size();
    for (std::size_t c = 0; c < kColumns.size(); ++c) row.v[c] = csv.number(index[c]);
    rows.push_back(row);
  }
  if (!body && bodiesSeen.size() > 1) {
    throw InputError(name + ": the file holds " + std::to_string(bodiesSeen.size()) +
                     " bodies; choose one with --body");
  }
  if (body && rows.empty()) throw InputError(name + ": no rows for body '" + *body + "'");

  // Sort by time; for repeated times (e.g. a restart overlap) keep the row written last.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.v[0] < b.v[0]; });
  ForceSeries s;
  std::vector<double>* cols[6] = {&s.time, &s.fx, &s.fy, &s.fz, &s.cd, &s.cl};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i + 1 < rows.size() && rows[i + 1].v[0] == rows[i].v[0]) continue;
    for (std::size_t c = 0; c < 6; ++c) cols[c]->push_back(rows[i].v[c]);
  }
  return s;
}

ForceSeries withTransverseLift(const ForceSeries& series) {
  double cdMax = 0;
  for (double c : series.cd) cdMax = std::max(cdMax, std::abs(c));
  std::vector<double> q;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (std::abs(series.cd[i]) > 1e-6 * cdMax) q.push_back(series.fx[i] / series.cd[i]);
  if (q.empty()) throw InputError("no row with a drag coefficient to take the dynamic pressure from");
  std::nth_element(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(q.size() / 2), q.end());
  const double qRef = q[q.size() / 2];
  ForceSeries out = series;
  for (std::size_t i = 0; i < out.size(); ++i) out.cl[i] = std::hypot(out.fy[i], out.fz[i]) / qRef;
  return out;
}

ForceSeries readForcesFile(const std::string& path, const std::optional<std::string>& body) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return readForcesCsv(in, path, body);
}

ForceSeries trimBefore(const ForceSeries& series, double t0) {
  ForceSeries out;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series.time[i] < t0) continue;
    out.time.push_back(series.time[i]);
    out.fx.push_back(series.fx[i]);
    out.fy.push_back(series.fy[i]);
    out.fz.push_back(series.fz[i]);
    out.cd.push_back(series.cd[i]);
    out.cl.push_back(series.cl[i]);
  }
  return out;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double rmsAboutMean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const double m = mean(v);
  double sum = 0.0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size()));
}

namespace {

// The extremum at sample i refined by the vertex of the parabola through i and its two neighbours
// (possibly unevenly spaced); v[i] itself at either end of the series.
double refinedPeak(const std::vector<double>& time, const std::vector<double>& v, std::size_t i) {
  if (i == 0 || i + 1 >= v.size()) return v[i];
  const double x0 = time[i - 1] - time[i], x2 = time[i + 1] - time[i];
  const double d0 = (v[i - 1] - v[i]) / x0, d2 = (v[i + 1] - v[i]) / x2;
  const double a = (d2 - d0) / (x2 - x0);  // y = v[i] + b x + a x^2
  const double b = d0 - a * x0;
  if (a == 0.0) return v[i];
  const double xv = -b / (2.0 * a);
  return xv > x0 && xv < x2 ? v[i] - b * b / (4.0 * a) : v[i];
}

}  // namespace

double halfPeakToPeak(const std::vector<double>& time, const std::vector<double>& v) {
  double maxSum = 0.0, minSum = 0.0;
  std::size_t maxCount = 0, minCount = 0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const bool isMax = v[i] > v[i - 1] && v[i] >= v[i + 1];
    const bool isMin = v[i] < v[i - 1] && v[i] <= v[i + 1];
    if (!isMax && !isMin) continue;
    const double peak = refinedPeak(time, v, i);
    if (isMax) {
      maxSum += peak;
      ++maxCount;
    } else {
      minSum += peak;
      ++minCount;
    }
  }
  if (maxCount == 0 || minCount == 0) return 0.0;
  return 0.5 * (maxSum / static_cast<double>(maxCount) - minSum / static_cast<double>(minCount));
}

double lobeHalfPeakToPeak(const std::vector<double>& time, const std::vector<double>& v) {
  const double m = mean(v), threshold = 0.25 * rmsAboutMean(v);
  double maxSum = 0.0, minSum = 0.0;
  std::size_t maxCount = 0, minCount = 0;
  int sign = 0;             // the lobe the series is in: +1 above, -1 below the mean, 0 not yet known
  bool whole = false;       // the current lobe began inside the window
  std::size_t extreme = 0;  // its extremum so far
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = v[i] - m;
    const int now = x > threshold ? 1 : (x < -threshold ? -1 : 0);
    if (now != 0 && now != sign) {  // a new lobe: the one it ends was whole unless the window cut it
      if (whole && sign > 0) maxSum += refinedPeak(time, v, extreme), ++maxCount;
      if (whole && sign < 0) minSum += refinedPeak(time, v, extreme), ++minCount;
      // Whole unless it is the first and the window opened inside it (i == 0: no band crossed).
      whole = sign != 0 || i > 0;
      sign = now;
      extreme = i;
    }
    if (sign > 0 && v[i] > v[extreme]) extreme = i;
    if (sign < 0 && v[i] < v[extreme]) extreme = i;
  }
  if (maxCount == 0 || minCount == 0) return 0.0;
  return 0.5 * (maxSum / static_cast<double>(maxCount) - minSum / static_cast<double>(minCount));
}

CrossingFrequency upwardCrossingFrequency(const std::vector<double>& time, const std::vector<double>& v) {
  const double m = mean(v), threshold = 0.25 * rmsAboutMean(v);
  std::vector<double> at;
  // Armed once below the band: the next entry into the band above counts, at the last upward
  // mean crossing, which lies between the two (a signal below -threshold must cross the mean).
  bool armed = false;
  double lastUp = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = v[i] - m;
    if (i > 0 && v[i - 1] - m <= 0.0 && x > 0.0) {
      const double x0 = v[i - 1] - m;
      lastUp = time[i - 1] + (time[i] - time[i - 1]) * (-x0 / (x - x0));
    }
    if (x < -threshold) armed = true;
    if (x > threshold && armed) {
      at.push_back(lastUp);
      armed = false;
    }
  }
  CrossingFrequency c;
  if (at.size() < 2) return c;
  c.periods = at.size() - 1;
  c.frequency = static_cast<double>(c.periods) / (at.back() - at.front());
  return c;
}

ForceStats computeStats(const ForceSeries& series, std::optional<double> length,
                        std::optional<double> velocity, std::size_t nseg) {
  ForceStats st;
  st.samples = series.size();
  if (st.samples < 64) {
    throw InputError("only " + std::to_string(st.samples) + " samples after --from; at least 64 are needed");
  }
  st.tStart = series.time.front();
  st.tEnd = series.time.back();
  st.cdMean = mean(series.cd);
  st.cdRms = rmsAboutMean(series.cd);
  st.clMean = mean(series.cl);
  st.clRms = rmsAboutMean(series.cl);
  Psd psd;
  try {
    psd = nseg == 0 ? paddedPeriodogram(resampleUniform(series.time, series.cl))
                    : welchPsd(series.time, series.cl, nseg);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("PSD: ") + e.what());
  }
  st.stFrequency = peakFrequency(psd);
  // Force noise of a particle method adds spurious extrema: take the peaks of Cl low-passed at
  // three times its shedding frequency (the fundamental and its first harmonics kept).
  if (st.stFrequency > 0.0) {
    const UniformSeries u = lowPass(resampleUniform(series.time, series.cl), 3.0 * st.stFrequency);
    std::vector<double> t(u.values.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = u.t0 + static_cast<double>(i) * u.dt;
    st.clAmplitude = lobeHalfPeakToPeak(t, u.values);
    if (st.clAmplitude == 0.0) st.clAmplitude = halfPeakToPeak(t, u.values);  // less than a cycle
    st.crossings = upwardCrossingFrequency(t, u.values);
  } else {
    st.clAmplitude = halfPeakToPeak(series.time, series.cl);
  }
  st.segmentLength = psd.segmentLength;
  st.segmentCount = psd.segmentCount;
  st.dt = psd.dt;
  st.frequencyResolution = psd.resolution;
  st.periods = st.stFrequency * (st.tEnd - st.tStart);
  if (length && velocity && *velocity != 0.0) {
    st.st = st.stFrequency * *length / *velocity;
    if (st.crossings.periods > 0) st.stCrossings = st.crossings.frequency * *length / *velocity;
  }
  return st;
}

}  // namespace vrsph::post
