// An error in a case that the user can act on: file, line, element, what was expected.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "case/CaseDef.h"

namespace vrsph {

class CaseError : public std::runtime_error {
 public:
  CaseError(const SourceLoc& loc, const std::string& what)
      : std::runtime_error(format(loc, what)), loc_(loc) {}
  explicit CaseError(const std::string& what) : std::runtime_error(what) {}
  const SourceLoc& loc() const { return loc_; }
  /// The warnings gathered before the error (readCaseXml fills them), so that a refused case also
  /// shows what else the reader had to say about it rather than one problem per attempt.
  const std::vector<std::string>& warnings() const { return warnings_; }
  void setWarnings(std::vector<std::string> w) { warnings_ = std::move(w); }

 private:
  static std::string format(const SourceLoc& loc, const std::string& what) {
    std::string s = loc.file;
    if (loc.line > 0) s += ":" + std::to_string(loc.line);
    if (!loc.element.empty()) s += ": <" + loc.element + ">";
    return s + ": " + what;
  }
  SourceLoc loc_;
  std::vector<std::string> warnings_;
};

}  // namespace vrsph
