// Bad input to vrsph-post: unreadable file, missing column, malformed row, too few samples.
#pragma once

#include <stdexcept>

namespace vrsph::post {

// vrsph-post exits 2 on it; messages start with "FILE:LINE: " where a line is at fault.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vrsph::post
