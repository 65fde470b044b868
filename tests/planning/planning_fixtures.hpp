#pragma once
// Shared loading for the planning tests: real maps with their distance fields, and the door
// annotations of ut_gdc_3ne.
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/planning/corridor_planner.hpp"

namespace walkmate::test {

struct LoadedMap {
  std::shared_ptr<OccupancyGrid> grid;
  std::shared_ptr<DistanceField> field;
};

inline LoadedMap load_map(const std::string& name) {
  LoadedMap m;
  m.grid = std::make_shared<OccupancyGrid>(load_map_server(std::string(WALKMATE_MAPS_DIR) + "/" + name + ".yaml"));
  m.field = std::make_shared<DistanceField>();
  m.field->build(*m.grid);
  return m;
}

struct Door {
  std::string name;
  Vec2 corner1, corner2;
  std::vector<Pose2> approach;
};

inline std::vector<Door> load_doors() {
  const YAML::Node root = YAML::LoadFile(std::string(WALKMATE_MAPS_DIR) + "/annotations/ut_gdc_3ne_doors.yaml");
  std::vector<Door> doors;
  for (const auto& d : root) {
    Door door;
    door.name = d["name"].as<std::string>();
    door.corner1 = {d["door_corner_pt_1"][0].as<double>(), d["door_corner_pt_1"][1].as<double>()};
    door.corner2 = {d["door_corner_pt_2"][0].as<double>(), d["door_corner_pt_2"][1].as<double>()};
    for (const auto& a : d["approach"])
      door.approach.push_back({a["point"][0].as<double>(), a["point"][1].as<double>(), a["point"][2].as<double>()});
    doors.push_back(door);
  }
  return doors;
}

/// Waits (up to 10 s) until pred() holds, feeding the step's request like the 50 Hz loop would.
template <class Pred>
bool wait_for(CorridorPlanner& p, const PlanRequest& req, Pred pred) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < until) {
    p.request(req);
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// Whether segment p0-p1 crosses segment q0-q1.
inline bool segments_cross(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const double d1 = cross(p1 - p0, q0 - p0), d2 = cross(p1 - p0, q1 - p0);
  const double d3 = cross(q1 - q0, p0 - q0), d4 = cross(q1 - q0, p1 - q0);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

}  // namespace walkmate::test
