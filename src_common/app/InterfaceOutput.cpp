#include "app/InterfaceOutput.h"

#include <cstdio>

namespace vrsph {

InterfaceOutput::InterfaceOutput(const std::string& outDir, const VresCoupler* coupler) : coupler_(coupler) {
  if (coupler_) csv_ = std::make_unique<CsvLog>(outDir + "/interfaces.csv", kHeader);
}

void InterfaceOutput::write(double t) {
  if (!csv_) return;
  std::string rows;
  char line[512];
  for (const VresCoupler::InterfaceStats& s : coupler_->stats()) {
    std::snprintf(line, sizeof line,
                  "%.15g,%d,%d,%d,%llu,%llu,%llu,%llu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t,
                  s.subdomain, s.iface, s.partner, static_cast<unsigned long long>(s.created),
                  static_cast<unsigned long long>(s.removed), static_cast<unsigned long long>(s.toBuffer),
                  static_cast<unsigned long long>(s.toFluid), s.massIn, s.massOut, s.momentumIn.x,
                  s.momentumIn.y, s.momentumIn.z, s.momentumOut.x, s.momentumOut.y, s.momentumOut.z);
    rows += line;
  }
  csv_->append(rows);
}

void InterfaceOutput::resume(double t) {
  if (csv_) csv_->resume(t);
}

void InterfaceOutput::flush() {
  if (csv_) csv_->flush();
}

nlohmann::json InterfaceOutput::summary() const {
  if (!coupler_) return nullptr;
  nlohmann::json list = nlohmann::json::array();
  for (const VresCoupler::InterfaceStats& s : coupler_->stats())
    list.push_back({{"subdomain", s.subdomain},
                    {"interface", s.iface},
                    {"partner", s.partner},
                    {"created", s.created},
                    {"removed", s.removed},
                    {"to_buffer", s.toBuffer},
                    {"to_fluid", s.toFluid},
                    {"mass_in", s.massIn},
                    {"mass_out", s.massOut},
                    {"momentum_in", {s.momentumIn.x, s.momentumIn.y, s.momentumIn.z}},
                    {"momentum_out", {s.momentumOut.x, s.momentumOut.y, s.momentumOut.z}},
                    {"buffer_samples", s.sampled},
                    {"buffer_samples_below_order", s.lowered},
                    {"buffer_fallback_rate", s.sampled > 0 ? double(s.lowered) / double(s.sampled) : 0.0}});
  return list;
}

}  // namespace vrsph
