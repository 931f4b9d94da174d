#include "Spectrum.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace vrsph::post {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double medianSpacing(const std::vector<double>& time) {
  if (time.size() < 2) throw std::invalid_argument("need at least two samples for a time spacing");
  std::vector<double> gaps(time.size() - 1);
  for (std::size_t i = 0; i + 1 < time.size(); ++i) gaps[i] = time[i + 1] - time[i];
  const std::size_t mid = gaps.size() / 2;
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(mid), gaps.end());
  double median = gaps[mid];
  if (gaps.size() % 2 == 0) {
    const double lower = *std::max_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(mid));
    median = 0.5 * (median + lower);
  }
  return median;
}

UniformSeries resampleUniform(const std::vector<double>& time, const std::vector<double>& values) {
  if (time.size() != values.size()) throw std::invalid_argument("time and values differ in length");
  for (std::size_t i = 0; i + 1 < time.size(); ++i) {
    if (!(time[i + 1] > time[i])) throw std::invalid_argument("sample times must be strictly increasing");
  }
  UniformSeries out;
  out.dt = medianSpacing(time);
  out.t0 = time.front();
  const double span = time.back() - time.front();
  const auto n = static_cast<std::size_t>(std::floor(span / out.dt * (1.0 + 1e-12))) + 1;
  out.values.resize(n);
  std::size_t j = 0;  // time[j] <= t < time[j + 1]
  for (std::size_t i = 0; i < n; ++i) {
    const double t = std::min(out.t0 + static_cast<double>(i) * out.dt, time.back());
    while (j + 2 < time.size() && time[j + 1] <= t) ++j;
    const double w = (t - time[j]) / (time[j + 1] - time[j]);
    out.values[i] = (1.0 - w) * values[j] + w * values[j + 1];
  }
  return out;
}

std::size_t defaultSegmentLength(std::size_t n) {
  std::size_t nseg = 64;
  while (nseg * 2 <= n / 4) nseg *= 2;
  return nseg;
}

namespace {
Psd welchPsdPadded(const UniformSeries& series, std::size_t nseg, std::size_t nfft) {
  const std::size_t n = series.values.size();
  if (nseg == 0) nseg = defaultSegmentLength(n);
  if (nseg < 4) throw std::invalid_argument("Welch segment length must be at least 4");
  if (nseg > n) {
    throw std::invalid_argument("series has " + std::to_string(n) +
                                " samples, fewer than the segment length " + std::to_string(nseg));
  }
  if (!(series.dt > 0.0)) throw std::invalid_argument("sample spacing must be positive");

  std::vector<double> window(nseg);
  double windowPower = 0.0;
  for (std::size_t i = 0; i < nseg; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / static_cast<double>(nseg));
    windowPower += window[i] * window[i];
  }

  nfft = std::max(nfft, nseg);
  const std::size_t nbins = nfft / 2 + 1;
  std::vector<double> in(nfft, 0.0);  // zero beyond the segment
  std::vector<std::complex<double>> out(nbins);
  fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(nfft), in.data(),
                                        reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  if (plan == nullptr) throw std::runtime_error("FFTW could not create a plan");

  Psd psd;
  psd.segmentLength = nseg;
  psd.dt = series.dt;
  psd.power.assign(nbins, 0.0);
  const std::size_t hop = nseg / 2;
  for (std::size_t start = 0; start + nseg <= n; start += hop) {
    double segMean = 0.0;
    for (std::size_t i = 0; i < nseg; ++i) segMean += series.values[start + i];
    segMean /= static_cast<double>(nseg);
    for (std::size_t i = 0; i < nseg; ++i) in[i] = (series.values[start + i] - segMean) * window[i];
    fftw_execute(plan);
    for (std::size_t k = 0; k < nbins; ++k) psd.power[k] += std::norm(out[k]);
    ++psd.segmentCount;
  }
  fftw_destroy_plan(plan);

  // One-sided density: |X|^2 dt / sum(w^2), doubled except at DC and (even nseg) Nyquist.
  const double scale = series.dt / (windowPower * static_cast<double>(psd.segmentCount));
  const double df = 1.0 / (static_cast<double>(nfft) * series.dt);
  psd.fftLength = nfft;
  psd.resolution = 1.0 / (static_cast<double>(nseg) * series.dt);
  psd.frequency.resize(nbins);
  for (std::size_t k = 0; k < nbins; ++k) {
    const bool edge = k == 0 || (nfft % 2 == 0 && k == nbins - 1);
    psd.power[k] *= scale * (edge ? 1.0 : 2.0);
    psd.frequency[k] = static_cast<double>(k) * df;
  }
  return psd;
}

}  // namespace

Psd welchPsd(const UniformSeries& series, std::size_t nseg) {
  if (nseg == 0) nseg = defaultSegmentLength(series.values.size());
  return welchPsdPadded(series, nseg, nseg);
}

Psd paddedPeriodogram(const UniformSeries& series, std::size_t pad) {
  std::size_t nfft = 1;
  while (nfft < series.values.size()) nfft *= 2;
  return welchPsdPadded(series, series.values.size(), std::max<std::size_t>(pad, 1) * nfft);
}

Psd welchPsd(const std::vector<double>& time, const std::vector<double>& values, std::size_t nseg) {
  return welchPsd(resampleUniform(time, values), nseg);
}

double peakFrequency(const Psd& psd) {
  const std::size_t nbins = psd.power.size();
  if (nbins < 2) return 0.0;
  std::size_t best = 1;
  for (std::size_t k = 2; k < nbins; ++k) {
    if (psd.power[k] > psd.power[best]) best = k;
  }
  if (!(psd.power[best] > 0.0)) return 0.0;
  const double df = psd.frequency[1] - psd.frequency[0];
  double offset = 0.0;
  if (best + 1 < nbins && psd.power[best - 1] > 0.0 && psd.power[best + 1] > 0.0) {
    const double a = std::log(psd.power[best - 1]);
    const double b = std::log(psd.power[best]);
    const double c = std::log(psd.power[best + 1]);
    const double denom = a - 2.0 * b + c;
    if (denom < 0.0) offset = std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
  }
  return (static_cast<double>(best) + offset) * df;
}

}  // namespace vrsph::post

namespace vrsph::post {

UniformSeries lowPass(const UniformSeries& series, double cutoff) {
  const std::size_t n = series.values.size();
  if (n < 4 || !(series.dt > 0.0) || !(cutoff > 0.0)) return series;
  // The series followed by its mirror image: its periodic extension has no jump where the window's
  // end meets its start, so the cut-off leaves no ringing there.
  const std::size_t m = 2 * n, nbins = m / 2 + 1;
  std::vector<double> data(series.values);
  data.insert(data.end(), series.values.rbegin(), series.values.rend());
  std::vector<std::complex<double>> spec(nbins);
  fftw_plan fwd = fftw_plan_dft_r2c_1d(static_cast<int>(m), data.data(),
                                       reinterpret_cast<fftw_complex*>(spec.data()), FFTW_ESTIMATE);
  fftw_plan inv = fftw_plan_dft_c2r_1d(static_cast<int>(m), reinterpret_cast<fftw_complex*>(spec.data()),
                                       data.data(), FFTW_ESTIMATE);
  if (fwd == nullptr || inv == nullptr) throw std::runtime_error("FFTW could not create a plan");
  fftw_execute(fwd);
  const double df = 1.0 / (static_cast<double>(m) * series.dt);
  for (std::size_t k = 0; k < nbins; ++k)
    if (static_cast<double>(k) * df > cutoff) spec[k] = 0.0;
  fftw_execute(inv);  // c2r overwrites spec and scales by m
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(inv);
  data.resize(n);
  UniformSeries out{series.t0, series.dt, std::move(data)};
  for (double& v : out.values) v /= static_cast<double>(m);
  return out;
}

}  // namespace vrsph::post
