#include "ForceReport.h"

#include <algorithm>
#include <iomanip>

namespace vrsph::post {

nlohmann::ordered_json statsJson(const ForceStats& st) {
  nlohmann::ordered_json j;
  j["samples"] = st.samples;
  j["t_start"] = st.tStart;
  j["t_end"] = st.tEnd;
  j["cd_mean"] = st.cdMean;
  j["cd_rms"] = st.cdRms;
  j["cl_mean"] = st.clMean;
  j["cl_rms"] = st.clRms;
  j["cl_amplitude"] = st.clAmplitude;
  j["st_frequency"] = st.stFrequency;
  if (st.st) j["st"] = *st.st;
  j["psd"] = {{"dt", st.dt},
              {"segment_length", st.segmentLength},
              {"segments", st.segmentCount},
              {"frequency_resolution", st.frequencyResolution},
              {"periods_in_window", st.periods}};
  nlohmann::ordered_json zc = {{"frequency", st.crossings.frequency}, {"periods", st.crossings.periods}};
  if (st.stCrossings) zc["st"] = *st.stCrossings;
  j["zero_crossings"] = zc;
  if (st.stFrequency > 0 && st.frequencyResolution > st.stFrequency / kFewPeriods)
    j["warning"] = "the PSD's frequency resolution (" + std::to_string(st.frequencyResolution) +
                   " Hz) is coarse against its peak (" + std::to_string(st.stFrequency) +
                   " Hz): use a longer window, or a larger --nseg";
  return j;
}

void writeNormalisedPsd(std::ostream& out, const Psd& psd) {
  const double peak = psd.power.empty() ? 0.0 : *std::max_element(psd.power.begin(), psd.power.end());
  out << "frequency,psd\n" << std::setprecision(10);
  for (std::size_t k = 0; k < psd.power.size(); ++k) {
    out << psd.frequency[k] << "," << (peak > 0.0 ? psd.power[k] / peak : 0.0) << "\n";
  }
}

}  // namespace vrsph::post
