#include "walkmate/clearance/local_clearance_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

#include "clearance/cell_queries.hpp"
#include "clearance/clearance_fields.hpp"
#include "perception/octomap_world.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {

namespace {
constexpr double kNever = -std::numeric_limits<double>::infinity();
constexpr std::int64_t kNoCell = std::numeric_limits<std::int64_t>::min();
constexpr int kMaxSonarArcSamples = 512;

std::int64_t key_of(std::int64_t gx, std::int64_t gy) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(gx) << 32) ^ (gy & 0xffffffffLL);
}
std::int64_t floor_cell(double v) noexcept { return static_cast<std::int64_t>(std::floor(std::clamp(v, -1e12, 1e12))); }

// Calls f(i, slot) for the window cells i of row j (global row gy, columns gx0 + i) whose
// ring-buffer slot holds that cell, i ascending. The row's slots are two contiguous runs, and
// most slots hold nothing or a cell that has left: a plain key scan passes over them.
template <class F>
void for_each_held_in_row(const std::int64_t* hit_key, int n, std::int64_t gx0, std::int64_t gy, F&& f) {
  const std::int64_t nn = n;
  const std::int64_t sx0 = ((gx0 % nn) + nn) % nn, sy = ((gy % nn) + nn) % nn;
  const std::size_t row = static_cast<std::size_t>(sy * nn);
  const int split = static_cast<int>(nn - sx0);  // cells [0, split) sit in slots sx0.., the rest in 0..
  for (int i = 0; i < split; ++i) {
    const std::size_t s = row + static_cast<std::size_t>(sx0 + i);
    if (hit_key[s] == key_of(gx0 + i, gy)) f(i, s);
  }
  for (int i = split; i < n; ++i) {
    const std::size_t s = row + static_cast<std::size_t>(i - split);
    if (hit_key[s] == key_of(gx0 + i, gy)) f(i, s);
  }
}
}  // namespace

std::string check(const LocalClearanceConfig& c) { return schema::check_fields(c, "local_clearance"); }

LocalClearanceMap::LocalClearanceMap() = default;
LocalClearanceMap::~LocalClearanceMap() = default;
LocalClearanceMap::LocalClearanceMap(LocalClearanceMap&&) noexcept = default;
LocalClearanceMap& LocalClearanceMap::operator=(LocalClearanceMap&&) noexcept = default;

void LocalClearanceMap::configure(const LocalClearanceConfig& config, const Footprint& footprint,
                                  const SensorLayout& layout, const OccupancyGrid* prior) {
  std::string problem = check(config);
  if (problem.empty() && config.query_range_m + footprint.circumscribed_radius() + config.resolution_m > 0.5 * config.size_m) {
    problem = "local_clearance.size = " + std::to_string(config.size_m) + ": too small for the footprint and query range";
  }
  if (problem.empty()) problem = check(layout);
  if (!problem.empty()) throw InputError("", "local_clearance", "", problem);
  configured_ = false;
  config_ = config;
  footprint_ = footprint;
  layout_ = layout;
  res_ = config.resolution_m;
  n_ = static_cast<int>(std::lround(config.size_m / res_));
  has_prior_ = prior != nullptr && !prior->empty();
  prior_ = has_prior_ ? *prior : OccupancyGrid{};
  prior_cos_ = has_prior_ ? std::cos(prior_.map_T_grid().yaw) : 1.0;
  prior_sin_ = has_prior_ ? std::sin(prior_.map_T_grid().yaw) : 0.0;
  // Share the prior's cell lattice when it is axis-aligned at the same resolution, so window
  // cells are exactly prior cells (no resampling error).
  anchor_ = Vec2{};
  prior_aligned_ = has_prior_ && std::fabs(prior_.map_T_grid().yaw) < 1e-12 && std::fabs(prior_.resolution() - res_) < 1e-12;
  if (prior_aligned_) anchor_ = prior_.map_T_grid().position();
  const auto cells = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
  hit_time_.assign(cells, kNever);
  hit_key_.assign(cells, kNoCell);
  hit_laser_.assign(cells, 0);
  first_seen_.assign(cells, kNever);
  cleared_at_.assign(cells, kNever);
  held_since_.assign(cells, kNever);
  mask_.assign(cells, 0);
  unmapped_mask_.assign(cells, 0);
  last_laser_stamp_.assign(static_cast<std::size_t>(kMaxLasers), kNever);
  views_.assign(std::min(layout_.lasers.size(), static_cast<std::size_t>(kMaxLasers)), LaserView{});
  last_sonar_stamp_.assign(static_cast<std::size_t>(kMaxSonars), kNever);
  last_contact_stamp_ = kNever;
  field_.configure_window(n_, n_, res_, config.field_max_distance_m);
  fcl_.reset();
  if (config.clearance_solver != ClearanceSolver::analytic) {
    fcl_ = std::make_shared<const clearance_detail::FclNarrowPhase>(footprint, res_, config.query_range_m + res_,
                                                                     config.clearance_solver == ClearanceSolver::fcl_epa);
  }
  prior_window_.assign(cells, 0);
  prior_near_.assign(cells, 0);
  const auto padded = static_cast<std::size_t>(n_ + 2 * kPriorReach);
  prior_padded_.assign(padded * padded, 0);
  prior_window_valid_ = false;
  live_count_ = 0;
  world_.reset();
  if (config.world_model == WorldModel::octomap) {
    perception_detail::OctomapWorldConfig w;
    w.resolution_m = res_;
    w.anchor = anchor_;
    w.band_min_z_m = layout_.band_min_z_m;
    w.band_max_z_m = layout_.band_max_z_m;
    w.laser_hit = config.octomap_laser_hit, w.laser_miss = config.octomap_laser_miss;
    w.sonar_hit = config.octomap_sonar_hit, w.sonar_miss = config.octomap_sonar_miss;
    w.infrared_hit = config.octomap_infrared_hit;
    w.clamp_min = config.octomap_clamp_min, w.clamp_max = config.octomap_clamp_max;
    // Past the longest lifetime a hit counts for, and outside the window, the tree forgets.
    w.forget_after_s = config.unseen_hit_lifetime_s;
    w.rolling_half_extent_m = 0.5 * config.size_m + 2.0 * res_;
    world_ = std::make_unique<perception_detail::OctomapWorld>();
    world_->configure(w);
  }
  configured_ = true;
}

std::size_t LocalClearanceMap::slot_of(std::int64_t gx, std::int64_t gy) const noexcept {
  const std::int64_t n = n_;
  const std::int64_t sx = ((gx % n) + n) % n, sy = ((gy % n) + n) % n;
  return static_cast<std::size_t>(sy * n + sx);
}

void LocalClearanceMap::mark_hit(Vec2 p, double stamp, bool laser) noexcept {
  mark_hit_cell(floor_cell((p.x - anchor_.x) / res_), floor_cell((p.y - anchor_.y) / res_), stamp, laser);
}

void LocalClearanceMap::mark_hit_cell(std::int64_t gx, std::int64_t gy, double stamp, bool laser) noexcept {
  // Only cells inside the current window: outside ones would take over a window cell's slot.
  if (gx < gx0_ || gy < gy0_ || gx >= gx0_ + n_ || gy >= gy0_ + n_) return;
  const std::size_t s = slot_of(gx, gy);
  const std::int64_t k = key_of(gx, gy);
  if (hit_key_[s] != k) {
    hit_key_[s] = k;  // the slot held a cell that has left the window (or nothing)
    hit_time_[s] = stamp;
    hit_laser_[s] = laser ? 1 : 0;
    first_seen_[s] = held_since_[s] = stamp;
    cleared_at_[s] = kNever;
  } else {
    // A hit cleared by a beam (-inf) or decayed starts afresh; otherwise the sources accumulate.
    // The hold (held_since_) survives a beam's pass that is hit again within kRehitGraceS.
    const bool cleared = hit_time_[s] == kNever;
    const bool fresh = cleared || stamp - hit_time_[s] > config_.hit_lifetime_s;
    hit_laser_[s] = static_cast<std::uint8_t>((fresh ? 0 : hit_laser_[s]) | (laser ? 1 : 0));
    if (fresh) first_seen_[s] = stamp;
    if (fresh && !(cleared && stamp - cleared_at_[s] <= kRehitGraceS)) held_since_[s] = stamp;
    hit_time_[s] = std::max(hit_time_[s], stamp);
  }
}

void LocalClearanceMap::clear_hit(std::size_t s) noexcept {
  // Only a live hit's pass is remembered: a decayed one has no hold left to keep.
  if (hit_time_[s] != kNever && now_ - hit_time_[s] <= config_.hit_lifetime_s) cleared_at_[s] = now_;
  hit_time_[s] = kNever;
}

void LocalClearanceMap::clear_ray(Vec2 from, Vec2 to) noexcept {
  // Amanatides-Woo traversal of the cells from `from` up to (not including) the cell of `to`.
  const Vec2 a = (from - anchor_) / res_, b = (to - anchor_) / res_;
  std::int64_t x = floor_cell(a.x), y = floor_cell(a.y);
  const std::int64_t xe = floor_cell(b.x), ye = floor_cell(b.y);
  const Vec2 d = b - a;
  const int sx = d.x > 0 ? 1 : -1, sy = d.y > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double tdx = d.x != 0.0 ? std::fabs(1.0 / d.x) : inf, tdy = d.y != 0.0 ? std::fabs(1.0 / d.y) : inf;
  double tx = d.x != 0.0 ? ((sx > 0 ? (static_cast<double>(x) + 1.0 - a.x) : (a.x - static_cast<double>(x))) * tdx) : inf;
  double ty = d.y != 0.0 ? ((sy > 0 ? (static_cast<double>(y) + 1.0 - a.y) : (a.y - static_cast<double>(y))) * tdy) : inf;
  const std::int64_t max_steps = std::llabs(xe - x) + std::llabs(ye - y) + 2;
  for (std::int64_t k = 0; k < max_steps && !(x == xe && y == ye); ++k) {
    if (x >= gx0_ && y >= gy0_ && x < gx0_ + n_ && y < gy0_ + n_) {
      const std::size_t s = slot_of(x, y);
      if (hit_key_[s] == key_of(x, y)) clear_hit(s);
    }
    if (tx < ty) {
      tx += tdx;
      x += sx;
    } else {
      ty += tdy;
      y += sy;
    }
  }
}

bool LocalClearanceMap::prior_obstacle(Vec2 p) const noexcept {
  // OccupancyGrid::world_to_cell() evaluates cos/sin per call; this runs for every window cell.
  const double dx = p.x - prior_.map_T_grid().x, dy = p.y - prior_.map_T_grid().y;
  const double u = std::floor((prior_cos_ * dx + prior_sin_ * dy) / prior_.resolution());
  const double v = std::floor((-prior_sin_ * dx + prior_cos_ * dy) / prior_.resolution());
  if (!(u >= 0.0 && v >= 0.0 && u < prior_.width() && v < prior_.height())) return config_.unknown_is_obstacle;
  const Cell c = prior_.at(static_cast<int>(u), static_cast<int>(v));
  return c == Cell::occupied || (c == Cell::unknown && config_.unknown_is_obstacle);
}

void LocalClearanceMap::roll_prior() noexcept {
  if (prior_window_valid_ && prior_gx0_ == gx0_ && prior_gy0_ == gy0_) return;
  const std::int64_t dx = gx0_ - prior_gx0_, dy = gy0_ - prior_gy0_;
  // Both arrays are functions of the global cell alone when the prior shares the window's
  // lattice (cells are then indexed exactly): a short roll keeps the cells still in the window
  // and redoes only the strips that entered it. A resampled prior is redone whole.
  const bool shift = prior_window_valid_ && (prior_aligned_ || !has_prior_) && std::llabs(dx) < n_ && std::llabs(dy) < n_;
  prior_window_valid_ = true;
  prior_gx0_ = gx0_, prior_gy0_ = gy0_;
  if (!shift) {
    redo_prior_cells(0, 0, n_ - 1, n_ - 1);
    return;
  }
  const int sx = static_cast<int>(dx), sy = static_cast<int>(dy);
  const auto n = static_cast<std::size_t>(n_);
  // New cell (i, j) is old cell (i + sx, j + sy); rows in the order that reads a row before it is overwritten.
  const int i_lo = std::max(0, -sx), i_hi = std::min(n_, n_ - sx);  // columns kept: [i_lo, i_hi)
  const auto move_row = [&](int j) {
    const std::size_t to = static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i_lo);
    const std::size_t from = static_cast<std::size_t>(j + sy) * n + static_cast<std::size_t>(i_lo + sx);
    const auto len = static_cast<std::size_t>(i_hi - i_lo);
    std::memmove(prior_window_.data() + to, prior_window_.data() + from, len);
    std::memmove(prior_near_.data() + to, prior_near_.data() + from, len);
  };
  if (sy >= 0) {
    for (int j = 0; j + sy < n_; ++j) move_row(j);
  } else {
    for (int j = n_ - 1; j + sy >= 0; --j) move_row(j);
  }
  if (sx > 0) redo_prior_cells(n_ - sx, 0, n_ - 1, n_ - 1);
  if (sx < 0) redo_prior_cells(0, 0, -sx - 1, n_ - 1);
  if (sy > 0) redo_prior_cells(0, n_ - sy, n_ - 1, n_ - 1);
  if (sy < 0) redo_prior_cells(0, 0, n_ - 1, -sy - 1);
}

void LocalClearanceMap::redo_prior_cells(int i0, int j0, int i1, int j1) noexcept {
  const auto n = static_cast<std::size_t>(n_);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      bool prior = false;
      if (prior_aligned_) {
        prior = prior_obstacle_cell(gx0_ + i, gy0_ + j);
      } else if (has_prior_) {
        prior = prior_obstacle(origin_ + Vec2{(i + 0.5) * res_, (j + 0.5) * res_});
      }
      prior_window_[static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i)] = prior ? 1 : 0;
    }
  // Chessboard distance transform (two raster passes, exact for the L-infinity metric) over the
  // cells padded by kPriorReach: the nearest prior obstacle within that reach lies inside it.
  const int pi0 = i0 - kPriorReach, pj0 = j0 - kPriorReach;
  const int mw = i1 - i0 + 1 + 2 * kPriorReach, mh = j1 - j0 + 1 + 2 * kPriorReach;
  const auto far = static_cast<std::uint8_t>(kPriorReach + 1);
  std::uint8_t* d = prior_padded_.data();
  const auto at = [&](int i, int j) -> std::uint8_t& { return d[static_cast<std::size_t>(j) * static_cast<std::size_t>(mw) + static_cast<std::size_t>(i)]; };
  for (int j = 0; j < mh; ++j)
    for (int i = 0; i < mw; ++i) at(i, j) = prior_obstacle_cell(gx0_ + pi0 + i, gy0_ + pj0 + j) ? 0 : far;
  const auto relax = [&](std::uint8_t& v, std::uint8_t from) {
    if (from + 1 < v) v = static_cast<std::uint8_t>(from + 1);
  };
  for (int j = 0; j < mh; ++j)
    for (int i = 0; i < mw; ++i) {
      std::uint8_t& v = at(i, j);
      if (i > 0) relax(v, at(i - 1, j));
      if (j > 0) {
        relax(v, at(i, j - 1));
        if (i > 0) relax(v, at(i - 1, j - 1));
        if (i + 1 < mw) relax(v, at(i + 1, j - 1));
      }
    }
  for (int j = mh - 1; j >= 0; --j)
    for (int i = mw - 1; i >= 0; --i) {
      std::uint8_t& v = at(i, j);
      if (i + 1 < mw) relax(v, at(i + 1, j));
      if (j + 1 < mh) {
        relax(v, at(i, j + 1));
        if (i + 1 < mw) relax(v, at(i + 1, j + 1));
        if (i > 0) relax(v, at(i - 1, j + 1));
      }
    }
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) prior_near_[static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i)] = at(i - pi0, j - pj0);
}

Status LocalClearanceMap::update(double now, const Pose2& map_T_base, const SensorFrame& frame) noexcept {
  if (!configured_) return Status::not_configured;
  if (!std::isfinite(now)) return Status::input_invalid_time;
  if (!is_finite(map_T_base)) return Status::input_invalid_odometry;
  Status status = Status::ok;
  now_ = now;
  // Roll: the window's (0, 0) cell so that the robot sits in the middle cell.
  gx0_ = floor_cell((map_T_base.x - anchor_.x) / res_) - n_ / 2;
  gy0_ = floor_cell((map_T_base.y - anchor_.y) / res_) - n_ / 2;
  origin_ = anchor_ + Vec2{static_cast<double>(gx0_) * res_, static_cast<double>(gy0_) * res_};

  // The world model's frame only when a reading went in: its decay and rolling go at the sensors' pace.
  if (insert_readings(map_T_base, frame, status) && world_) follow_world(now, map_T_base);

  // The window's obstacles: prior cells plus undecayed live hits. Ring-buffer slots advance
  // with the cell (no modulo per cell); an aligned prior is indexed directly. The unmapped
  // obstacles come along: recent laser hits away from every prior obstacle (sonar arcs and
  // bumper hits mark too broadly to stop on).
  const int gap = static_cast<int>(std::ceil(config_.unmapped_prior_gap_m / res_ - 1e-9));
  roll_prior();
  int live = 0, unmapped = 0;
  const auto row_cells = static_cast<std::size_t>(n_);
  for (int j = 0; j < n_; ++j) {
    const std::int64_t gy = gy0_ + j;
    const std::size_t row = static_cast<std::size_t>(j) * row_cells;
    std::uint8_t* out = mask_.data() + row;
    std::uint8_t* out_unmapped = unmapped_mask_.data() + row;
    const std::uint8_t* prior_row = prior_window_.data() + row;
    const std::uint8_t* near_row = prior_near_.data() + row;
    // A cell whose slot holds no hit of it is its prior cell, and not unmapped.
    std::memcpy(out, prior_row, row_cells);
    std::memset(out_unmapped, 0, row_cells);
    for_each_held_in_row(hit_key_.data(), n_, gx0_, gy, [&](int i, std::size_t s) {
      const std::int64_t gx = gx0_ + i;
      const double age = now - hit_time_[s];
      const bool hit = age <= config_.hit_lifetime_s ||
                       (hit_laser_[s] != 0 && age <= config_.unseen_hit_lifetime_s &&
                        hit_time_[s] - first_seen_[s] >= config_.unseen_min_seen_s &&
                        !seen_by_a_laser(anchor_ + Vec2{(static_cast<double>(gx) + 0.5) * res_,
                                                        (static_cast<double>(gy) + 0.5) * res_}));
      live += hit ? 1 : 0;
      const bool prior = prior_row[i] != 0;
      out[i] = (hit || prior) ? 1 : 0;
      const bool recent_laser = hit_laser_[s] != 0 && age <= config_.unmapped_recent_s;
      if (prior || !recent_laser) return;
      const bool near_prior = gap <= kPriorReach ? near_row[i] <= gap : near_prior_obstacle(gx, gy, gap);
      if (near_prior) return;
      out_unmapped[i] = 1;
      ++unmapped;
    });
  }
  live_count_ = live;
  unmapped_count_ = unmapped;
  field_.set_window(mask_.data(), Pose2{origin_.x, origin_.y, 0.0});
  return status;
}

// The frame's new readings: into the ring (hits) or into the OctoMap (octomap). Each source is
// validated here either way; an invalid one is skipped and reported in status. True when a
// reading was new.
bool LocalClearanceMap::insert_readings(const Pose2& map_T_base, const SensorFrame& frame, Status& status) noexcept {
  bool inserted = false;
  if (world_) world_->begin_frame();
  const std::size_t lasers = std::min(layout_.lasers.size(), static_cast<std::size_t>(kMaxLasers));
  for (std::size_t i = 0; i < lasers; ++i) {
    const Stamped<LaserFrame>& in = frame.lasers[i];
    const LaserSpec& spec = layout_.lasers[i];
    const Pose2 map_T_view = map_T_base * spec.base_T_sensor;
    views_[i] = LaserView{map_T_view.position(), {std::cos(map_T_view.yaw), std::sin(map_T_view.yaw)},
                          std::cos(0.5 * spec.fov_rad), spec.range_max_m};
    if (!in.received() || !std::isfinite(in.stamp) || !(in.stamp > last_laser_stamp_[i])) continue;
    if (in.value.beam_count != spec.beam_count) {
      status = Status::input_invalid_laser;
      continue;
    }
    bool valid = true;
    for (int b = 0; b < spec.beam_count; ++b) {
      const float r = in.value.ranges[static_cast<std::size_t>(b)];
      valid = valid && !std::isnan(r) && r >= 0.0f;
    }
    if (!valid) {
      status = Status::input_invalid_laser;
      continue;
    }
    last_laser_stamp_[i] = in.stamp;
    inserted = true;
    const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
    const Vec2 o = map_T_sensor.position();
    for (int b = 0; b < spec.beam_count; ++b) {
      const double r = in.value.ranges[static_cast<std::size_t>(b)];
      if (r < spec.range_min_m) continue;  // below the minimum range: no information
      const bool hit = r < spec.range_max_m;
      const double a = map_T_sensor.yaw + spec.beam_angle(b);
      const Vec2 end = o + Vec2{std::cos(a), std::sin(a)} * (hit ? r : spec.range_max_m);
      if (world_) {
        world_->laser_beam(o, end, spec.height_m, hit, in.stamp);
        continue;
      }
      if (config_.clear_along_beams) clear_ray(o, end);
      if (hit) mark_hit(end, in.stamp, true);
    }
    if (world_) world_->commit_laser();
  }
  if (config_.use_sonars) {
    const std::size_t sonars = std::min(layout_.sonars.size(), static_cast<std::size_t>(kMaxSonars));
    for (std::size_t i = 0; i < sonars; ++i) {
      const Stamped<SonarReading>& in = frame.sonars[i];
      const SonarSpec& spec = layout_.sonars[i];
      if (!in.received() || !std::isfinite(in.stamp) || !(in.stamp > last_sonar_stamp_[i])) continue;
      const double r = in.value.range;
      if (std::isnan(r) || r < 0.0) {
        status = Status::input_invalid_sonar;
        continue;
      }
      last_sonar_stamp_[i] = in.stamp;
      inserted = true;
      const Pose2 map_T_sensor = map_T_base * spec.base_T_sensor;
      if (r < spec.range_min_m) continue;  // inside the blind zone: says nothing
      if (world_) {
        world_->sonar(map_T_sensor, spec, r, in.stamp);  // no echo carves the cone free
        continue;
      }
      if (r >= spec.range_max_m) continue;
      // The echo may come from anywhere in the cone: mark the whole arc (conservative).
      const int samples = std::clamp(static_cast<int>(std::ceil(r * spec.cone_rad / (0.5 * res_))) + 1, 2, kMaxSonarArcSamples);
      for (int k = 0; k < samples; ++k) {
        const double a = map_T_sensor.yaw - 0.5 * spec.cone_rad + spec.cone_rad * k / (samples - 1);
        mark_hit(map_T_sensor.position() + Vec2{std::cos(a), std::sin(a)} * r, in.stamp, false);
      }
    }
  }

  if (frame.contacts.received() && std::isfinite(frame.contacts.stamp) && frame.contacts.stamp > last_contact_stamp_) {
    last_contact_stamp_ = frame.contacts.stamp;
    if (world_ && config_.use_infrared) {
      inserted = true;
      const std::size_t spots = std::min(layout_.infrared.size(), static_cast<std::size_t>(kMaxInfrared));
      for (std::size_t i = 0; i < spots; ++i) {
        world_->infrared(map_T_base * layout_.infrared[i].base_T_sensor, layout_.infrared[i], frame.contacts.value.infrared[i],
                         frame.contacts.stamp);
      }
    }
    const std::size_t bumpers = config_.use_bumpers ? std::min(layout_.bumpers.size(), static_cast<std::size_t>(kMaxBumpers)) : 0;
    for (std::size_t i = 0; i < bumpers; ++i) {
      if (!frame.contacts.value.bumpers[i]) continue;
      inserted = true;
      // Something touches the shell there: a hit one cell outside the bumper, along its facing.
      const Pose2 map_T_bumper = map_T_base * layout_.bumpers[i].base_T_sensor;
      if (world_) {
        world_->bumper(map_T_bumper, layout_.bumpers[i].height_m, frame.contacts.stamp);
      } else {
        mark_hit(map_T_bumper.position() + map_T_bumper.rotate_vector({0.5 * res_, 0.0}), frame.contacts.stamp, false);
      }
    }
  }
  return inserted;
}

// The ring follows the OctoMap: a column hit on an occupied voxel is a (renewed) hit, a column
// whose last occupied voxel went free or was forgotten is cleared. Nothing else changed.
void LocalClearanceMap::follow_world(double now, const Pose2& map_T_base) noexcept {
  world_->finish_frame(now, map_T_base.position());
  for (const perception_detail::ColumnEvent& e : world_->events()) {
    if (e.gx < gx0_ || e.gy < gy0_ || e.gx >= gx0_ + n_ || e.gy >= gy0_ + n_) continue;
    if (e.hit) {
      mark_hit_cell(e.gx, e.gy, e.stamp, e.laser);
    } else if (!e.occupied) {
      const std::size_t s = slot_of(e.gx, e.gy);
      if (hit_key_[s] == key_of(e.gx, e.gy)) clear_hit(s);
    }
  }
}

bool LocalClearanceMap::seen_by_a_laser(Vec2 p) const noexcept {
  for (const LaserView& v : views_) {
    const Vec2 d = p - v.origin;
    const double r = norm(d);
    if (r <= v.range_m && dot(d, v.axis) >= r * v.cos_half_fov) return true;
  }
  return false;
}

bool LocalClearanceMap::laser_hit(std::size_t slot, std::int64_t gx, std::int64_t gy, double max_age_s) const noexcept {
  return hit_key_[slot] == key_of(gx, gy) && hit_laser_[slot] != 0 && now_ - hit_time_[slot] <= max_age_s;
}

bool LocalClearanceMap::near_prior_obstacle(std::int64_t gx, std::int64_t gy, int gap) const noexcept {
  for (int dj = -gap; dj <= gap; ++dj)
    for (int di = -gap; di <= gap; ++di)
      if (prior_obstacle_cell(gx + di, gy + dj)) return true;
  return false;
}

bool LocalClearanceMap::prior_obstacle_cell(std::int64_t gx, std::int64_t gy) const noexcept {
  if (!has_prior_) return false;
  if (!prior_aligned_) return prior_obstacle(anchor_ + Vec2{(static_cast<double>(gx) + 0.5) * res_, (static_cast<double>(gy) + 0.5) * res_});
  if (gx < 0 || gy < 0 || gx >= prior_.width() || gy >= prior_.height()) return config_.unknown_is_obstacle;
  const Cell c = prior_.at(static_cast<int>(gx), static_cast<int>(gy));
  return c == Cell::occupied || (c == Cell::unknown && config_.unknown_is_obstacle);
}

void LocalClearanceMap::live_obstacles(LiveObstacles& out, double prior_gap_m) const noexcept {
  out.count = 0;
  out.cell_size = res_;
  out.stamp = now_;
  out.truncated = false;
  if (!configured_) return;
  const int gap = std::isfinite(prior_gap_m) && prior_gap_m > 0.0 ? std::min(n_, static_cast<int>(std::ceil(prior_gap_m / res_ - 1e-9))) : 0;
  const int centre = n_ / 2;  // the robot's cell (see update())
  // The prior's Chebyshev distances of this window (update() made them) answer the gap test.
  const bool rolled = prior_window_valid_ && prior_gx0_ == gx0_ && prior_gy0_ == gy0_ && gap <= kPriorReach;
  // Calls f(i, j) for the live cells in row-major order, until f returns false.
  const auto for_each_live = [&](auto&& f) {
    for (int j = 0; j < n_; ++j) {
      const std::int64_t gy = gy0_ + j;
      const std::uint8_t* near_row = prior_near_.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(n_);
      bool go_on = true;
      for_each_held_in_row(hit_key_.data(), n_, gx0_, gy, [&](int i, std::size_t s) {
        // laser_hit(), written out: this runs for every held cell each cycle.
        if (!go_on || hit_laser_[s] == 0 || !(now_ - hit_time_[s] <= config_.hit_lifetime_s)) return;
        // (most live hits are the mapped walls themselves)
        if (rolled ? near_row[i] <= gap : near_prior_obstacle(gx0_ + i, gy, gap)) return;
        go_on = f(i, j);
      });
      if (!go_on) return;
    }
  };
  // Two passes only when the window holds more than the capacity: count per Chebyshev ring
  // around the robot, keep the rings that fit. Row-major order either way, so the same set of
  // cells gives the same sequence (the planner's hand-off compares snapshots element-wise).
  int max_ring = n_;
  if (live_count_ > LiveObstacles::kCapacity) {
    constexpr int kMaxRings = 1001;  // check() caps the window at 1000 cells a side
    int per_ring[kMaxRings] = {};
    for_each_live([&](int i, int j) {
      ++per_ring[std::min(kMaxRings - 1, std::max(std::abs(i - centre), std::abs(j - centre)))];
      return true;
    });
    int total = 0;
    max_ring = -1;
    for (int r = 0; r < kMaxRings && total + per_ring[r] <= LiveObstacles::kCapacity; ++r) {
      total += per_ring[r];
      max_ring = r;
    }
  }
  for_each_live([&](int i, int j) {
    if (std::max(std::abs(i - centre), std::abs(j - centre)) > max_ring) return true;
    if (out.count == LiveObstacles::kCapacity) {
      out.truncated = true;
      return false;
    }
    out.points[static_cast<std::size_t>(out.count++)] = origin_ + Vec2{(i + 0.5) * res_, (j + 0.5) * res_};
    return true;
  });
  if (out.truncated) return;
  out.truncated = max_ring < n_;
}

bool LocalClearanceMap::is_obstacle(int col, int row) const noexcept {
  return clearance_detail::CellMask{mask_.data(), n_, n_, res_, Pose2{origin_.x, origin_.y, 0.0}}.obstacle(col, row);
}

bool LocalClearanceMap::is_obstacle_at(Vec2 p) const noexcept {
  const double c = std::floor((p.x - origin_.x) / res_), r = std::floor((p.y - origin_.y) / res_);
  if (!(c >= 0.0 && r >= 0.0 && c < n_ && r < n_)) return true;
  return is_obstacle(static_cast<int>(c), static_cast<int>(r));
}

ClearanceResult LocalClearanceMap::clearance(const Pose2& map_T_base) const noexcept {
  if (!configured_ || !is_finite(map_T_base)) {
    ClearanceResult r;
    r.in_collision = true;
    return r;
  }
  const clearance_detail::CellMask m{mask_.data(), n_, n_, res_, Pose2{origin_.x, origin_.y, 0.0}};
  if (fcl_) return clearance_detail::query_clearance_fcl(m, field_, footprint_, *fcl_, map_T_base, config_.query_range_m);
  return clearance_detail::query_clearance(m, field_, footprint_, map_T_base, config_.query_range_m);
}

bool LocalClearanceMap::in_collision(const Pose2& map_T_base) const noexcept {
  if (!configured_ || !is_finite(map_T_base)) return true;
  const clearance_detail::CellMask m{mask_.data(), n_, n_, res_, Pose2{origin_.x, origin_.y, 0.0}};
  return clearance_detail::query_collision(m, field_, footprint_, map_T_base);
}

SweepResult LocalClearanceMap::sweep(const Pose2& map_T_base, Vec2 direction, DirectionFrame frame,
                                     double max_distance_m) const noexcept {
  return sweep_over(mask_, map_T_base, direction, frame, max_distance_m);
}

SweepResult LocalClearanceMap::sweep_over(const std::vector<std::uint8_t>& mask, const Pose2& map_T_base, Vec2 direction,
                                          DirectionFrame frame, double max_distance_m) const noexcept {
  if (!configured_ || !is_finite(map_T_base) || !is_finite(direction)) return SweepResult{};
  const double cap = 0.5 * config_.size_m - footprint_.circumscribed_radius() - res_;
  const clearance_detail::CellMask m{mask.data(), n_, n_, res_, Pose2{origin_.x, origin_.y, 0.0}};
  return clearance_detail::query_sweep(m, footprint_, map_T_base, direction, frame, std::min(max_distance_m, cap));
}

double LocalClearanceMap::oldest_unmapped(const std::vector<double>& since, Vec2 p, double radius_m) const noexcept {
  if (!configured_ || !is_finite(p) || !(radius_m >= 0.0)) return 0.0;
  const std::int64_t cx = floor_cell((p.x - anchor_.x) / res_), cy = floor_cell((p.y - anchor_.y) / res_);
  const int r = std::min(n_ / 2, static_cast<int>(std::ceil(radius_m / res_)));
  double oldest = now_;
  for (std::int64_t gy = cy - r; gy <= cy + r; ++gy)
    for (std::int64_t gx = cx - r; gx <= cx + r; ++gx) {
      if (gx < gx0_ || gy < gy0_ || gx >= gx0_ + n_ || gy >= gy0_ + n_) continue;
      const std::size_t s = slot_of(gx, gy);
      if (!laser_hit(s, gx, gy, config_.hit_lifetime_s) || prior_obstacle_cell(gx, gy)) continue;
      oldest = std::min(oldest, since[s]);
    }
  return now_ - oldest;
}

double LocalClearanceMap::unmapped_age(Vec2 p, double radius_m) const noexcept {
  return oldest_unmapped(first_seen_, p, radius_m);
}

double LocalClearanceMap::unmapped_held_s(Vec2 p, double radius_m) const noexcept {
  return oldest_unmapped(held_since_, p, radius_m);
}

SweepResult LocalClearanceMap::sweep_unmapped(const Pose2& map_T_base, Vec2 direction, DirectionFrame frame,
                                              double max_distance_m) const noexcept {
  return sweep_over(unmapped_mask_, map_T_base, direction, frame, max_distance_m);
}

}  // namespace walkmate
