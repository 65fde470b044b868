#include "bench/map_space.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "walkmate/clearance/footprint.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/planning/planning_config.hpp"

namespace walkmate::bench {

MapSpace::MapSpace(const std::string& map_yaml) : stem_(std::filesystem::path(map_yaml).stem().string()) {
  grid_ = load_map_server(map_yaml);
  field_.build(grid_, true, 5.0);
  const double required = grid_required_distance(Footprint().circumscribed_radius(), PlanningConfig{}.safety_margin,
                                                 grid_.resolution());
  search_ = GridSearch(grid_, field_, required);
  std::map<int, std::size_t> sizes;
  for (int r = 0; r < grid_.height(); ++r) {
    for (int c = 0; c < grid_.width(); ++c) {
      const int id = search_.component(grid_.cell_center(c, r));
      if (id >= 0) ++sizes[id];
    }
  }
  std::size_t best = 0;
  for (const auto& [id, n] : sizes) {
    if (n > best) {
      best = n;
      main_component_ = id;
    }
  }
  for (int r = 0; r < grid_.height(); ++r) {
    for (int c = 0; c < grid_.width(); ++c) {
      const Vec2 p = grid_.cell_center(c, r);
      if (field_.distance(p) >= kRoomyClearance && search_.component(p) == main_component_) {
        roomy_.push_back(static_cast<std::uint32_t>(grid_.index(c, r)));
      }
    }
  }
  if (roomy_.empty()) {
    throw InputError(map_yaml, "", "", "no free space with " + std::to_string(kRoomyClearance) +
                                           " m clearance for a walk (is unknown space all the map holds?)");
  }
}

Vec2 MapSpace::roomy_point(std::size_t i) const noexcept {
  const std::size_t idx = roomy_[i];
  const std::size_t w = static_cast<std::size_t>(grid_.width());
  return grid_.cell_center(static_cast<int>(idx % w), static_cast<int>(idx / w));
}

bool MapSpace::in_main_space(Vec2 p) const noexcept {
  return main_component_ >= 0 && search_.component(p) == main_component_;
}

bool MapSpace::segment_clear(Vec2 a, Vec2 b, double min_clearance) const noexcept {
  const double step = 0.5 * grid_.resolution();
  const double len = norm(b - a);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  for (int i = 0; i <= n; ++i) {
    if (field_.distance(a + (b - a) * (static_cast<double>(i) / n)) < min_clearance) return false;
  }
  return true;
}

double MapSpace::free_run(Vec2 p, Vec2 dir, double min_clearance, double max_length) const noexcept {
  const double step = 0.5 * grid_.resolution();
  double s = 0.0;
  while (s + step <= max_length && field_.distance(p + dir * (s + step)) >= min_clearance) s += step;
  return s;
}

}  // namespace walkmate::bench
