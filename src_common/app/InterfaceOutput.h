// interfaces.csv of a variable-resolution run: per interface side and output time, the particles
// created, removed and converted each way there since the start, and the mass that flowed into
// and out of the buffer through its far edge and the momentum it carried, through a CsvLog so that
// a restart continues the file. Does nothing for a single-resolution run.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "io/CsvLog.h"
#include "src_mr/VresCoupler.h"

namespace vrsph {

class InterfaceOutput {
 public:
  static constexpr const char* kHeader =
      "time,subdomain,interface,partner,created,removed,to_buffer,to_fluid,mass_in,mass_out,momentum_in_x,"
      "momentum_in_y,momentum_in_z,momentum_out_x,momentum_out_y,momentum_out_z";

  InterfaceOutput(const std::string& outDir, const VresCoupler* coupler);
  void write(double t);
  void resume(double t);
  void flush();
  /// The counters as run.json's "interfaces" (null without a coupler).
  nlohmann::json summary() const;

 private:
  const VresCoupler* coupler_;
  std::unique_ptr<CsvLog> csv_;
};

}  // namespace vrsph
