// In-place stream compaction of the CPU backend's particle arrays.
#pragma once
#include <cstddef>
#include <vector>

namespace vrsph {

/// Keeps the entries whose flag is 0, in order.
template <class T>
void compactArray(std::vector<T>& a, const std::vector<char>& out) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!out[i]) a[k++] = a[i];
  a.resize(k);
}

}  // namespace vrsph
