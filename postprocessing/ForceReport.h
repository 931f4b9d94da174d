// Output of force statistics: the JSON object of `vrsph-post forces` and the normalised PSD CSV.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "ForceSeries.h"
#include "Spectrum.h"

namespace vrsph::post {

// samples, t_start, t_end, cd_mean, cd_rms, cl_mean, cl_rms, cl_amplitude, st_frequency, st (when
// known), psd {dt, segment_length, segments, frequency_resolution, periods_in_window} and
// zero_crossings {frequency, periods, st (when known)}.
nlohmann::ordered_json statsJson(const ForceStats& st);

// "frequency,psd" with psd divided by its maximum (all 0 for a zero spectrum).
void writeNormalisedPsd(std::ostream& out, const Psd& psd);

}  // namespace vrsph::post
