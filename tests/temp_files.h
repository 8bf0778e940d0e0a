// Test helper: files in a fresh folder under ::testing::TempDir(), never in the working directory.
#ifndef ODOLAB_TESTS_TEMP_FILES_H_
#define ODOLAB_TESTS_TEMP_FILES_H_

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace odolab::testing {

// Returns a new empty folder unique to the running test.
inline std::filesystem::path FreshDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "odolab" /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes 'contents' to 'path' and returns the path as a string.
inline std::string WriteFile(const std::filesystem::path& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
  return path.string();
}

// Returns the whole contents of 'path' (empty when it cannot be read).
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace odolab::testing

#endif  // ODOLAB_TESTS_TEMP_FILES_H_
