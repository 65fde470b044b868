#include "walkmate/bench/cycles_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "walkmate/core/error.hpp"

namespace walkmate::bench {

namespace {

// One place for the column names: the writer's header and the reader's look-up use these.
constexpr const char* kHeader =
    "t_s,x_m,y_m,yaw_rad,speed_mps,command_vx_mps,command_vy_mps,command_wz_radps,push_fx_n,push_fy_n,"
    "push_n,compliance,clearance_m,clearance_estimate_m,contact,status,person_distance_m,"
    "push_estimate_fx_n,push_estimate_fy_n,intent_vx_mps,intent_vy_mps,intent_wz_radps,active_constraint,"
    "corridor_valid,corridor_vx_mps,corridor_vy_mps,nearest,carrot_x_m,carrot_y_m,obstacle_dir_x,obstacle_dir_y,"
    "wanted_vx_mps,wanted_vy_mps";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::string cycles_csv_text(const sim::RunLog& log) {
  std::string out = std::string(kHeader) + "\n";
  out.reserve(out.size() + log.steps.size() * 150);
  char line[512];
  for (const sim::StepRecord& r : log.steps) {
    std::snprintf(line, sizeof line,
                  "%.2f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.1f,%.1f,%.1f,%.3f,%.3f,%.3f,%d,%s,%.3f,%.1f,%.1f,%.3f,%.3f,%.3f,%s,%d,%.3f,%.3f,%s,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", r.t,
                  r.pose.x, r.pose.y, r.pose.yaw, norm(r.velocity_map), r.command.vx, r.command.vy,
                  r.command.omega, r.push_force.x, r.push_force.y, norm(r.push_force), r.compliance, r.clearance,
                  r.clearance_estimate, r.contact ? 1 : 0, to_string(r.status), r.person_distance, r.push_estimate.x,
                  r.push_estimate.y, r.intent.vx, r.intent.vy, r.intent.omega, to_string(r.active_constraint),
                  r.corridor_valid ? 1 : 0, r.corridor_suggestion.vx, r.corridor_suggestion.vy, sim::to_string(r.nearest), r.corridor_carrot.x,
                  r.corridor_carrot.y, r.obstacle_direction.x, r.obstacle_direction.y, r.wanted_velocity.x, r.wanted_velocity.y);
    out += line;
  }
  return out;
}

void write_cycles_csv(const std::string& path, const sim::RunLog& log) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << cycles_csv_text(log);
  if (!f) throw std::runtime_error(path + ": write failed");
}

CycleSeries parse_cycles_csv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "", "", "empty file: expected a header line");
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw InputError(path, name, "", "header has no column '" + name + "'", 1);
  };
  const std::size_t c_t = column("t_s"), c_speed = column("speed_mps"), c_rc = column("compliance"),
                    c_push = column("push_n"), c_clear = column("clearance_m"), c_contact = column("contact"),
                    c_person = column("person_distance_m");
  CycleSeries s;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) {
      throw InputError(path, "", line, "expected " + std::to_string(header.size()) + " cells, found " +
                                           std::to_string(cells.size()), line_no);
    }
    auto number = [&](std::size_t c) {
      const std::string& v = cells[c];
      char* end = nullptr;
      errno = 0;
      const double d = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size() || errno == ERANGE || !std::isfinite(d)) {
        throw InputError(path, header[c], v, "expected a finite number", line_no);
      }
      return d;
    };
    s.t_s.push_back(number(c_t));
    s.speed_mps.push_back(number(c_speed));
    s.compliance.push_back(number(c_rc));
    s.push_n.push_back(number(c_push));
    s.clearance_m.push_back(number(c_clear));
    s.person_distance_m.push_back(number(c_person));
    s.contact.push_back(number(c_contact) != 0.0);
  }
  return s;
}

CycleSeries read_cycles_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "", "", "cannot open for reading");
  std::ostringstream text;
  text << f.rdbuf();
  return parse_cycles_csv(text.str(), path);
}

}  // namespace walkmate::bench
