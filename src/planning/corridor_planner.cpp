#include "walkmate/planning/corridor_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "planning/corridor_builder.hpp"
#include "planning/goal_selection.hpp"
#include "planning/replan_policy.hpp"
#include "planning/triple_buffer.hpp"
#include "walkmate/planning/path_planner.hpp"

namespace walkmate {

using planning_detail::TripleBuffer;
using Clock = std::chrono::steady_clock;

struct CorridorPlanner::Impl {
  PlanningConfig config;
  bool configured = false;
  PathPlanner planner;
  double circumscribed = 0.0;

  // Setup side, guarded by mutex (never touched by the step).
  mutable std::mutex mutex;
  std::condition_variable wake;
  bool stop_requested = false;
  std::shared_ptr<const OccupancyGrid> grid;
  std::shared_ptr<const DistanceField> field;
  std::uint64_t map_version = 0;
  Vec2 changed_lo{1.0, 1.0}, changed_hi{0.0, 0.0};  // accumulated since the worker last looked
  bool changed_everywhere = false;
  std::vector<Pose2> route;
  std::uint64_t route_version = 0;
  PlannerStats stats;

  // The step's hand-offs.
  TripleBuffer<PlanRequest> requests;
  TripleBuffer<Corridor> corridors;
  struct LiveHandoff {
    LiveObstacles obstacles;
    std::uint64_t sequence = 0;  // tells the worker a new snapshot from the one it holds
  };
  TripleBuffer<LiveHandoff> live;

  // Step-side only: the snapshot last handed to the worker (compared with, never shared).
  LiveHandoff live_sent;

  // Worker-only state.
  std::thread worker;
  std::uint64_t seen_map_version = 0, seen_route_version = 0;
  std::shared_ptr<const DistanceField> worker_field;
  LiveHandoff worker_live;        // newest snapshot read (scratch of the hand-off)
  std::uint64_t seen_live_sequence = 0;
  Vec2 live_lo{1.0, 1.0}, live_hi{0.0, 0.0};  // live cells' box of the snapshot in use
  std::vector<Pose2> worker_route;
  std::size_t next_route_point = 0;
  Corridor current;               // the corridor last published (size 0: none)
  std::vector<Pose2> current_path;
  double last_failure_stamp = -1e300;  // step time of the last failed plan (s)
  Vec2 failed_goal{1e300, 1e300};  // goal mode: the goal of the last failed plan
  std::uint64_t sequence = 0;

  void run(CorridorPlanner& owner);
  void iterate(CorridorPlanner& owner, const PlanRequest& req);
  void publish(CorridorPlanner& owner, Status s, const PlannedPath* path, const Pose2& goal, bool final_goal);
  bool plan_route(const PlanRequest& req, PlannedPath& out, Pose2& goal, bool& final_goal);
  bool plan_intent(const PlanRequest& req, PlannedPath& out, Pose2& goal);
  void iterate_goal(CorridorPlanner& owner, const PlanRequest& req, bool map_touches, bool live_touches);
  bool take_live(Vec2& box_lo, Vec2& box_hi);
  /// Counts one planning attempt and why it was made.
  struct PlanCause {
    bool map = false, live = false, invalid = false, intent = false;
  };
  void count_plan(bool ok, PlanCause why, double planning_time);
  /// After a failure the worker waits 0.25 s of step time before it retries unprompted (step
  /// time, not the wall clock: a simulated run retries at the same moments however fast it runs).
  bool failed_recently(double stamp) const { return stamp - last_failure_stamp < 0.25; }
};

namespace {

bool same_points(const LiveObstacles& a, const LiveObstacles& b) noexcept {
  if (a.count != b.count || a.cell_size != b.cell_size) return false;
  for (int i = 0; i < a.count; ++i) {
    const Vec2 p = a.points[static_cast<std::size_t>(i)], q = b.points[static_cast<std::size_t>(i)];
    if (p.x != q.x || p.y != q.y) return false;
  }
  return true;
}

// Bounding box of the snapshot's cell squares; lo > hi when it holds none.
void live_box(const LiveObstacles& o, Vec2& lo, Vec2& hi) noexcept {
  lo = {1e300, 1e300}, hi = {-1e300, -1e300};
  for (int i = 0; i < std::clamp(o.count, 0, LiveObstacles::kCapacity); ++i) {
    const Vec2 p = o.points[static_cast<std::size_t>(i)];
    if (!is_finite(p)) continue;
    lo = {std::min(lo.x, p.x - 0.5 * o.cell_size), std::min(lo.y, p.y - 0.5 * o.cell_size)};
    hi = {std::max(hi.x, p.x + 0.5 * o.cell_size), std::max(hi.y, p.y + 0.5 * o.cell_size)};
  }
  if (lo.x > hi.x) lo = {1.0, 1.0}, hi = {0.0, 0.0};
}

}  // namespace

CorridorPlanner::CorridorPlanner() : impl_(std::make_unique<Impl>()) {}
CorridorPlanner::~CorridorPlanner() { stop(); }

void CorridorPlanner::configure(const PlanningConfig& config) {
  if (running()) throw std::logic_error("CorridorPlanner::configure while running");
  impl_->planner.configure(config);  // throws with check()'s message
  impl_->config = config;
  impl_->circumscribed = circumscribed_radius(config.footprint);
  impl_->configured = true;
  status_.store(static_cast<std::int16_t>(Status::perception_no_map));
}

void CorridorPlanner::set_map(std::shared_ptr<const OccupancyGrid> grid, std::shared_ptr<const DistanceField> field,
                              Vec2 changed_lo, Vec2 changed_hi) {
  if (!grid || !field || grid->empty() || field->empty()) throw std::invalid_argument("planning.set_map: empty map or field");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const bool first = !impl_->field;
  impl_->grid = std::move(grid);
  impl_->field = std::move(field);
  ++impl_->map_version;
  if (first || changed_lo.x > changed_hi.x || changed_lo.y > changed_hi.y) {
    impl_->changed_everywhere = true;
  } else if (impl_->changed_lo.x > impl_->changed_hi.x) {
    impl_->changed_lo = changed_lo, impl_->changed_hi = changed_hi;
  } else {
    impl_->changed_lo = {std::min(impl_->changed_lo.x, changed_lo.x), std::min(impl_->changed_lo.y, changed_lo.y)};
    impl_->changed_hi = {std::max(impl_->changed_hi.x, changed_hi.x), std::max(impl_->changed_hi.y, changed_hi.y)};
  }
  impl_->wake.notify_one();
}

void CorridorPlanner::set_route(std::vector<Pose2> route) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->route = std::move(route);
  ++impl_->route_version;
  impl_->wake.notify_one();
}

void CorridorPlanner::start() {
  if (!impl_->configured) throw std::logic_error("CorridorPlanner::start before configure()");
  if (running_.exchange(true)) return;
  prepare_first_map();
  impl_->worker = std::thread([this] { impl_->run(*this); });
}

void CorridorPlanner::start_inline() {
  if (!impl_->configured) throw std::logic_error("CorridorPlanner::start_inline before configure()");
  if (running()) throw std::logic_error("CorridorPlanner::start_inline while the worker runs");
  impl_->planner.measure_budget_in_work();
  prepare_first_map();
}

void CorridorPlanner::plan_now() {
  PlanRequest req;
  if (impl_->requests.read(req)) impl_->iterate(*this, req);
}

void CorridorPlanner::prepare_first_map() {
  std::shared_ptr<const OccupancyGrid> first_grid;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop_requested = false;
    // The map given before start() is prepared here, on the setup side (its masks take up to a few
    // hundred ms on a big map): the first request then gets a corridor without that delay.
    if (impl_->field && impl_->map_version != impl_->seen_map_version) {
      impl_->seen_map_version = impl_->map_version;
      impl_->worker_field = impl_->field;
      first_grid = impl_->grid;
      impl_->changed_everywhere = false;
      impl_->changed_lo = {1.0, 1.0}, impl_->changed_hi = {0.0, 0.0};
    }
  }
  if (first_grid) impl_->planner.set_map(first_grid, impl_->worker_field);
}

void CorridorPlanner::stop() {
  if (!running_.load()) return;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop_requested = true;
  }
  impl_->wake.notify_one();
  if (impl_->worker.joinable()) impl_->worker.join();
  running_.store(false);
}

void CorridorPlanner::request(const PlanRequest& r) noexcept { impl_->requests.write(r); }

void CorridorPlanner::set_live_obstacles(const LiveObstacles& obstacles) noexcept {
  Impl& m = *impl_;
  Impl::LiveHandoff& sent = m.live_sent;
  if (same_points(obstacles, sent.obstacles)) return;  // an empty start equals "nothing sent"
  const bool first_sighting = sent.obstacles.count == 0 && obstacles.count > 0;
  // A clock that went backwards (a restarted session) counts as elapsed.
  const double since = obstacles.stamp - sent.obstacles.stamp;
  if (sent.sequence > 0 && !first_sighting && since >= 0.0 && since < m.config.live_period) return;
  sent.obstacles = obstacles;
  ++sent.sequence;
  m.live.write(sent);
}

bool CorridorPlanner::latest(Corridor& out) const noexcept {
  if (!impl_->corridors.read(out)) return false;
  return out.size > 0;
}

PlannerStats CorridorPlanner::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

void CorridorPlanner::Impl::run(CorridorPlanner& owner) {
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.worker_period));
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      // The step does not notify (that would be a syscall on its side): poll at the period.
      wake.wait_for(lock, period, [&] { return stop_requested; });
      if (stop_requested) return;
    }
    PlanRequest req;
    if (!requests.read(req)) continue;
    iterate(owner, req);
  }
}

void CorridorPlanner::Impl::publish(CorridorPlanner& owner, Status s, const PlannedPath* path, const Pose2& goal,
                                    bool final_goal) {
  Corridor c;
  if (s == Status::ok && path != nullptr) {
    planning_detail::build_corridor(path->poses, planner, circumscribed, config, c);
    c.min_clearance = path->min_clearance;
    c.planning_time = path->planning_time;
    current_path = path->poses;
  } else {
    current_path.clear();
  }
  c.status = s;
  c.sequence = ++sequence;
  c.goal = goal;
  c.goal_is_final = final_goal;
  current = c;
  corridors.write(c);
  owner.status_.store(static_cast<std::int16_t>(s));
}

bool CorridorPlanner::Impl::take_live(Vec2& box_lo, Vec2& box_hi) {
  // The newest snapshot, when it is not the one in use: the changed region is both boxes.
  if (!live.read(worker_live) || worker_live.sequence == seen_live_sequence) return false;
  seen_live_sequence = worker_live.sequence;
  Vec2 lo, hi;
  live_box(worker_live.obstacles, lo, hi);
  const bool had = live_lo.x <= live_hi.x, has = lo.x <= hi.x;
  if (!had && !has) {
    box_lo = {1.0, 1.0}, box_hi = {0.0, 0.0};
  } else if (!had || !has) {
    box_lo = had ? live_lo : lo, box_hi = had ? live_hi : hi;
  } else {
    box_lo = {std::min(lo.x, live_lo.x), std::min(lo.y, live_lo.y)};
    box_hi = {std::max(hi.x, live_hi.x), std::max(hi.y, live_hi.y)};
  }
  live_lo = lo, live_hi = hi;
  planner.set_live_obstacles(worker_live.obstacles);
  std::lock_guard<std::mutex> lock(mutex);
  ++stats.live_updates;
  return true;
}

bool CorridorPlanner::Impl::plan_route(const PlanRequest& req, PlannedPath& out, Pose2& goal, bool& final_goal) {
  // Through the next route points: one planning query per leg, joined end to end.
  Pose2 from = req.map_T_base;
  out = {};
  out.status = Status::planning_no_path;
  const std::size_t last = std::min(worker_route.size(), next_route_point + static_cast<std::size_t>(config.route_points_ahead));
  for (std::size_t i = next_route_point; i < last; ++i) {
    PlannedPath leg = planner.plan(from, worker_route[i]);
    if (leg.status != Status::ok) {
      if (i == next_route_point) {
        out.status = leg.status;
        out.planning_time += leg.planning_time;
        return false;
      }
      break;  // keep the legs planned so far
    }
    if (out.poses.empty()) out.poses = leg.poses;
    else out.poses.insert(out.poses.end(), leg.poses.begin() + 1, leg.poses.end());
    out.status = Status::ok;
    out.length += leg.length;
    out.min_clearance = i == next_route_point ? leg.min_clearance : std::min(out.min_clearance, leg.min_clearance);
    out.planning_time += leg.planning_time;
    out.source = std::max(out.source, leg.source);  // the most expensive stage used
    goal = worker_route[i];
    final_goal = i + 1 == worker_route.size();
    from = leg.poses.back();
  }
  return out.status == Status::ok;
}

bool CorridorPlanner::Impl::plan_intent(const PlanRequest& req, PlannedPath& out, Pose2& goal) {
  const Vec2 dir = normalized(req.intent_velocity);
  const double required = circumscribed + config.safety_margin;
  const Vec2 base = req.map_T_base.position();
  const double heading = wrap_angle(std::atan2(dir.y, dir.x) + config.travel_yaw_offset);
  Vec2 g;
  if (planning_detail::snap_lookahead(planner, required, base, dir, config.lookahead_distance,
                                      config.goal_snap_radius, g)) {
    goal = {g.x, g.y, heading};
    out = planner.plan(req.map_T_base, goal);
    // A snapped goal behind a wall would lead the person on a detour they did not push for:
    // accept only paths that stay close to the straight line's length.
    if (out.status == Status::ok && out.length <= 1.5 * norm(g - base) + 1.0) return true;
  }
  // Fallback: as far along the push as the footprint fits in a straight line.
  const double d = planning_detail::ray_free_distance(planner, required, base, dir, config.lookahead_distance);
  if (d < 2.0 * planner.resolution()) {
    out = {};
    out.status = Status::planning_goal_invalid;
    return false;
  }
  const Vec2 p = base + dir * d;
  goal = {p.x, p.y, heading};
  out = planner.plan(req.map_T_base, goal);
  return out.status == Status::ok;
}

void CorridorPlanner::Impl::count_plan(bool ok, PlanCause why, double planning_time) {
  std::lock_guard<std::mutex> lock(mutex);
  ++stats.plans;
  if (!ok) ++stats.failures;
  if (why.map) ++stats.map_replans;
  if (why.live) ++stats.live_replans;
  if (why.invalid) ++stats.invalid_replans;
  if (why.intent) ++stats.intent_replans;
  stats.last_planning_time = planning_time;
}

void CorridorPlanner::Impl::iterate_goal(CorridorPlanner& owner, const PlanRequest& req, bool map_touches, bool live_touches) {
  // Goal mode: the goal moves with the person, so the corridor is replanned when it moved away
  // from the one planned to, when the map or the live obstacles changed across it (an invalid
  // one is replaced at once), or when the base left it. Near the goal there is nothing to plan.
  const Vec2 base = req.map_T_base.position();
  bool replan = current.size == 0 || norm(current.goal.position() - req.goal.position()) > config.goal_replan_distance;
  bool invalid = false;
  if (!replan && (map_touches || live_touches)) {
    invalid = !planner.path_valid(current_path);
    replan = invalid;
  }
  CorridorProjection pr;
  if (!replan && project(current, base, pr) && std::fabs(pr.lateral) > config.max_deviation) replan = true;
  if (!replan) return;
  if (current.size == 0 && !invalid && failed_recently(req.stamp) && norm(failed_goal - req.goal.position()) <= config.goal_replan_distance) {
    return;  // after a failure, retry when the goal moved or 0.25 s later
  }
  PlannedPath path = planner.plan(req.map_T_base, req.goal);
  const bool ok = path.status == Status::ok;
  count_plan(ok, {map_touches, live_touches && !map_touches, invalid, false}, path.planning_time);
  if (!ok) {
    last_failure_stamp = req.stamp;
    failed_goal = req.goal.position();
  }
  publish(owner, ok ? Status::ok : path.status, ok ? &path : nullptr, req.goal, false);
}

void CorridorPlanner::Impl::iterate(CorridorPlanner& owner, const PlanRequest& req) {
  // 1. Pick up map and route changes.
  bool map_changed = false, touches = false, route_changed = false;
  std::shared_ptr<const OccupancyGrid> new_grid;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!field) {
      owner.status_.store(static_cast<std::int16_t>(Status::perception_no_map));
      return;
    }
    if (map_version != seen_map_version) {
      seen_map_version = map_version;
      map_changed = true;
      new_grid = grid;
      worker_field = field;
      touches = changed_everywhere || current.size == 0 ||
                planning_detail::box_touches_corridor(current, changed_lo, changed_hi, circumscribed);
      changed_everywhere = false;
      changed_lo = {1.0, 1.0}, changed_hi = {0.0, 0.0};
    }
    if (route_version != seen_route_version) {
      seen_route_version = route_version;
      worker_route = route;
      next_route_point = 0;
      route_changed = true;
    }
  }
  // The planner's per-map set-up (grid masks, exact clearance) runs outside the lock, so a
  // setup-side set_map() never waits for it.
  if (map_changed) planner.set_map(new_grid, worker_field);
  // Live obstacles: a new snapshot replaces the overlay (the map's masks stay); a change that
  // reaches into the corridor's tube counts like a map change there.
  Vec2 live_changed_lo, live_changed_hi;
  const bool live_changed = take_live(live_changed_lo, live_changed_hi);
  const bool live_touches =
      live_changed && live_changed_lo.x <= live_changed_hi.x &&
      (current.size == 0 || planning_detail::box_touches_corridor(current, live_changed_lo, live_changed_hi, circumscribed));
  if (!is_finite(req.map_T_base)) return;
  const Vec2 base = req.map_T_base.position();
  // A request's own goal (follow mode's place) comes before the route.
  if (req.has_goal && is_finite(req.goal)) {
    iterate_goal(owner, req, map_changed && touches, live_touches);
    return;
  }
  const bool route_mode = !worker_route.empty();

  // 2. Route progress.
  if (route_mode) {
    while (next_route_point < worker_route.size() &&
           norm(worker_route[next_route_point].position() - base) <= config.route_reached_radius) {
      ++next_route_point;
      route_changed = true;
    }
    owner.route_index_.store(next_route_point);
    if (next_route_point >= worker_route.size()) {
      if (owner.status() != Status::finished) publish(owner, Status::finished, nullptr, worker_route.back(), true);
      return;
    }
  }
  const double push = norm(req.intent_velocity);
  if (!route_mode && push < config.min_intent_speed && current.size == 0) return;  // nobody pushes

  // 3. Does the current corridor still serve? (replan_policy.hpp)
  ReplanFacts facts;
  facts.route_mode = route_mode;
  facts.has_corridor = current.size != 0;
  facts.route_changed = route_changed;
  facts.map_changed = map_changed;
  facts.map_touches = map_changed && touches;
  facts.live_touches = live_touches;
  facts.push_mps = push;
  facts.failed_recently = failed_recently(req.stamp);
  CorridorProjection pr;
  if (facts.has_corridor && project(current, base, pr)) {
    facts.projected = true;
    facts.lateral_m = pr.lateral;
    facts.left_m = current.length - pr.s;
    facts.at_final_goal = current.goal_is_final && norm(current.goal.position() - base) <= config.route_reached_radius;
    const Vec2 along = normalized(carrot(current, pr).position() - base);
    if (push > 0.0 && squared_norm(along) > 0.0) {
      facts.push_turn_rad = std::acos(std::clamp(dot(along, req.intent_velocity / push), -1.0, 1.0));
    }
  }
  const ReplanDecision decision = decide_replan(facts, config, [&] { return planner.path_valid(current_path); });
  if (decision.action == ReplanAction::withdraw) publish(owner, Status::idle, nullptr, req.map_T_base, false);
  if (decision.action != ReplanAction::plan) return;
  const bool invalid = decision.invalid, intent_turned = decision.intent_turned, live_only = decision.live_only;
  const double left = facts.projected ? facts.left_m : current.length;

  // 4. Plan.
  PlannedPath path;
  Pose2 goal = req.map_T_base;
  bool final_goal = false;
  const bool ok = route_mode ? plan_route(req, path, goal, final_goal) : plan_intent(req, path, goal);
  // Hysteresis only while live obstacles are still near the corridor: when they left its tube
  // (the chair was taken away) the corridor they shaped goes, however little shorter the new one.
  const bool still_near = live_lo.x <= live_hi.x && planning_detail::box_touches_corridor(current, live_lo, live_hi, circumscribed);
  const bool keep = live_only && still_near && (!ok || path.length > left - config.live_replan_gain);
  count_plan(ok, {map_changed && touches, live_touches && !(map_changed && touches) && !keep, invalid, intent_turned},
             path.planning_time);
  if (keep) return;  // the current corridor is still valid and about as short
  if (!ok) last_failure_stamp = req.stamp;
  publish(owner, ok ? Status::ok : path.status, ok ? &path : nullptr, goal, final_goal);
}

}  // namespace walkmate
