// Where a value came from, so that a later check can point the user at it.
#pragma once
#include <string>

namespace vrsph {

struct SourceLoc {
  std::string file;
  int line = 0;
  std::string element;
};

}  // namespace vrsph
