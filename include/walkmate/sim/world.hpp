#pragma once
// The simulator's ground truth: the building (every occupied or unknown map cell is a solid
// square, outside the map is solid too), the scenario's obstacles that are not in the robot's
// map (boxes, cylinders, moving discs on timed waypoints) and, in follow mode, the person's body
// (a disc of 0.25 m), and a recorded crowd (scenario extension). Sensors ray-cast into it and the benchmark measures true clearance and
// collisions against it; the controller never reads it.
#include <optional>
#include <vector>

#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/scenario/scenario.hpp"
#include "walkmate/sim/polygon.hpp"

namespace walkmate::sim {

/// What the nearest thing to a shape is.
enum class TruthKind { none, map, box, cylinder, moving, person };
const char* to_string(TruthKind k) noexcept;

struct TruthDistance {
  double distance = 0.0;       ///< m, 0 when touching or overlapping
  Vec2 nearest_point;          ///< a nearest point of that thing, map frame
  TruthKind kind = TruthKind::none;
};

/// A disc obstacle that moves piecewise linearly between timed waypoints and holds at the ends.
struct MovingDisc {
  double radius = 0.25;
  std::vector<TimedWaypoint> waypoints;
  Vec2 position_at(double t) const noexcept;
};

class World {
 public:
  /// Distances beyond this are reported as this (the search stops there).
  static constexpr double kMaxQueryDistance = 4.0;

  World() = default;
  World(OccupancyGrid grid, const std::vector<ObstacleSpec>& obstacles);

  /// Moves the moving obstacles to time t (s).
  void set_time(double t) noexcept;
  /// Extension (scenario crowd): a recorded scene's pedestrians, discs of this radius, each on
  /// its own replay clock starting at 0. A member is present only while its clock is within its
  /// recording; it is never pushed aside by the robot.
  void set_crowd(std::vector<ReplayedTrack> tracks, double radius);
  /// Where the robot starts (its footprint, map frame): a member that the recording puts within
  /// keep_away of it at time 0 is not in the scene yet; it enters later, as one whose recording
  /// starts there (a recorded person was not standing inside the robot's shell).
  void keep_crowd_off_start(const Polygon& footprint_map, double keep_away) noexcept;
  /// Advances the crowd's clock by dt; each member walks toward its recorded position, but a
  /// step that would bring its disc within keep_away of the robot's footprint slides round the
  /// robot at that distance (recorded people walk around a robot, they do not walk into it),
  /// and a member the robot drove up to stands still (it is never pushed aside).
  void step_crowd(double dt, const Polygon& footprint_map, double keep_away) noexcept;
  /// The person's body as a disc (follow mode), or none (assisted: the person touches the robot
  /// and is not an obstacle to it).
  void set_person(std::optional<Vec2> centre, double radius = 0.25) noexcept;

  const OccupancyGrid& grid() const noexcept { return grid_; }
  /// True for occupied and unknown cells and outside the grid.
  bool solid_cell(int col, int row) const noexcept;
  bool solid_at(Vec2 p) const noexcept;

  /// Exact distance from a convex polygon (map frame) to everything, capped at
  /// kMaxQueryDistance. include_person: whether the person's disc counts.
  TruthDistance distance(const Polygon& shape_map, bool include_person = true) const;
  /// Same for a disc (used to keep the person and moving obstacles out of walls).
  TruthDistance distance(Vec2 centre, double radius, bool include_person = true) const;
  /// Range to the first solid thing along the ray from origin at angle yaw (map frame), or
  /// max_range when nothing is hit.
  double raycast(Vec2 origin, double yaw, double max_range, bool include_person = true) const noexcept;

  const std::vector<Polygon>& boxes() const noexcept { return boxes_; }
  struct Disc {
    Vec2 centre;
    double radius = 0.0;
  };
  const std::vector<Disc>& cylinders() const noexcept { return cylinders_; }
  const std::vector<MovingDisc>& moving() const noexcept { return moving_; }
  const std::vector<Vec2>& moving_positions() const noexcept { return moving_now_; }
  std::optional<Disc> person() const noexcept { return person_; }
  /// The crowd members present now (centre, radius).
  const std::vector<Disc>& crowd_now() const noexcept { return crowd_now_; }

 private:
  double map_distance(const Polygon& shape_map, Vec2 centre, double bound_r, Vec2* nearest) const;
  double grid_raycast(Vec2 origin, Vec2 dir, double max_range) const noexcept;

  OccupancyGrid grid_;
  std::vector<Polygon> boxes_;
  std::vector<Disc> cylinders_;
  std::vector<MovingDisc> moving_;
  std::vector<Vec2> moving_now_;
  std::optional<Disc> person_;
  std::vector<ReplayedTrack> crowd_;
  double crowd_clock_ = 0.0;
  std::vector<Vec2> crowd_pos_;  // where each member is (it may be off its recording near the robot)
  std::vector<char> crowd_in_;   // the member has entered the scene (see step_crowd())
  double crowd_radius_ = 0.25;
  std::vector<Disc> crowd_now_;  // the members present, refreshed by step_crowd()
};

}  // namespace walkmate::sim
