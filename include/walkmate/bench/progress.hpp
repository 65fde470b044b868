#pragma once
// Progress of a long benchmark run (a campaign of thousands of runs): what has been done, how
// fast, when it will end, and how it is going so far.
#include <cstddef>
#include <cstdio>

#include <string>

namespace walkmate::bench {

/// How far a run has got, counted in runs (rows of results.json).
struct Progress {
  std::size_t done = 0, total = 0;
  std::size_t successes = 0;
  std::size_t with_collisions = 0;  ///< runs with at least one collision
  std::size_t errors = 0;           ///< runs that could not run
  double elapsed_s = 0.0;           ///< wall-clock time since the run started
};

/// One line, e.g. "[ 120/2000]  6 %  3.4 runs/s  ETA 9m12s  110 ok  3 collided  1 error".
std::string format_progress(const Progress& p);

/// Writes progress to a stream: on a terminal one line rewritten in place (at most 10 times a
/// second), otherwise a plain line every `interval_s` seconds; the last update always shows.
class ProgressPrinter {
 public:
  ProgressPrinter(std::FILE* out, bool terminal, double interval_s = 5.0);
  void update(const Progress& p);

 private:
  std::FILE* out_;
  bool terminal_;
  double interval_s_;
  double last_print_s_ = -1.0;
};

}  // namespace walkmate::bench
