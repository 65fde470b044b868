#include "walkmate/planning/path_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "planning/footprint_validity.hpp"
#include "planning/planning_clock.hpp"
#include "planning/live_overlay.hpp"
#include "planning/ompl_adapters.hpp"
#include "walkmate/planning/grid_search.hpp"

namespace walkmate {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using planning_detail::FootprintValidity;
using Clock = std::chrono::steady_clock;

struct PathPlanner::Impl {
  PlanningConfig config;
  std::shared_ptr<const OccupancyGrid> grid;
  std::shared_ptr<const DistanceField> field;
  FootprintValidity fv;
  FootprintClearance exact;  // the exact check inside the band, per map
  std::shared_ptr<ob::SE2StateSpace> space;
  ob::SpaceInformationPtr si;
  ob::OptimizationObjectivePtr objective;
  ob::PlannerPtr planner;
  std::unique_ptr<GridSearch> grid_search;  // full-resolution route (warm start, fallback), per map
  std::unique_ptr<GridSearch> coarse;       // warm start route, per map
  LiveObstacles live_snapshot;              // the newest live obstacles (kept across maps)
  planning_detail::LiveOverlay live;        // built from live_snapshot, per snapshot and map
  FootprintValidity prior_fv;               // fv without the live obstacles
  planning_detail::PlanningClock clock;     // what the budget is measured on
  void apply_live();
  bool live_escape(const Pose2& start, const Pose2& goal, Pose2& escape) const;

  bool anchor(const GridSearch& gs, const Pose2& p, Vec2& cell_centre) const;
  bool grid_route(const GridSearch& gs, const Pose2& start, const Pose2& goal, std::vector<Pose2>& poses) const;
  void shorten(std::vector<Pose2>& poses, const ob::GoalPtr& goal, double deadline) const;

  void rebuild();
  void yaw_along_path(std::vector<Pose2>& poses) const;
  void face_along_segments(std::vector<Pose2>& poses) const;
  // The base's yaw when it travels along d (config.travel_yaw_offset: reversed driving).
  double travel_yaw(Vec2 d) const noexcept { return wrap_angle(std::atan2(d.y, d.x) + config.travel_yaw_offset); }
  bool motion_valid(const Pose2& a, const Pose2& b) const;
  std::unique_ptr<GridSearch> band_search;  // cells with the inscribed disc clear, per map
  bool band_route(const Pose2& start, const Pose2& goal, std::vector<Pose2>& poses, double deadline) const;
  void pull_taut(std::vector<Pose2>& poses, double deadline) const;
  bool band_may_shorten(const Pose2& start, const Pose2& goal, double route_length) const;

  // The route sources plan() tries, cheapest first (kRouteSources): each finds a route or
  // reports none, as OMPL's planners do; plan() then shortens the route and sets its yaw.
  struct RouteQuery {
    Pose2 start, goal;
    ob::GoalPtr goals;                    // every goal heading that fits
    double shorten_deadline;   // the first half of the budget (clock seconds)
    double deadline;           // the whole budget
  };
  enum class RouteFound : std::uint8_t { exact_solution, no_solution };
  RouteFound straight_route(const RouteQuery& q, std::vector<Pose2>& poses, PathSource& source) const;
  RouteFound coarse_grid_route(const RouteQuery& q, std::vector<Pose2>& poses, PathSource& source) const;
  RouteFound fine_grid_route(const RouteQuery& q, std::vector<Pose2>& poses, PathSource& source) const;
  RouteFound band_grid_route(const RouteQuery& q, std::vector<Pose2>& poses, PathSource& source) const;
  RouteFound sampling_route(const RouteQuery& q, std::vector<Pose2>& poses, PathSource& source) const;
};

namespace {

double planar_length(const std::vector<Pose2>& poses) {
  double l = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) l += norm(poses[i].position() - poses[i - 1].position());
  return l;
}

void set_state(ob::SE2StateSpace::StateType* s, const Pose2& p) {
  // OMPL's SO2 range is [-pi, pi); wrap_angle gives (-pi, pi].
  const double yaw = wrap_angle(p.yaw);
  s->setXY(p.x, p.y);
  s->setYaw(yaw >= kPi ? -kPi : yaw);
}

// PathSimplifier draws from its own RNG, seeded from OMPL's process-wide seed sequence: the
// shortcuts of a plan depended on how many simplifiers the process had made before (in the
// benchmark, on the scenarios run earlier in the same process). Seeded per plan, the same
// request gives the same path.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, const ob::OptimizationObjectivePtr& objective,
                   unsigned long seed)
      : og::PathSimplifier(si, goal, objective) {
    if (seed != 0) rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

}  // namespace

const char* to_string(PathSource s) noexcept {
  switch (s) {
    case PathSource::none: return "none";
    case PathSource::straight: return "straight";
    case PathSource::coarse_grid: return "coarse_grid";
    case PathSource::grid: return "grid";
    case PathSource::band_grid: return "band_grid";
    case PathSource::sampling: return "sampling";
  }
  return "unknown";
}

PathPlanner::PathPlanner() : impl_(std::make_unique<Impl>()) {
  // OMPL logs every solve at INFO; the worker runs at tens of Hz.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}
PathPlanner::~PathPlanner() = default;

const PlanningConfig& PathPlanner::config() const noexcept { return impl_->config; }

void PathPlanner::configure(const PlanningConfig& config) {
  const std::string msg = check(config);
  if (!msg.empty()) throw std::invalid_argument(msg);
  impl_->config = config;
  // OMPL's seed is process-wide and only takes effect before its first random number.
  static std::atomic<bool> seeded{false};
  if (config.seed != 0 && !seeded.exchange(true)) ompl::RNG::setSeed(config.seed);
  impl_->rebuild();
}

void PathPlanner::set_map(std::shared_ptr<const OccupancyGrid> grid, std::shared_ptr<const DistanceField> field) {
  if (!grid || !field || grid->empty() || field->empty()) throw std::invalid_argument("planning.set_map: empty map or field");
  impl_->grid = std::move(grid);
  impl_->field = std::move(field);
  impl_->grid_search.reset();
  impl_->rebuild();
}

void PathPlanner::Impl::rebuild() {
  if (!field || !grid) return;
  // Motions are checked at discrete points up to a tenth of a cell apart near obstacles
  // (FieldMotionValidator), so a footprint point can lose up to that much clearance between two
  // checks: validity asks for the margin plus that step, and every path keeps the margin itself.
  const double margin = config.safety_margin + planning_detail::kMotionCheckStep * field->resolution();
  if (config.exact_footprint) {
    FootprintConfig fc;
    fc.vertices = config.footprint;
    // The exact check only runs in the band (field distance below circumscribed + margin),
    // where the clearance is below circumscribed - inscribed + margin: a query range just past
    // that keeps it exact there and examines a fraction of the cells of the 2 m default.
    const Footprint footprint(fc);
    ClearanceConfig cc;
    cc.query_range_m = footprint.circumscribed_radius() - inscribed_radius(config.footprint) + margin + 2.0 * grid->resolution();
    cc.field_max_distance_m = cc.query_range_m + footprint.circumscribed_radius() + 1.0;
    exact.configure(*grid, footprint, cc);
  }
  fv = FootprintValidity(field.get(), config.footprint, margin, config.exact_footprint ? &exact : nullptr);
  fv.count_checks_into(clock.check_counter());
  prior_fv = fv;
  // The grid masks keep the configured margin (every point of a traversable cell does, by the
  // half-diagonal term), the same rule as the benchmark's reference grid.
  space = std::make_shared<ob::SE2StateSpace>();
  // Bounds: the grid's corners in the map frame (the grid may be rotated, e.g. mit_stata).
  const double w = grid->width() * grid->resolution(), h = grid->height() * grid->resolution();
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const Vec2 c : {Vec2{0, 0}, Vec2{w, 0}, Vec2{0, h}, Vec2{w, h}}) {
    const Vec2 p = grid->map_T_grid().transform(c);
    lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y), hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
  }
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, lo_x), bounds.setLow(1, lo_y), bounds.setHigh(0, hi_x), bounds.setHigh(1, hi_y);
  space->setBounds(bounds);
  planning_detail::seed_samplers(*space, config.seed);
  si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<planning_detail::FieldValidityChecker>(si, &fv));
  si->setMotionValidator(std::make_shared<planning_detail::FieldMotionValidator>(si, &fv));
  si->setup();
  auto length = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (config.clearance_weight > 0.0) {
    auto multi = std::make_shared<ob::MultiOptimizationObjective>(si);
    multi->addObjective(length, 1.0);
    multi->addObjective(std::make_shared<planning_detail::ClearanceCostObjective>(
                            si, &fv, config.clearance_weight, config.preferred_clearance),
                        1.0);
    objective = multi;
  } else {
    objective = length;
  }
  coarse.reset();
  grid_search.reset();
  band_search.reset();
  if (config.grid_routes) {
    grid_search = std::make_unique<GridSearch>(
        *grid, *field, grid_required_distance(fv.circumscribed(), config.safety_margin, grid->resolution()));
    band_search = std::make_unique<GridSearch>(
        *grid, *field, grid_required_distance(fv.inscribed(), config.safety_margin, grid->resolution()));
  }
  if (config.warm_start) {
    const int f = std::max(1, static_cast<int>(std::lround(config.warm_start_cell / grid->resolution())));
    const OccupancyGrid geometry((grid->width() + f - 1) / f, (grid->height() + f - 1) / f, grid->resolution() * f,
                                 grid->map_T_grid(), Cell::free);
    coarse = std::make_unique<GridSearch>(
        geometry, *field, grid_required_distance(fv.circumscribed(), config.safety_margin, geometry.resolution()));
  }
  apply_live();
  if (config.planner == PlannerKind::informed_rrt_star) {
    auto p = std::make_shared<og::InformedRRTstar>(si);
    if (config.planner_range > 0.0) p->setRange(config.planner_range);
    planner = p;
  } else {
    auto p = std::make_shared<og::RRTConnect>(si);
    if (config.planner_range > 0.0) p->setRange(config.planner_range);
    planner = p;
  }
}

void PathPlanner::Impl::apply_live() {
  if (!field || !grid) return;
  // The overlay must be exact as far as anything reads it: validity and the grids' masks (up to
  // their required distances) and the clearance cost (up to preferred_clearance beyond the margin).
  double reach = fv.circumscribed() + fv.margin() + config.preferred_clearance;
  for (const GridSearch* gs : {grid_search.get(), band_search.get(), coarse.get()})
    if (gs != nullptr) reach = std::max(reach, gs->required_distance());
  reach += 2.0 * std::max(field->resolution(), live_snapshot.cell_size);
  FootprintConfig fc;
  fc.vertices = config.footprint;
  live.build(live_snapshot, reach, Footprint(fc));
  fv.set_live(&live);
  for (GridSearch* gs : {grid_search.get(), band_search.get(), coarse.get()}) {
    if (gs == nullptr) continue;
    if (live.empty()) {
      gs->set_live(nullptr, {1.0, 1.0}, {0.0, 0.0});
      continue;
    }
    const double r = gs->required_distance();
    gs->set_live(&live.field(), live.lo() - Vec2{r, r}, live.hi() + Vec2{r, r});
  }
}

bool PathPlanner::Impl::live_escape(const Pose2& start, const Pose2& goal, Pose2& escape) const {
  // The blend stops the base in front of a live obstacle (a chair, a person) closer than the
  // planner's margin, and a start inside the margin has no path: the base would stay stuck. When
  // only live obstacles violate it (and nothing touches), the path may start with a short straight
  // move out of the margin along which the live clearance never shrinks; the rest keeps it.
  if (live.empty() || !prior_fv.valid(start)) return false;
  const double c0 = live.footprint_clearance(start);
  if (!(c0 > 0.0)) return false;
  const double res = field->resolution();
  const Vec2 to_goal = normalized(goal.position() - start.position());
  constexpr int kDirections = 16;
  for (int ring = 1; ring <= 8; ++ring) {
    const double r = ring * res;
    double best = -2.0;
    for (int k = 0; k < kDirections; ++k) {
      const double a = 2.0 * kPi * k / kDirections;
      const Vec2 dir{std::cos(a), std::sin(a)};
      const Pose2 q{start.x + r * dir.x, start.y + r * dir.y, start.yaw};
      const double toward = dot(dir, to_goal);
      if (toward <= best || !fv.valid(q)) continue;
      bool ok = true;
      const int n = std::max(1, static_cast<int>(std::ceil(r / (0.25 * res))));
      for (int i = 1; i < n && ok; ++i) {
        const Pose2 p{start.x + r * dir.x * i / n, start.y + r * dir.y * i / n, start.yaw};
        ok = prior_fv.valid(p) && live.footprint_clearance(p) >= c0;
      }
      if (!ok) continue;
      best = toward;
      escape = q;
    }
    if (best > -2.0) return true;
  }
  return false;
}

bool PathPlanner::Impl::motion_valid(const Pose2& a, const Pose2& b) const {
  ob::ScopedState<ob::SE2StateSpace> sa(space), sb(space);
  set_state(sa.get(), a), set_state(sb.get(), b);
  return si->checkMotion(sa.get(), sb.get());
}

void PathPlanner::Impl::yaw_along_path(std::vector<Pose2>& poses) const {
  // Sampled yaws at interior vertices are arbitrary; the person walks behind the base, so the
  // base should face along the path wherever that heading fits (else keep the planner's yaw),
  // at the vertices and along the segments between them.
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) {
    const Vec2 d = poses[i + 1].position() - poses[i - 1].position();
    if (squared_norm(d) < 1e-12) continue;
    Pose2 p = poses[i];
    p.yaw = travel_yaw(d);
    if (fv.valid(p) && motion_valid(poses[i - 1], p) && motion_valid(p, poses[i + 1])) poses[i] = p;
  }
  face_along_segments(poses);
}

void PathPlanner::Impl::face_along_segments(std::vector<Pose2>& poses) const {
  // Between two vertices the yaw is interpolated: a turn from the start's heading to the goal's
  // spread over a 7 m segment kept the base turned 45 degrees off the way it moved, so it went
  // sideways for metres (round the care home's corner it took 1.65x the time of the push
  // alone). The person walks behind the base: along a segment the base faces the segment's
  // direction and turns within kTurnLength of its ends, wherever those poses and motions fit.
  constexpr double kTurnLength = 0.4, kAligned = 0.05;
  if (poses.size() < 2) return;
  std::vector<Pose2> out{poses.front()};
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Pose2 a = poses[i - 1], b = poses[i];
    const Vec2 d = b.position() - a.position();
    const double len = norm(d);
    if (len < 3.0 * fv.field()->resolution() + 1e-9) {
      out.push_back(b);
      continue;
    }
    const double heading = travel_yaw(d);
    if (std::fabs(wrap_angle(a.yaw - heading)) < kAligned && std::fabs(wrap_angle(b.yaw - heading)) < kAligned) {
      out.push_back(b);
      continue;
    }
    const double e = std::min(kTurnLength, len / 3.0);
    const Vec2 u = d / len;
    const Pose2 p1{a.x + u.x * e, a.y + u.y * e, heading}, p2{b.x - u.x * e, b.y - u.y * e, heading};
    if (fv.valid(p1) && fv.valid(p2) && motion_valid(a, p1) && motion_valid(p1, p2) && motion_valid(p2, b)) {
      out.push_back(p1);
      out.push_back(p2);
    }
    out.push_back(b);
  }
  poses = std::move(out);
}

bool PathPlanner::Impl::anchor(const GridSearch& gs, const Pose2& p, Vec2& cell_centre) const {
  // The cell under p, else the nearest traversable cell within two rings reached by a valid
  // straight motion (start and goal often lie closer to a wall than the grid's threshold).
  const OccupancyGrid& g = gs.grid();
  int c0 = 0, r0 = 0;
  if (!g.world_to_cell(p.position(), c0, r0)) return false;
  double best = 1e300;
  for (int dr = -2; dr <= 2; ++dr)
    for (int dc = -2; dc <= 2; ++dc) {
      if (!gs.traversable(c0 + dc, r0 + dr)) continue;
      const Vec2 q = g.cell_center(c0 + dc, r0 + dr);
      const double d = norm(q - p.position());
      if (d >= best || !motion_valid(p, {q.x, q.y, p.yaw})) continue;
      best = d;
      cell_centre = q;
    }
  return best < 1e300;
}

bool PathPlanner::Impl::grid_route(const GridSearch& gs, const Pose2& start, const Pose2& goal,
                                   std::vector<Pose2>& poses) const {
  Vec2 a, b;
  if (!anchor(gs, start, a) || !anchor(gs, goal, b)) return false;
  const GridPath g = gs.jump_point_search(a, b);
  if (!g.found) return false;
  poses.assign(1, start);
  for (const Vec2& q : g.smoothed) poses.push_back({q.x, q.y, 0.0});
  poses.push_back(goal);
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) {
    const Vec2 d = poses[i + 1].position() - poses[i - 1].position();
    poses[i].yaw = travel_yaw(d);
  }
  // Consecutive duplicates (an anchor equal to the start's cell centre) are harmless; every
  // straight motion must be valid, including the turns at the ends.
  for (std::size_t i = 1; i < poses.size(); ++i)
    if (!motion_valid(poses[i - 1], poses[i])) return false;
  return true;
}

void PathPlanner::Impl::shorten(std::vector<Pose2>& poses, const ob::GoalPtr& goal, double deadline) const {
  og::PathGeometric path(si);
  ob::ScopedState<ob::SE2StateSpace> st(space);
  for (const Pose2& p : poses) {
    set_state(st.get(), p);
    path.append(st.get());
  }
  // One round of vertex reduction and shortcutting, each only if the deadline allows (a call
  // is not interruptible and costs a few ms on long paths). The full simplify() would also
  // B-spline smooth and always spend the whole budget; the grid routes are string-pulled
  // already, so one round takes most of what there is to gain.
  SeededSimplifier simplifier(si, goal, objective, config.seed);
  if (clock.now() < deadline) simplifier.reduceVertices(path);
  if (clock.now() < deadline) simplifier.shortcutPath(path);
  poses.clear();
  for (unsigned int i = 0; i < path.getStateCount(); ++i) poses.push_back(planning_detail::to_pose(path.getState(i)));
}

bool PathPlanner::Impl::band_route(const Pose2& start, const Pose2& goal, std::vector<Pose2>& poses,
                                   double deadline) const {
  Vec2 a, b;
  if (!band_search || !anchor(*band_search, start, a) || !anchor(*band_search, goal, b)) return false;
  // Kept to the middle of passages: in the band only some yaws fit, most where it is widest.
  const GridPath g = band_search->search(a, b, 4.0, fv.circumscribed() + fv.margin());
  if (!g.found) return false;
  // The raw cell path (not string-pulled: pulled segments graze the mask's edge, where only some
  // yaws fit). Each pose faces along the route (smoothed over a few cells) when the step there
  // is valid, else the yaw nearest the previous one whose step is valid (turning in a doorway is
  // what collides); PathSimplifier then removes the superfluous vertices.
  poses.assign(1, start);
  const std::size_t n = g.points.size();
  for (std::size_t i = 0; i <= n; ++i) {
    const Pose2& prev = poses.back();
    Pose2 p;
    double along = goal.yaw;
    if (i < n) {
      const Vec2 d = g.points[std::min(n - 1, i + 3)] - g.points[i >= 3 ? i - 3 : 0];
      along = travel_yaw(d);
      p = {g.points[i].x, g.points[i].y, along};
    } else {
      p = goal;  // the goal's yaw is fixed
    }
    bool fits = fv.valid(p) && motion_valid(prev, p);
    for (int k = 0; k <= 18 && !fits && i < n; ++k)
      for (const double sgn : {1.0, -1.0}) {
        p.yaw = wrap_angle(prev.yaw + sgn * k * kPi / 18.0);
        if ((fits = fv.valid(p) && motion_valid(prev, p))) break;
      }
    if (!fits) return false;
    poses.push_back(p);
  }
  pull_taut(poses, deadline);
  return true;
}

bool PathPlanner::Impl::band_may_shorten(const Pose2& start, const Pose2& goal, double route_length) const {
  // The band's shortest cell path (jump point search, a fraction of a millisecond) bounds what
  // the centred band route can gain: most long routes are no detour (the building's corridors
  // go round), and the centred search, the pose fitting and the pulling cost several ms.
  Vec2 a, b;
  if (!band_search || !anchor(*band_search, start, a) || !anchor(*band_search, goal, b)) return false;
  const GridPath quick = band_search->jump_point_search(a, b);
  return quick.found && quick.smoothed_length + norm(a - start.position()) + norm(b - goal.position()) < 0.95 * route_length;
}

void PathPlanner::Impl::pull_taut(std::vector<Pose2>& poses, double deadline) const {
  // Greedy string pulling of a valid pose chain: from each kept pose, the farthest later pose
  // a straight SE(2) motion reaches (galloping, then bisection: O(log n) motion checks per kept
  // vertex). Only checked motions are kept, so the result is valid whether or not visibility
  // is monotone along the chain. OMPL's reduceVertices on the raw chain of a band route (a
  // pose per cell, hundreds) made a few hundred random long checks: 6-37 ms on ut_gdc_3ne.
  // Past the deadline the rest of the chain is kept as it is (valid, only longer).
  const std::size_t n = poses.size();
  if (n < 3) return;
  std::vector<Pose2> out{poses.front()};
  std::size_t a = 0;
  while (a + 1 < n) {
    if (clock.now() >= deadline) {
      out.insert(out.end(), poses.begin() + static_cast<std::ptrdiff_t>(a) + 1, poses.end());
      break;
    }
    std::size_t ok = a + 1, bad = n;  // consecutive poses of the chain are valid motions
    for (std::size_t step = 1;; step *= 2) {
      const std::size_t candidate = std::min(ok + step, n - 1);
      if (candidate == ok) break;
      if (!motion_valid(poses[a], poses[candidate])) {
        bad = candidate;
        break;
      }
      ok = candidate;
    }
    while (bad < n && bad > ok + 1) {
      const std::size_t mid = ok + (bad - ok) / 2;
      if (motion_valid(poses[a], poses[mid])) ok = mid;
      else bad = mid;
    }
    out.push_back(poses[ok]);
    a = ok;
  }
  poses = std::move(out);
}

void PathPlanner::set_live_obstacles(const LiveObstacles& obstacles) {
  impl_->live_snapshot = obstacles;
  impl_->apply_live();
}

double PathPlanner::distance(Vec2 p) const noexcept {
  if (!impl_->si) return 0.0;
  return impl_->fv.distance(p);
}

double PathPlanner::resolution() const noexcept { return impl_->field ? impl_->field->resolution() : 0.0; }

PlannedPath PathPlanner::plan(const Pose2& start, const Pose2& goal) {
  Impl& m = *impl_;
  const Clock::time_point t0 = Clock::now();
  PlannedPath out;
  const auto finish = [&](PlannedPath& r) -> PlannedPath {
    if (r.status == Status::ok) {
      r.length = planar_length(r.poses);
      r.min_clearance = path_clearance(r.poses);
    }
    r.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };
  if (!m.si) throw std::logic_error("PathPlanner::plan before configure() and set_map()");
  if (!is_finite(start) || !is_finite(goal)) {
    out.status = Status::planning_goal_invalid;
    return finish(out);
  }
  if (!m.fv.valid(start)) {
    Pose2 escape;
    if (!m.live_escape(start, goal, escape)) {
      out.start_invalid = true;
      return finish(out);
    }
    PlannedPath rest = plan(escape, goal);  // escape is valid: no further recursion
    if (rest.status == Status::ok) rest.poses.insert(rest.poses.begin(), start);
    return finish(rest);
  }
  // Goal: its own yaw first, then any of 16 headings that fit (the person may arrive turned).
  auto goals = std::make_shared<ob::GoalStates>(m.si);
  ob::ScopedState<ob::SE2StateSpace> gs(m.space);
  for (int k = 0; k <= 16; ++k) {
    const double yaw = k == 0 ? goal.yaw : wrap_angle(goal.yaw + 2.0 * kPi * k / 16.0);
    set_state(gs.get(), {goal.x, goal.y, yaw});
    if (m.si->isValid(gs.get())) goals->addState(gs);
  }
  if (!goals->hasStates()) {
    out.status = Status::planning_goal_invalid;
    return finish(out);
  }
  Pose2 goal_fit = goal;
  {
    const auto* g0 = goals->getState(0)->as<ob::SE2StateSpace::StateType>();
    goal_fit.yaw = g0->getYaw();
  }
  const double budget_start = m.clock.now();
  const auto at = [&](double share) { return budget_start + share * m.config.time_budget; };
  // Shortening a grid route starts only in the first half of the budget: its calls run to
  // completion, and the yaw pass and clearance measurement still follow.
  const Impl::RouteQuery query{start, goal_fit, goals, at(0.5), at(1.0)};
  enum class Shortening : std::uint8_t { none, first_half, whole_budget };
  struct RouteSource {
    Impl::RouteFound (Impl::*find)(const Impl::RouteQuery&, std::vector<Pose2>&, PathSource&) const;
    Shortening shortening;
  };
  static constexpr RouteSource kRouteSources[] = {
      {&Impl::straight_route, Shortening::none},
      {&Impl::coarse_grid_route, Shortening::first_half},
      {&Impl::fine_grid_route, Shortening::first_half},
      {&Impl::band_grid_route, Shortening::first_half},
      {&Impl::sampling_route, Shortening::whole_budget},
  };
  for (const RouteSource& route : kRouteSources) {
    std::vector<Pose2> poses;
    PathSource source = PathSource::none;
    if ((m.*route.find)(query, poses, source) != Impl::RouteFound::exact_solution) continue;
    out.solve_time = std::chrono::duration<double>(Clock::now() - t0).count();
    if (route.shortening != Shortening::none) {
      m.shorten(poses, goals, route.shortening == Shortening::first_half ? query.shorten_deadline : query.deadline);
    }
    m.yaw_along_path(poses);
    out.status = Status::ok;
    out.source = source;
    out.poses = std::move(poses);
    return finish(out);
  }
  return finish(out);
}

PathPlanner::Impl::RouteFound PathPlanner::Impl::straight_route(const RouteQuery& q, std::vector<Pose2>& poses,
                                                                PathSource& source) const {
  if (!motion_valid(q.start, q.goal)) return RouteFound::no_solution;
  poses = {q.start, q.goal};
  source = PathSource::straight;
  return RouteFound::exact_solution;
}

// Warm starts: the coarse route, else the fine grid's, else the band's (they fix the homotopy
// class, which RRTConnect leaves to chance).
PathPlanner::Impl::RouteFound PathPlanner::Impl::coarse_grid_route(const RouteQuery& q, std::vector<Pose2>& poses,
                                                                   PathSource& source) const {
  if (!coarse || !grid_route(*coarse, q.start, q.goal, poses)) return RouteFound::no_solution;
  source = PathSource::coarse_grid;
  return RouteFound::exact_solution;
}

PathPlanner::Impl::RouteFound PathPlanner::Impl::fine_grid_route(const RouteQuery& q, std::vector<Pose2>& poses,
                                                                 PathSource& source) const {
  if (!grid_search || !grid_route(*grid_search, q.start, q.goal, poses)) return RouteFound::no_solution;
  source = PathSource::grid;
  // The disc-clear cells miss passages the footprint only fits through turned along them (a
  // chair left in a corridor leaves less than the disc's width beside it): a route much longer
  // than the straight distance may be a detour round the building, so the band's is tried too.
  const double direct = norm(q.goal.position() - q.start.position());
  const double length = planar_length(poses);
  std::vector<Pose2> band;
  if (length > 1.5 * direct + 1.0 && band_may_shorten(q.start, q.goal, length) &&
      band_route(q.start, q.goal, band, q.shorten_deadline) && planar_length(band) < length) {
    poses = std::move(band);
    source = PathSource::band_grid;
  }
  return RouteFound::exact_solution;
}

PathPlanner::Impl::RouteFound PathPlanner::Impl::band_grid_route(const RouteQuery& q, std::vector<Pose2>& poses,
                                                                 PathSource& source) const {
  if (!band_route(q.start, q.goal, poses, q.shorten_deadline)) return RouteFound::no_solution;
  source = PathSource::band_grid;
  return RouteFound::exact_solution;
}

// RRTConnect returns at its first solution, leaving the rest of the budget to shortcutting;
// Informed RRT* spends 80 % of it improving, then shortcuts.
PathPlanner::Impl::RouteFound PathPlanner::Impl::sampling_route(const RouteQuery& q, std::vector<Pose2>& poses,
                                                                PathSource& source) const {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::SE2StateSpace> ss(space);
  set_state(ss.get(), q.start);
  pdef->addStartState(ss);
  pdef->setGoal(q.goals);
  pdef->setOptimizationObjective(objective);
  planner->clear();
  planner->setProblemDefinition(pdef);
  if (!planner->isSetup()) planner->setup();
  const double now = clock.now();
  const double solve_share = config.planner == PlannerKind::informed_rrt_star ? 0.8 : 0.7;
  const double solve_deadline = now + std::max(0.0, q.deadline - now) * solve_share;
  const ob::PlannerTerminationCondition solve_ptc([&] { return clock.now() >= solve_deadline; });
  if (planner->solve(solve_ptc) != ob::PlannerStatus::EXACT_SOLUTION) return RouteFound::no_solution;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (unsigned int i = 0; i < path->getStateCount(); ++i) poses.push_back(planning_detail::to_pose(path->getState(i)));
  source = PathSource::sampling;
  return RouteFound::exact_solution;
}

void PathPlanner::measure_budget_in_work() noexcept { impl_->clock.count_work(impl_->config.inline_check_cost); }

bool PathPlanner::valid(const Pose2& pose) const noexcept { return impl_->si && impl_->fv.valid(pose); }

bool PathPlanner::path_valid(const std::vector<Pose2>& poses) const {
  if (!impl_->si || poses.empty()) return false;
  if (!impl_->fv.valid(poses.front())) return false;
  for (std::size_t i = 1; i < poses.size(); ++i)
    if (!impl_->motion_valid(poses[i - 1], poses[i])) return false;
  return true;
}

double PathPlanner::clearance(const Pose2& pose) const noexcept {
  const FootprintValidity& fv = impl_->fv;
  const double disc = fv.clearance_lower_bound(pose.position());
  // Beyond the band the disc bound is tight enough; inside it the polygon is sharper.
  if (disc >= fv.margin()) return disc;
  return std::max(disc, fv.footprint_clearance(pose));
}

double PathPlanner::path_clearance(const std::vector<Pose2>& poses) const noexcept {
  if (!impl_->si || poses.empty()) return 0.0;
  const double h = 0.25 * impl_->field->resolution();
  double c = clearance(poses.front());
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Pose2 a = poses[i - 1], b = poses[i];
    const double len = norm(b.position() - a.position());
    const double turn = std::fabs(wrap_angle(b.yaw - a.yaw)) * impl_->fv.circumscribed();
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(len, turn) / h)));
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Vec2 p = a.position() + (b.position() - a.position()) * t;
      c = std::min(c, clearance({p.x, p.y, wrap_angle(a.yaw + wrap_angle(b.yaw - a.yaw) * t)}));
    }
  }
  return c;
}

}  // namespace walkmate
