// Reading of the solver's forces CSV and statistics of the drag / lift coefficients.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "InputError.h"

namespace vrsph::post {

// Columns of a forces CSV, sorted by time (rows with a repeated time keep the later row).
struct ForceSeries {
  std::vector<double> time, fx, fy, fz, cd, cl;
  std::size_t size() const { return time.size(); }
};

// Reads a CSV whose header names at least time,fx,fy,fz,cd,cl (any order, case-insensitive, extra
// columns ignored; blank lines and lines starting with '#' skipped). If the header has a `body` or `mk`
// column, `body` selects the rows whose value equals it; without `body` the file must hold one body
// only. `name` is used in error messages ("NAME:LINE: ...").
ForceSeries readForcesCsv(std::istream& in, const std::string& name,
                          const std::optional<std::string>& body = std::nullopt);
ForceSeries readForcesFile(const std::string& path, const std::optional<std::string>& body = std::nullopt);

// The rows with time >= t0.
ForceSeries trimBefore(const ForceSeries& series, double t0);

// The series with cl replaced by the transverse force's magnitude |(fy, fz)| / q, for a body whose
// drag is along x and whose wake plane has no fixed orientation (a sphere: its lift coefficient is
// that magnitude). q = fx / cd, the median over the rows with |cd| above 1e-6 of the largest (the
// solver writes cd = fx / q). Throws InputError when no row has a drag to take q from.
ForceSeries withTransverseLift(const ForceSeries& series);

double mean(const std::vector<double>& v);
// Root mean square of v - mean(v).
double rmsAboutMean(const std::vector<double>& v);
// Half the mean peak-to-peak: (average of local maxima - average of local minima) / 2, each extremum
// refined by the parabola through it and its two neighbours. Returns 0 when there is no maximum or
// no minimum. Meant for smooth (periodic) signals; noise adds spurious extrema.
double halfPeakToPeak(const std::vector<double>& time, const std::vector<double>& v);
// Half the mean peak-to-peak over whole half-cycles: the series is cut into lobes where it crosses
// its mean by more than a quarter of its rms (hysteresis, so a ripple near the mean opens no lobe);
// each lobe gives one extremum (parabola-refined), and the lobes cut by the two ends of the window
// are left out. Returns 0 with fewer than one whole positive and one whole negative lobe.
double lobeHalfPeakToPeak(const std::vector<double>& time, const std::vector<double>& v);

// Frequency from the upward crossings of the mean: a crossing counts when the series passes from
// below mean - threshold to above mean + threshold (threshold a quarter of the rms, as the lobes),
// at the time where it last crossed the mean in between (linear interpolation). frequency =
// (n - 1) / (t_n - t_1) over the n crossings; 0 with fewer than two. Independent of the PSD's bins:
// the window's length, not its resolution, sets its accuracy.
struct CrossingFrequency {
  double frequency = 0.0;
  std::size_t periods = 0;  // n - 1
};
CrossingFrequency upwardCrossingFrequency(const std::vector<double>& time, const std::vector<double>& v);

struct ForceStats {
  std::size_t samples = 0;
  double tStart = 0.0, tEnd = 0.0;
  double cdMean = 0.0, cdRms = 0.0;
  double clMean = 0.0, clRms = 0.0, clAmplitude = 0.0;
  double stFrequency = 0.0;  // Hz, peak of the PSD of Cl
  std::optional<double> st;  // stFrequency * length / velocity
  std::size_t segmentLength = 0, segmentCount = 0;
  double dt = 0.0;                    // spacing of the uniform grid the PSD used
  double frequencyResolution = 0.0;   // Hz, 1 / (segment length): the PSD's resolution
  double periods = 0.0;               // stFrequency times the window's length
  CrossingFrequency crossings;        // of Cl low-passed at 3 stFrequency
  std::optional<double> stCrossings;  // crossings.frequency * length / velocity
};

/// Fewer shedding periods in the window than this and the frequency's resolution is coarse (an
/// eighth of the frequency or worse): the report warns.
constexpr double kFewPeriods = 8.0;

// Statistics of an already trimmed series; length/velocity give the Strouhal number when both set.
// nseg = 0 (the default) takes the whole window as one zero-padded Hann segment
// (paddedPeriodogram); nseg > 0 Welch's method with segments of nseg samples. Throws InputError for
// too few samples.
ForceStats computeStats(const ForceSeries& series, std::optional<double> length = std::nullopt,
                        std::optional<double> velocity = std::nullopt, std::size_t nseg = 0);

}  // namespace vrsph::post
