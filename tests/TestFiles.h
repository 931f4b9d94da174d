// Test helpers for tests that write case files: a temporary folder per test and the line of a
// text in a file, to check the file:line of error messages.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace vrsph::test {

/// 1-based line of the first occurrence of needle in text.
inline int lineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

/// A fresh folder under the system's temporary directory, named after prefix and the running test.
inline std::filesystem::path testTempDir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace vrsph::test
