#pragma once
// Reproducers found by the fuzzers (fuzz/) are kept as files in tests/regressions/data/<harness>/
// and replayed here the way their harness fed them to the parser.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace walkmate::regressions {

inline std::string data_path(const std::string& harness, const std::string& name) {
  return std::string(WALKMATE_SOURCE_DIR) + "/tests/regressions/data/" + harness + "/" + name;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read the reproducer " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A fresh folder for the files one test writes (removed first if a previous run left it).
inline std::filesystem::path scratch_dir(const std::string& test) {
  const auto dir = std::filesystem::temp_directory_path() / ("walkmate_regression_" + test);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

}  // namespace walkmate::regressions
