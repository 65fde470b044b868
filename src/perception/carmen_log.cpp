#include "walkmate/perception/carmen_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "walkmate/core/error.hpp"

namespace walkmate {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

// The whole token must be a number (CARMEN writes plain decimals; "nan"/"inf" are refused).
double number(const std::string& path, int line, const std::string& field, const std::string& tok) {
  const char* b = tok.c_str();
  char* e = nullptr;
  errno = 0;
  const double v = std::strtod(b, &e);
  if (e == b || *e != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(path, field, tok, "expected a finite number", line);
  }
  return v;
}

}  // namespace

CarmenLog read_carmen_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "", "cannot open the CARMEN log");
  CarmenLog log;
  std::string text;
  int line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const std::vector<std::string> f = split(text);
    if (f.empty() || f[0][0] == '#' || f[0] != "FLASER") {
      ++log.ignored_lines;
      continue;
    }
    if (f.size() < 2) throw InputError(path, "n", "", "FLASER without a beam count", line_no);
    const double n_value = number(path, line_no, "n", f[1]);
    if (n_value < 1.0 || n_value > 10000.0 || n_value != std::floor(n_value)) {
      throw InputError(path, "n", f[1], "the beam count must be a whole number in [1, 10000]", line_no);
    }
    const std::size_t n = static_cast<std::size_t>(n_value);
    // FLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp
    const std::size_t expected = 2 + n + 9;
    if (f.size() != expected) {
      throw InputError(path, "", std::to_string(f.size()),
                       "FLASER with n = " + std::to_string(n) + " needs " + std::to_string(expected) + " fields",
                       line_no);
    }
    CarmenScan s;
    s.line = line_no;
    s.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string field = "r_" + std::to_string(i + 1);
      const double r = number(path, line_no, field, f[2 + i]);
      if (r < 0.0) throw InputError(path, field, f[2 + i], "a range cannot be negative", line_no);
      // Ranges are stored as float; converting a larger double is undefined behaviour (a fuzzing
      // finding, tests/regressions). CARMEN's no-return is about 82 m, so this loses nothing.
      if (r > static_cast<double>(std::numeric_limits<float>::max())) {
        throw InputError(path, field, f[2 + i], "a range must fit a float (at most 3.4e38 m)", line_no);
      }
      s.ranges[i] = static_cast<float>(r);
    }
    const std::size_t p = 2 + n;
    s.pose = Pose2{number(path, line_no, "x", f[p]), number(path, line_no, "y", f[p + 1]),
                   number(path, line_no, "theta", f[p + 2])};
    number(path, line_no, "odom_x", f[p + 3]);
    number(path, line_no, "odom_y", f[p + 4]);
    number(path, line_no, "odom_theta", f[p + 5]);
    s.stamp = number(path, line_no, "ipc_timestamp", f[p + 6]);
    number(path, line_no, "logger_timestamp", f[p + 8]);
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw InputError(path, "FLASER", "", "the log holds no FLASER records");
  return log;
}

ScanView carmen_scan_view(const CarmenScan& scan, double height_m) {
  ScanView v;
  v.map_T_sensor = scan.pose;
  v.height_m = height_m;
  v.angle_min = -0.5 * kPi;
  v.count = static_cast<int>(scan.ranges.size());
  v.angle_increment = v.count > 0 ? kPi / v.count : 0.0;
  v.ranges = scan.ranges.data();
  v.range_min_m = 0.0;
  v.range_max_m = kCarmenNoReturnM;
  // In these buildings a no-return is a window or a glass door far more often than 80 m of
  // empty room: carving it would free the outside of the building.
  v.carve_no_return = false;
  return v;
}

}  // namespace walkmate
