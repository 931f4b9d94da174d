// forces.csv of a run: one row per step and body with the fluid's force and moment on the body
// and its drag and lift coefficients, Cd = 2 F.drag / (rho U^2 A), Cl = 2 F.lift / (rho U^2 A),
// through a CsvLog so that a restart continues the file. Does nothing for a case without bodies.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "case/CaseDef.h"
#include "core/Subdomain.h"
#include "io/CsvLog.h"

namespace vrsph {

class ForceOutput {
 public:
  static constexpr const char* kHeader = "time,body,fx,fy,fz,mx,my,mz,cd,cl";

  ForceOutput(const std::string& outDir, const CaseDef& c);

  bool active() const { return csv_ != nullptr; }
  /// Appends each body's load from the subdomain that holds it, when that subdomain has stepped;
  /// the rows wait for commit() (the end of the global step), or go with discard().
  void record(const std::vector<Subdomain*>& sds);
  void commit();
  /// Drops the rows recorded since the last commit (a global step that starts again).
  void discard();
  void resume(double t);
  void flush();

 private:
  std::vector<BodyDef> bodies_;
  real rho0_ = 0;
  std::vector<double> lastTime_;       // per body: the time of the last row recorded
  std::vector<double> committedTime_;  // ... and of the last row committed
  std::unique_ptr<CsvLog> csv_;
};

}  // namespace vrsph
