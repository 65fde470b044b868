#pragma once
// Files the session tests write and read back: a fresh folder per test under the system's
// temporary folder (one per process, so parallel ctest runs do not share it).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace walkmate::session::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty folder <tmp>/<prefix>_<pid>/<name>.
inline std::filesystem::path scratch(const std::string& prefix, const char* name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace walkmate::session::test
