// Power spectral density of a force-coefficient time series (Welch's method) and its peak frequency.
#pragma once

#include <cstddef>
#include <vector>

namespace vrsph::post {

// A series sampled on a uniform time grid t = t0 + i * dt.
struct UniformSeries {
  double t0 = 0.0;
  double dt = 0.0;
  std::vector<double> values;
};

// One-sided power spectral density; frequency[k] = k * df, k = 0 .. nseg/2.
struct Psd {
  std::vector<double> frequency;
  std::vector<double> power;
  std::size_t segmentLength = 0;
  std::size_t segmentCount = 0;
  std::size_t fftLength = 0;  // segmentLength, or more with zero padding (finer bins, same resolution)
  double dt = 0.0;
  double resolution = 0.0;  // 1 / (segmentLength dt): two tones closer than this are not told apart
};

// Median of the spacings of increasing sample times (throws std::invalid_argument for < 2 samples).
double medianSpacing(const std::vector<double>& time);

// Resamples (time, values) onto a uniform grid from time.front() with dt = median spacing, by linear
// interpolation. Times must be strictly increasing.
UniformSeries resampleUniform(const std::vector<double>& time, const std::vector<double>& values);

// Default Welch segment length: the largest power of two <= n / 4, but at least 64.
std::size_t defaultSegmentLength(std::size_t n);

// Welch PSD of a uniformly sampled series: Hann window, segments of nseg samples (0: default),
// 50% overlap, each segment's mean removed. Throws std::invalid_argument when nseg > n or nseg < 4.
Psd welchPsd(const UniformSeries& series, std::size_t nseg = 0);

// Convenience: resample (uneven) samples, then welchPsd.
Psd welchPsd(const std::vector<double>& time, const std::vector<double>& values, std::size_t nseg = 0);

// The whole series as one Hann-windowed segment, zero-padded to `pad` times the next power of two:
// the frequency resolution of the full window, and bins fine enough for the peak refinement to
// place a tone to a small fraction of it. The default for a Strouhal frequency, where Welch's
// shorter segments trade resolution (0.117 Hz for an 8.6 s segment) for a smoother spectrum.
Psd paddedPeriodogram(const UniformSeries& series, std::size_t pad = 8);

// Frequency of the PSD maximum (DC bin excluded), refined by fitting a parabola to the log-PSD of the
// maximum bin and its two neighbours. Returns 0 for a flat or empty spectrum.
double peakFrequency(const Psd& psd);

// The series with every Fourier component above `cutoff` (Hz) removed (FFTW, on the series and its
// mirror image, so that the two ends do not ring against each other). Returned unchanged for fewer
// than 4 samples or cutoff <= 0.
UniformSeries lowPass(const UniformSeries& series, double cutoff);

}  // namespace vrsph::post
