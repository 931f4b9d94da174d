// An error in a case that the user can act on: file, line, element, what was expected.
#pragma once
#include <stdexcept>
#include <string>

#include "case/CaseDef.h"

namespace vrsph {

class CaseError : public std::runtime_error {
 public:
  CaseError(const SourceLoc& loc, const std::string& what)
      : std::runtime_error(format(loc, what)), loc_(loc) {}
  explicit CaseError(const std::string& what) : std::runtime_error(what) {}
  const SourceLoc& loc() const { return loc_; }

 private:
  static std::string format(const SourceLoc& loc, const std::string& what) {
    std::string s = loc.file;
    if (loc.line > 0) s += ":" + std::to_string(loc.line);
    if (!loc.element.empty()) s += ": <" + loc.element + ">";
    return s + ": " + what;
  }
  SourceLoc loc_;
};

}  // namespace vrsph
