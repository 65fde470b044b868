#pragma once
// Shared helpers of the libFuzzer harnesses: the fuzzed bytes go to files in one private temp
// folder per process (most walkmate parsers take a path), and the one expected outcome of bad
// input, walkmate::InputError, is swallowed. Anything else that escapes (another exception
// type, a crash, a sanitizer report) is a finding: libFuzzer stops and saves the input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "walkmate/core/error.hpp"

namespace walkmate::fuzz {

/// A folder under $TMPDIR (or /tmp) removed at exit; one per process so parallel jobs and
/// the CI's harnesses never share files.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/walkmate-fuzz-XXXXXX";
    if (mkdtemp(tmpl.data()) == nullptr) std::abort();  // no folder: nothing can be fuzzed
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline const TempDir& temp_dir() {
  static const TempDir dir;
  return dir;
}

/// Writes bytes to name in the temp folder and returns its path.
inline std::string write_temp(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = temp_dir().file(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness itself is broken, not the parser
  return path;
}

inline std::string write_temp(const std::string& name, std::string_view text) {
  return write_temp(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs f; InputError is the documented answer to bad input and is not a finding. Its message
/// must still name the file: a message without it would not be "a clear error".
template <typename F>
void expect_input_error_only(const std::string& file, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (e.file().empty() && file.size() > 0) __builtin_trap();
    if (std::string_view(e.what()).empty()) __builtin_trap();
  }
}

}  // namespace walkmate::fuzz
