#include "ForceComparison.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ForceReport.h"

namespace vrsph::post {

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

ForceComparison::ForceComparison(std::array<std::string, 2> labels, std::array<std::string, 2> files,
                                 std::array<ForceStats, 2> stats)
    : labels_(std::move(labels)), files_(std::move(files)), stats_(stats) {
  const auto add = [&](const char* name, double ForceStats::*field) {
    rows_.push_back({name, stats_[0].*field, stats_[1].*field, std::nullopt});
  };
  add("cd_mean", &ForceStats::cdMean);
  add("cd_rms", &ForceStats::cdRms);
  add("cl_mean", &ForceStats::clMean);
  add("cl_rms", &ForceStats::clRms);
  add("cl_amplitude", &ForceStats::clAmplitude);
  add("st_frequency", &ForceStats::stFrequency);
  if (stats_[0].st && stats_[1].st) rows_.push_back({"st", *stats_[0].st, *stats_[1].st, std::nullopt});
  if (stats_[0].stCrossings && stats_[1].stCrossings)
    rows_.push_back({"st_crossings", *stats_[0].stCrossings, *stats_[1].stCrossings, std::nullopt});
  for (ComparisonRow& r : rows_) {
    if (r.a != 0.0) r.relDiffPercent = 100.0 * (r.b - r.a) / r.a;
  }
}

const ComparisonRow& ForceComparison::row(const std::string& quantity) const {
  const auto it = std::find_if(rows_.begin(), rows_.end(),
                               [&](const ComparisonRow& r) { return r.quantity == quantity; });
  if (it == rows_.end()) throw std::out_of_range("no comparison row '" + quantity + "'");
  return *it;
}

std::string ForceComparison::table() const {
  std::ostringstream out;
  const int labelWidth = static_cast<int>(std::max(labels_[0].size(), labels_[1].size()));
  for (std::size_t i = 0; i < 2; ++i) {
    out << std::left << std::setw(labelWidth) << labels_[i] << "  " << files_[i] << "  (t "
        << stats_[i].tStart << " .. " << stats_[i].tEnd << ", " << stats_[i].samples << " samples)\n";
  }
  const int w = std::max(14, labelWidth + 2);
  out << "\n"
      << std::left << std::setw(14) << "quantity" << std::right << std::setw(w) << labels_[0] << std::setw(w)
      << labels_[1] << std::setw(14) << "(B-A)/A %"
      << "\n";
  for (const ComparisonRow& r : rows_) {
    std::string diff = "n/a";
    if (r.relDiffPercent) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%+.3f", *r.relDiffPercent);
      diff = buf;
    }
    out << std::left << std::setw(14) << r.quantity << std::right << std::setw(w) << formatNumber(r.a)
        << std::setw(w) << formatNumber(r.b) << std::setw(14) << diff << "\n";
  }
  return out.str();
}

nlohmann::ordered_json ForceComparison::json() const {
  nlohmann::ordered_json j;
  j["runs"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < 2; ++i) {
    nlohmann::ordered_json run;
    run["label"] = labels_[i];
    run["file"] = files_[i];
    run.update(statsJson(stats_[i]));
    j["runs"].push_back(run);
  }
  j["rows"] = nlohmann::ordered_json::array();
  for (const ComparisonRow& r : rows_) {
    nlohmann::ordered_json row;
    row["quantity"] = r.quantity;
    row["a"] = r.a;
    row["b"] = r.b;
    row["rel_diff_percent"] = r.relDiffPercent ? nlohmann::ordered_json(*r.relDiffPercent) : nullptr;
    j["rows"].push_back(row);
  }
  return j;
}

void ForceComparison::writeCsv(std::ostream& out) const {
  out << "quantity," << labels_[0] << "," << labels_[1] << ",rel_diff_percent\n" << std::setprecision(10);
  for (const ComparisonRow& r : rows_) {
    out << r.quantity << "," << r.a << "," << r.b << ",";
    if (r.relDiffPercent) out << *r.relDiffPercent;
    out << "\n";
  }
}

}  // namespace vrsph::post
