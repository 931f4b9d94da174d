// Thrown when a run goes unstable: carries the diagnosis the user reads.
#pragma once
#include <stdexcept>
#include <string>

namespace vrsph {

class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vrsph
