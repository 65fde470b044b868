#include "walkmate/bench/progress.hpp"

#include <algorithm>
#include <cmath>

namespace walkmate::bench {

namespace {
// 75 -> "1m15s", 4000 -> "1h06m40s".
std::string duration_text(double s) {
  const long t = std::lround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", t / 3600, (t / 60) % 60, t % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}
}  // namespace

std::string format_progress(const Progress& p) {
  const int width = static_cast<int>(std::to_string(p.total).size());
  char head[96];
  const double percent = p.total > 0 ? 100.0 * static_cast<double>(p.done) / static_cast<double>(p.total) : 100.0;
  std::snprintf(head, sizeof head, "[%*zu/%zu] %3.0f %%", width, p.done, p.total, std::floor(percent));
  std::string line = head;
  const double rate = p.elapsed_s > 0.0 ? static_cast<double>(p.done) / p.elapsed_s : 0.0;
  char speed[48];
  // Two significant digits or more: slow campaigns (0.14 runs/s) still show a rate.
  std::snprintf(speed, sizeof speed, "  %.*f runs/s", rate >= 10.0 ? 0 : rate >= 1.0 ? 1 : 2, rate);
  line += speed;
  if (p.done >= p.total)
    line += "  done in " + duration_text(p.elapsed_s);
  else if (p.done > 0 && rate > 0.0)
    line += "  ETA " + duration_text(static_cast<double>(p.total - p.done) / rate);
  else
    line += "  ETA --";
  line += "  " + std::to_string(p.successes) + " ok  " + std::to_string(p.with_collisions) + " collided";
  if (p.errors > 0) line += "  " + count(p.errors, "error", "errors");
  return line;
}

ProgressPrinter::ProgressPrinter(std::FILE* out, bool terminal, double interval_s)
    : out_(out), terminal_(terminal), interval_s_(interval_s) {}

void ProgressPrinter::update(const Progress& p) {
  if (p.total == 0) return;  // nothing to run (the summary says so)
  const bool last = p.done >= p.total;
  const double gap = terminal_ ? 0.1 : interval_s_;
  if (!last && last_print_s_ >= 0.0 && p.elapsed_s - last_print_s_ < gap) return;
  if (!last && !terminal_ && last_print_s_ < 0.0 && p.done == 0) {
    last_print_s_ = p.elapsed_s;  // a log gets its first line after interval_s, not an empty one
    return;
  }
  last_print_s_ = p.elapsed_s;
  const std::string line = format_progress(p);
  if (terminal_)
    std::fprintf(out_, "\r%s\033[K%s", line.c_str(), last ? "\n" : "");
  else
    std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

}  // namespace walkmate::bench
