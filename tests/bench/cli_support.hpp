#pragma once
// Runs the walkmate-bench program itself (the CLI a user runs) from a test, and reads back the
// results.json it writes with a strict JSON parser.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace walkmate::test {

struct CliResult {
  int exit_code = -1;
  std::string err;  ///< what it wrote to stderr
};

/// Runs `walkmate-bench ARGS` (ARGS already shell-quoted), stdout to a log, stderr captured.
inline CliResult run_bench(const std::string& args, const std::filesystem::path& scratch) {
#ifndef WALKMATE_BENCH_EXE
  (void)args;
  (void)scratch;
  return {};
#else
  const std::filesystem::path err = scratch / "stderr.txt";
  const std::string cmd = std::string("'") + WALKMATE_BENCH_EXE + "' " + args + " > '" + (scratch / "stdout.txt").string() +
                          "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  r.err = text.str();
  return r;
#endif
}

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// results.json parsed strictly (nlohmann::json rejects invalid UTF-8 and malformed JSON).
inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

}  // namespace walkmate::test

#ifdef WALKMATE_BENCH_EXE
#define WALKMATE_REQUIRE_BENCH_CLI() (void)0
#else
#define WALKMATE_REQUIRE_BENCH_CLI() GTEST_SKIP() << "walkmate-bench is not built (WALKMATE_BUILD_BENCHMARKS=OFF)"
#endif
