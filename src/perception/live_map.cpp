#include "walkmate/perception/live_map.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <utility>
#include <vector>

#include "perception/key_dedup.hpp"
#include "perception/octree_erase.hpp"
#include "perception/octree_leaf_finder.hpp"
#include "perception/octomap_file_check.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate {

using perception_detail::erase_leaf;
using perception_detail::KeyDedup;
using perception_detail::OctreeLeafFinder;

const char* to_string(RejectReason r) noexcept {
  switch (r) {
    case RejectReason::range_nan: return "range_nan";
    case RejectReason::range_negative: return "range_negative";
    case RejectReason::beam_count: return "beam_count";
    case RejectReason::time_backwards: return "time_backwards";
    case RejectReason::time_not_finite: return "time_not_finite";
    case RejectReason::pose_not_finite: return "pose_not_finite";
    case RejectReason::sonar_invalid: return "sonar_invalid";
    case RejectReason::sensor_index: return "sensor_index";
    case RejectReason::count: break;
  }
  return "unknown";
}

std::uint64_t RejectCounts::total() const {
  std::uint64_t t = 0;
  for (std::uint64_t c : by_reason) t += c;
  return t;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

float logodds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

// Where a planar sensor sits in the map, in 3D.
struct SensorPose {
  double x, y, yaw, z;
};
SensorPose sensor_pose(const Pose2& map_T_base, const Pose2& base_T_sensor, double height) {
  const Pose2 m = map_T_base * base_T_sensor;
  return {m.x, m.y, m.yaw, height};
}
octomap::point3d along(const SensorPose& s, double angle, double r) {
  return octomap::point3d(static_cast<float>(s.x + r * std::cos(s.yaw + angle)),
                          static_cast<float>(s.y + r * std::sin(s.yaw + angle)), static_cast<float>(s.z));
}
octomap::point3d origin_of(const SensorPose& s) {
  return octomap::point3d(static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.z));
}

}  // namespace

struct LiveMap::Impl {
  PerceptionConfig cfg;
  SensorLayout layout;
  bool configured = false;
  std::unique_ptr<octomap::OcTree> live;
  std::unique_ptr<octomap::OcTree> prior_tree;
  OccupancyGrid prior_grid;
  // One scan's updates, each cell once (see key_dedup.hpp); ray is OctoMap's ray buffer.
  octomap::KeyRay ray;
  KeyDedup free_cells, hit_cells;
  // Log-odds of the sensor models and thresholds.
  float lo_hit = 0, lo_miss = 0, lo_sonar_hit = 0, lo_sonar_miss = 0, lo_ir_hit = 0;
  float lo_occ = 0, lo_free = 0, lo_clamp_max = 0, lo_clamp_min = 0;
  double decay_tau_s = 0.0;
  // Last accepted stamp per source: lasers, sonars, contacts, generic scans.
  std::array<double, kMaxLasers> laser_stamp{};
  std::array<double, kMaxSonars> sonar_stamp{};
  double contacts_stamp = kNaN;
  double scan_stamp = kNaN;
  double last_maintain = kNaN;
  RejectCounts rejected;

  Status reject(RejectReason r, Status s) {
    ++rejected.by_reason[static_cast<std::size_t>(r)];
    return s;
  }
  // ok: new stamp; finished: a repeat (skip quietly); else the rejection status.
  Status check_stamp(double stamp, double last) {
    if (std::isnan(stamp) || std::isinf(stamp)) return reject(RejectReason::time_not_finite, Status::input_invalid_time);
    if (!std::isnan(last)) {
      if (stamp < last) return reject(RejectReason::time_backwards, Status::input_invalid_time);
      if (stamp == last) return Status::finished;
    }
    return Status::ok;
  }

  void begin() {
    free_cells.clear();
    hit_cells.clear();
  }
  void add_free_ray(const octomap::point3d& a, const octomap::point3d& b) {
    // computeRayKeys covers the cells from a's up to (excluding) b's.
    if (!live->computeRayKeys(a, b, ray)) return;
    for (const octomap::OcTreeKey& k : ray) free_cells.insert(k);
  }
  void add_hit(const octomap::point3d& p) {
    octomap::OcTreeKey k;
    if (live->coordToKeyChecked(p, k)) hit_cells.insert(k);
  }
  // One cell's update (octree_leaf_finder.hpp); missing or pruned cells take the normal path,
  // which creates or expands nodes. Inner nodes are left stale (lazy) until maintain().
  OctreeLeafFinder leaves;
  void update(const octomap::OcTreeKey& k, float lo) {
    octomap::OcTreeNode* node = leaves.find(*live, k);
    if (node) {
      // OctoMap's updateNodeLogOdds(), inlined: add, then clamp.
      node->setLogOdds(std::min(lo_clamp_max, std::max(lo_clamp_min, node->getLogOdds() + lo)));
    } else {
      live->updateNode(k, lo, true);
    }
  }
  // Applies the scan: hits once each, free cells once each unless also hit in this scan.
  void commit(float lo_free_update, float lo_hit_update) {
    leaves.forget();
    for (const octomap::OcTreeKey& k : hit_cells.keys()) update(k, lo_hit_update);
    for (const octomap::OcTreeKey& k : free_cells.keys()) {
      if (!hit_cells.contains(k)) update(k, lo_free_update);
    }
  }

  // Beam-wise insertion shared by layout lasers and generic scans. Ranges were validated.
  void insert_beams(const SensorPose& s, const float* ranges, int count, double angle_min, double angle_inc,
                    double range_min, double range_max, double no_return_at, bool carve_no_return) {
    begin();
    const octomap::point3d o = origin_of(s);
    for (int i = 0; i < count; ++i) {
      const double r = static_cast<double>(ranges[i]);
      if (r < range_min) continue;  // too close to trust: says nothing
      const double a = angle_min + i * angle_inc;
      if (r >= no_return_at && !carve_no_return) continue;
      if (r >= range_max) {
        add_free_ray(o, along(s, a, range_max));
      } else {
        const octomap::point3d end = along(s, a, r);
        add_free_ray(o, end);
        add_hit(end);
      }
    }
    commit(lo_miss, lo_hit);
  }

  // Validates the ranges of a beam frame; ok or the rejection (counted).
  Status validate_ranges(const float* ranges, int count) {
    for (int i = 0; i < count; ++i) {
      const float r = ranges[i];
      if (std::isnan(r)) return reject(RejectReason::range_nan, Status::input_invalid_laser);
      if (r < 0.0f) return reject(RejectReason::range_negative, Status::input_invalid_laser);
    }
    return Status::ok;
  }

  Cell classify(float lo) const {
    if (lo >= lo_occ) return Cell::occupied;
    if (lo <= lo_free) return Cell::free;
    return Cell::unknown;
  }
};

LiveMap::LiveMap() : impl_(std::make_unique<Impl>()) {
  impl_->laser_stamp.fill(kNaN);
  impl_->sonar_stamp.fill(kNaN);
}
LiveMap::~LiveMap() = default;
LiveMap::LiveMap(LiveMap&&) noexcept = default;
LiveMap& LiveMap::operator=(LiveMap&&) noexcept = default;

void LiveMap::configure(const PerceptionConfig& config, const SensorLayout& layout) {
  std::string problem = check(config);
  if (problem.empty()) problem = check(layout);
  if (!problem.empty()) throw InputError("", "", "", problem);
  Impl& m = *impl_;
  m.cfg = config;
  m.layout = layout;
  m.live = std::make_unique<octomap::OcTree>(config.resolution_m);
  m.live->setClampingThresMin(config.clamp_min);
  m.live->setClampingThresMax(config.clamp_max);
  m.live->setProbHit(config.prob_hit);
  m.live->setProbMiss(config.prob_miss);
  m.live->setOccupancyThres(0.5);
  m.lo_hit = logodds(config.prob_hit);
  m.lo_miss = logodds(config.prob_miss);
  m.lo_sonar_hit = logodds(config.sonar_prob_hit);
  m.lo_sonar_miss = logodds(config.sonar_prob_miss);
  m.lo_ir_hit = logodds(config.infrared_prob_hit);
  m.lo_occ = logodds(config.occupied_thresh);
  m.lo_free = logodds(config.free_thresh);
  // The tree's own clamping values, so both update paths clamp identically.
  m.lo_clamp_max = m.live->getClampingThresMaxLog();
  m.lo_clamp_min = m.live->getClampingThresMinLog();
  if (config.decay_time_s > 0.0) {
    // Exponential decay of log-odds, L(t) = L0 exp(-t / tau), is memoryless, so one global
    // factor per maintain() call suffices (no per-cell time stamps). tau is chosen so that a
    // clamped cell leaves the occupied (and free) band by 0.9 decay_time_s, the margin covering
    // the discrete maintenance instants.
    const double occ = std::log(static_cast<double>(logodds(config.clamp_max) / m.lo_occ));
    const double fre = std::log(static_cast<double>(logodds(config.clamp_min) / m.lo_free));
    m.decay_tau_s = 0.9 * config.decay_time_s / std::max(occ, fre);
  } else {
    m.decay_tau_s = 0.0;
  }
  m.laser_stamp.fill(kNaN);
  m.sonar_stamp.fill(kNaN);
  m.contacts_stamp = kNaN;
  m.scan_stamp = kNaN;
  m.last_maintain = kNaN;
  m.rejected = RejectCounts{};
  m.configured = true;
}

bool LiveMap::configured() const noexcept { return impl_->configured; }
const PerceptionConfig& LiveMap::config() const noexcept { return impl_->cfg; }
const SensorLayout& LiveMap::layout() const noexcept { return impl_->layout; }

void LiveMap::set_prior(const OccupancyGrid& prior) {
  impl_->prior_tree.reset();
  impl_->prior_grid = prior;
}

void LiveMap::load_octomap_file(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path, "", "", "cannot open the OctoMap file");
  }
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".bt" || ext == ".ot") {
    // OctoMap itself would overflow the stack on a truncated or crafted node stream.
    if (const std::string why = perception::check_octomap_file(path, ext == ".bt"); !why.empty()) {
      throw InputError(path, "", "", "not a readable OctoMap " + ext + " file: " + why);
    }
  }
  std::unique_ptr<octomap::OcTree> tree;
  if (ext == ".bt") {
    tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(path) || tree->size() == 0) {
      throw InputError(path, "", "", "not a readable OctoMap binary (.bt) file, or it holds no cells");
    }
  } else if (ext == ".ot") {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(path));
    auto* as_occ = dynamic_cast<octomap::OcTree*>(any.get());
    if (!as_occ) throw InputError(path, "", "", "not a readable OctoMap (.ot) file of type OcTree");
    any.release();
    tree.reset(as_occ);
  } else {
    throw InputError(path, "", ext, "an OctoMap prior must be a .bt or .ot file");
  }
  impl_->prior_grid = OccupancyGrid();
  impl_->prior_tree = std::move(tree);
}

void LiveMap::clear_prior() {
  impl_->prior_tree.reset();
  impl_->prior_grid = OccupancyGrid();
}
bool LiveMap::has_prior() const noexcept { return impl_->prior_tree || !impl_->prior_grid.empty(); }

Status LiveMap::insert_laser(int laser_index, const Stamped<LaserFrame>& frame, const Pose2& map_T_base) {
  Impl& m = *impl_;
  if (!m.configured) return Status::not_configured;
  if (laser_index < 0 || laser_index >= static_cast<int>(m.layout.lasers.size())) {
    return m.reject(RejectReason::sensor_index, Status::input_invalid_laser);
  }
  const LaserSpec& spec = m.layout.lasers[static_cast<std::size_t>(laser_index)];
  if (!is_finite(map_T_base)) return m.reject(RejectReason::pose_not_finite, Status::input_invalid_odometry);
  double& last = m.laser_stamp[static_cast<std::size_t>(laser_index)];
  const Status t = m.check_stamp(frame.stamp, last);
  if (t == Status::finished) return Status::ok;
  if (t != Status::ok) return t;
  if (frame.value.beam_count != spec.beam_count) return m.reject(RejectReason::beam_count, Status::input_invalid_laser);
  const Status v = m.validate_ranges(frame.value.ranges.data(), frame.value.beam_count);
  if (v != Status::ok) return v;
  last = frame.stamp;
  const SensorPose s = sensor_pose(map_T_base, spec.base_T_sensor, spec.height_m);
  const double inc = spec.fov_rad / spec.beam_count;
  m.insert_beams(s, frame.value.ranges.data(), spec.beam_count, spec.beam_angle(0), inc, spec.range_min_m,
                 spec.range_max_m, spec.range_max_m, true);
  return Status::ok;
}

Status LiveMap::insert_sonar(int sonar_index, const Stamped<SonarReading>& reading, const Pose2& map_T_base) {
  Impl& m = *impl_;
  if (!m.configured) return Status::not_configured;
  if (sonar_index < 0 || sonar_index >= static_cast<int>(m.layout.sonars.size())) {
    return m.reject(RejectReason::sensor_index, Status::input_invalid_sonar);
  }
  const SonarSpec& spec = m.layout.sonars[static_cast<std::size_t>(sonar_index)];
  if (!is_finite(map_T_base)) return m.reject(RejectReason::pose_not_finite, Status::input_invalid_odometry);
  double& last = m.sonar_stamp[static_cast<std::size_t>(sonar_index)];
  const Status t = m.check_stamp(reading.stamp, last);
  if (t == Status::finished) return Status::ok;
  if (t != Status::ok) return t;
  const double r = static_cast<double>(reading.value.range);
  if (std::isnan(r) || r < 0.0) return m.reject(RejectReason::sonar_invalid, Status::input_invalid_sonar);
  last = reading.stamp;
  if (r < spec.range_min_m) return Status::ok;  // inside the blind zone: says nothing
  const bool echo = r < spec.range_max_m;
  const double res = m.cfg.resolution_m;
  // Free space stops one cell short of the echo so the arc is not carved by its own cone.
  const double free_r = echo ? std::max(0.0, r - res) : spec.range_max_m;
  const double arc_r = echo ? r : free_r;
  const SensorPose s = sensor_pose(map_T_base, spec.base_T_sensor, spec.height_m);
  m.begin();
  if (echo) {
    // The arc: points about half a cell apart along it.
    const int points = std::max(3, static_cast<int>(std::ceil(2.0 * spec.cone_rad * arc_r / res)) + 1);
    for (int i = 0; i < points; ++i) m.add_hit(along(s, -0.5 * spec.cone_rad + spec.cone_rad * i / (points - 1), r));
  }
  // The cone's inside: every cell of the sensor's layer whose centre lies in the sector. Cheaper
  // than rays, which pile up near the apex, and it leaves no gaps at the far end.
  octomap::OcTreeKey lo_key, hi_key;
  const double half = 0.5 * spec.cone_rad;
  double x0 = s.x, x1 = s.x, y0 = s.y, y1 = s.y;
  for (int i = 0; i <= 8; ++i) {  // the sector's extreme points: apex, arc samples
    const octomap::point3d p = along(s, -half + spec.cone_rad * i / 8.0, free_r);
    x0 = std::min(x0, static_cast<double>(p.x())); x1 = std::max(x1, static_cast<double>(p.x()));
    y0 = std::min(y0, static_cast<double>(p.y())); y1 = std::max(y1, static_cast<double>(p.y()));
  }
  if (free_r > 0.0 && m.live->coordToKeyChecked(x0 - res, y0 - res, s.z, lo_key) &&
      m.live->coordToKeyChecked(x1 + res, y1 + res, s.z, hi_key)) {
    const double cos_half = std::cos(half), ux = std::cos(s.yaw), uy = std::sin(s.yaw);
    octomap::OcTreeKey k = lo_key;
    for (unsigned kx = lo_key[0]; kx <= hi_key[0]; ++kx) {
      k[0] = static_cast<octomap::key_type>(kx);
      const double dx = m.live->keyToCoord(k[0]) - s.x;
      for (unsigned ky = lo_key[1]; ky <= hi_key[1]; ++ky) {
        k[1] = static_cast<octomap::key_type>(ky);
        const double dy = m.live->keyToCoord(k[1]) - s.y;
        const double d = std::hypot(dx, dy);
        if (d > free_r || (d > 0.0 && (dx * ux + dy * uy) < d * cos_half)) continue;
        m.free_cells.insert(k);
      }
    }
  }
  m.commit(m.lo_sonar_miss, m.lo_sonar_hit);
  return Status::ok;
}

Status LiveMap::insert_contacts(const Stamped<ContactSensors>& contacts, const Pose2& map_T_base) {
  Impl& m = *impl_;
  if (!m.configured) return Status::not_configured;
  if (!is_finite(map_T_base)) return m.reject(RejectReason::pose_not_finite, Status::input_invalid_odometry);
  const Status t = m.check_stamp(contacts.stamp, m.contacts_stamp);
  if (t == Status::finished) return Status::ok;
  if (t != Status::ok) return t;
  m.contacts_stamp = contacts.stamp;
  const double res = m.cfg.resolution_m;
  // Infrared: a silent spot carves its axis; a firing one puts moderate evidence on the axis
  // beyond its first cell (the obstacle is somewhere within range, and the first cell is the
  // shell the spot sits in).
  for (std::size_t i = 0; i < m.layout.infrared.size(); ++i) {
    const InfraredSpec& spec = m.layout.infrared[i];
    const SensorPose s = sensor_pose(map_T_base, spec.base_T_sensor, spec.height_m);
    m.begin();
    if (contacts.value.infrared[i]) {
      for (double d = res; d <= spec.range_m + 1e-9; d += 0.5 * res) m.add_hit(along(s, 0.0, d));
      m.commit(m.lo_miss, m.lo_ir_hit);
    } else {
      m.add_free_ray(origin_of(s), along(s, 0.0, spec.range_m));
      m.commit(m.lo_miss, m.lo_hit);
    }
  }
  // Bumpers: a press is contact, the most certain evidence there is: the cell just outside the
  // shell goes straight to clamp_max.
  m.begin();
  for (std::size_t i = 0; i < m.layout.bumpers.size(); ++i) {
    if (!contacts.value.bumpers[i]) continue;
    const BumperSpec& spec = m.layout.bumpers[i];
    const SensorPose s = sensor_pose(map_T_base, spec.base_T_sensor, spec.height_m);
    m.add_hit(along(s, 0.0, 0.5 * res));
  }
  m.commit(0.0f, 2.0f * m.lo_clamp_max + 10.0f);
  return Status::ok;
}

Status LiveMap::insert(const SensorFrame& frame, const Pose2& map_T_base) {
  Status first = Status::ok;
  auto keep = [&first](Status s) {
    if (first == Status::ok && s != Status::ok) first = s;
  };
  const Impl& m = *impl_;
  if (!m.configured) return Status::not_configured;
  for (std::size_t i = 0; i < m.layout.lasers.size(); ++i) {
    if (frame.lasers[i].received()) keep(insert_laser(static_cast<int>(i), frame.lasers[i], map_T_base));
  }
  for (std::size_t i = 0; i < m.layout.sonars.size(); ++i) {
    if (frame.sonars[i].received()) keep(insert_sonar(static_cast<int>(i), frame.sonars[i], map_T_base));
  }
  if (frame.contacts.received()) keep(insert_contacts(frame.contacts, map_T_base));
  return first;
}

Status LiveMap::insert_scan(const ScanView& scan, double stamp) {
  Impl& m = *impl_;
  if (!m.configured) return Status::not_configured;
  if (!is_finite(scan.map_T_sensor) || !std::isfinite(scan.height_m)) {
    return m.reject(RejectReason::pose_not_finite, Status::input_invalid_odometry);
  }
  const Status t = m.check_stamp(stamp, m.scan_stamp);
  if (t == Status::finished) return Status::ok;
  if (t != Status::ok) return t;
  if (scan.count < 0 || (scan.count > 0 && scan.ranges == nullptr) || !std::isfinite(scan.angle_min) ||
      !std::isfinite(scan.angle_increment)) {
    return m.reject(RejectReason::beam_count, Status::input_invalid_laser);
  }
  const Status v = m.validate_ranges(scan.ranges, scan.count);
  if (v != Status::ok) return v;
  m.scan_stamp = stamp;
  const SensorPose s{scan.map_T_sensor.x, scan.map_T_sensor.y, scan.map_T_sensor.yaw, scan.height_m};
  // Readings between the usable range and the sensor's no-return value are real but long and
  // grazing: they carve up to the usable range and mark nothing.
  m.insert_beams(s, scan.ranges, scan.count, scan.angle_min, scan.angle_increment, scan.range_min_m,
                 std::min(scan.range_max_m, m.cfg.max_scan_range_m), scan.range_max_m, scan.carve_no_return);
  return Status::ok;
}

void LiveMap::maintain(double now, Vec2 robot_map) {
  Impl& m = *impl_;
  if (!m.configured) return;
  double factor = 1.0;
  if (m.decay_tau_s > 0.0 && std::isfinite(now)) {
    if (!std::isnan(m.last_maintain) && now > m.last_maintain) factor = std::exp(-(now - m.last_maintain) / m.decay_tau_s);
    if (std::isnan(m.last_maintain) || now > m.last_maintain) m.last_maintain = now;
  }
  const double half = m.cfg.rolling_half_extent_m;
  const bool rolling = half > 0.0 && is_finite(robot_map);
  // Below this a cell carries next to no evidence: delete it rather than keep a node for it.
  const float forget = 0.05f;
  std::vector<std::pair<octomap::OcTreeKey, unsigned>> doomed;
  for (auto it = m.live->begin_leafs(), end = m.live->end_leafs(); it != end; ++it) {
    bool drop = false;
    if (rolling) {
      const double hs = 0.5 * it.getSize();
      drop = std::fabs(it.getX() - robot_map.x) - hs > half || std::fabs(it.getY() - robot_map.y) - hs > half;
    }
    if (!drop && factor < 1.0) {
      const float lo = static_cast<float>(static_cast<double>(it->getLogOdds()) * factor);
      it->setLogOdds(lo);
      drop = std::fabs(lo) < forget;
    }
    if (drop) doomed.emplace_back(it.getKey(), it.getDepth());
  }
  for (const auto& [key, depth] : doomed) erase_leaf(*m.live, key, depth);
  m.live->updateInnerOccupancy();
  m.live->prune();
}

namespace {

// Per output cell: bit 0 live free, 1 live occupied, 2 prior free, 3 prior occupied.
constexpr std::uint8_t kLiveFree = 1, kLiveOcc = 2, kPriorFree = 4, kPriorOcc = 8;

// Marks the grid cells covered by every leaf of tree inside the band.
template <class Classify>
void splat_tree(const octomap::OcTree& tree, const OccupancyGrid& grid, double band_lo, double band_hi,
                std::uint8_t free_bit, std::uint8_t occ_bit, Classify classify, std::vector<std::uint8_t>& flags) {
  if (tree.size() == 0) return;
  // The grid's map-frame bounding box (the grid may be rotated).
  const double w = grid.width() * grid.resolution(), h = grid.height() * grid.resolution();
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (const Vec2 c : {Vec2{0, 0}, Vec2{w, 0}, Vec2{0, h}, Vec2{w, h}}) {
    const Vec2 p = grid.map_T_grid().transform(c);
    x0 = std::min(x0, p.x); y0 = std::min(y0, p.y); x1 = std::max(x1, p.x); y1 = std::max(y1, p.y);
  }
  octomap::OcTreeKey kmin, kmax;
  const double eps = 1e-6;
  if (!tree.coordToKeyChecked(x0, y0, band_lo + eps, kmin) || !tree.coordToKeyChecked(x1, y1, band_hi - eps, kmax)) {
    // Partly outside the tree's addressable cube: fall back to a full walk with a bounds test.
    kmin = octomap::OcTreeKey(0, 0, 0);
    kmax = octomap::OcTreeKey(65535, 65535, 65535);
    if (!tree.coordToKeyChecked(0.0, 0.0, band_lo + eps, kmin)) return;
    kmin[0] = kmin[1] = 0;
    if (!tree.coordToKeyChecked(0.0, 0.0, band_hi - eps, kmax)) return;
    kmax[0] = kmax[1] = 65535;
  }
  const double res = grid.resolution();
  const bool rotated = grid.map_T_grid().yaw != 0.0;
  // The grid's extent in the map frame (its corner cells' centres, one cell of margin).
  Vec2 grid_lo{1e300, 1e300}, grid_hi{-1e300, -1e300};
  for (const auto& [c, r] : {std::pair{0, 0}, {grid.width() - 1, 0}, {0, grid.height() - 1}, {grid.width() - 1, grid.height() - 1}}) {
    const Vec2 q = grid.cell_center(c, r);
    grid_lo = Vec2{std::min(grid_lo.x, q.x - res), std::min(grid_lo.y, q.y - res)};
    grid_hi = Vec2{std::max(grid_hi.x, q.x + res), std::max(grid_hi.y, q.y + res)};
  }
  for (auto it = tree.begin_leafs_bbx(kmin, kmax), end = tree.end_leafs_bbx(); it != end; ++it) {
    const Cell c = classify(it->getLogOdds());
    if (c == Cell::unknown) continue;
    const double z = it.getZ(), s = it.getSize();
    if (z + 0.5 * s <= band_lo || z - 0.5 * s >= band_hi) continue;
    const std::uint8_t bit = c == Cell::occupied ? occ_bit : free_bit;
    const double step = std::min(s, res) * (rotated ? 0.5 : 1.0);
    const int n = std::max(1, static_cast<int>(std::lround(std::min(s / step, 1e9))));
    // Only the samples over the grid: a leaf of a coarse prior can be kilometres wide, and all
    // n * n samples hung project() (a fuzzing finding, tests/regressions).
    const double pitch = s / n, left = it.getX() - 0.5 * s, bottom = it.getY() - 0.5 * s;
    auto first = [&](double lo, double from) {
      return static_cast<int>(std::clamp(std::floor((lo - from) / pitch - 0.5), 0.0, n - 1.0));
    };
    auto last = [&](double hi, double from) {
      return static_cast<int>(std::clamp(std::ceil((hi - from) / pitch - 0.5), 0.0, n - 1.0));
    };
    const int i0 = first(grid_lo.x, left), i1 = last(grid_hi.x, left);
    const int j0 = first(grid_lo.y, bottom), j1 = last(grid_hi.y, bottom);
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const Vec2 p{left + (i + 0.5) * pitch, bottom + (j + 0.5) * pitch};
        int col = 0, row = 0;
        if (grid.world_to_cell(p, col, row)) flags[grid.index(col, row)] |= bit;
      }
    }
  }
}

}  // namespace

void LiveMap::project(OccupancyGrid& grid) const {
  const Impl& m = *impl_;
  if (!m.configured) return;
  const double band_lo = m.layout.band_min_z_m, band_hi = m.layout.band_max_z_m;
  if (grid.empty()) {
    // Size to cover everything known, aligned with the OctoMap's cell boundaries (multiples of
    // the resolution), so live cells map one to one onto grid cells.
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    auto grow = [&](double x, double y) {
      x0 = std::min(x0, x); y0 = std::min(y0, y); x1 = std::max(x1, x); y1 = std::max(y1, y);
    };
    for (const octomap::OcTree* t : {m.live.get(), m.prior_tree.get()}) {
      if (!t || t->size() == 0) continue;
      double a, b, c, d, e, f;
      t->getMetricMin(a, b, c);
      t->getMetricMax(d, e, f);
      grow(a, b);
      grow(d, e);
    }
    if (!m.prior_grid.empty()) {
      const double w = m.prior_grid.width() * m.prior_grid.resolution();
      const double h = m.prior_grid.height() * m.prior_grid.resolution();
      for (const Vec2 c : {Vec2{0, 0}, Vec2{w, 0}, Vec2{0, h}, Vec2{w, h}}) {
        const Vec2 p = m.prior_grid.map_T_grid().transform(c);
        grow(p.x, p.y);
      }
    }
    const double res = m.cfg.resolution_m;
    if (x0 > x1) {
      grid = OccupancyGrid(1, 1, res, Pose2{}, Cell::unknown);
      return;
    }
    x0 = std::floor(x0 / res + 1e-6) * res;
    y0 = std::floor(y0 / res + 1e-6) * res;
    const int w = std::max(1, static_cast<int>(std::ceil((x1 - x0) / res - 1e-6)));
    const int h = std::max(1, static_cast<int>(std::ceil((y1 - y0) / res - 1e-6)));
    grid = OccupancyGrid(w, h, res, Pose2{x0, y0, 0.0}, Cell::unknown);
  }
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()), 0);
  auto classify = [&m](float lo) { return m.classify(lo); };
  if (!m.prior_grid.empty()) {
    for (int row = 0; row < grid.height(); ++row) {
      for (int col = 0; col < grid.width(); ++col) {
        const Cell c = m.prior_grid.at_world(grid.cell_center(col, row));
        if (c == Cell::occupied) flags[grid.index(col, row)] |= kPriorOcc;
        if (c == Cell::free) flags[grid.index(col, row)] |= kPriorFree;
      }
    }
  }
  if (m.prior_tree) {
    // The file's own cells are clamped to its thresholds; judge them with ours.
    splat_tree(*m.prior_tree, grid, band_lo, band_hi, kPriorFree, kPriorOcc, classify, flags);
  }
  splat_tree(*m.live, grid, band_lo, band_hi, kLiveFree, kLiveOcc, classify, flags);
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      const std::uint8_t f = flags[grid.index(col, row)];
      // Any obstacle in the band blocks the base; a prior wall is never erased by live data.
      Cell c = Cell::unknown;
      if (f & (kPriorOcc | kLiveOcc)) {
        c = Cell::occupied;
      } else if (f & (kLiveFree | kPriorFree)) {
        c = Cell::free;
      }
      grid.set(col, row, c);
    }
  }
}

double LiveMap::live_probability(Vec2 p, double z) const {
  const Impl& m = *impl_;
  if (!m.configured) return -1.0;
  const octomap::OcTreeNode* n = m.live->search(p.x, p.y, z);
  return n ? n->getOccupancy() : -1.0;
}

Cell LiveMap::live_cell(Vec2 p, double z) const {
  const Impl& m = *impl_;
  if (!m.configured) return Cell::unknown;
  const octomap::OcTreeNode* n = m.live->search(p.x, p.y, z);
  return n ? m.classify(n->getLogOdds()) : Cell::unknown;
}

void LiveMap::write_bt(const std::string& path) {
  Impl& m = *impl_;
  if (!m.configured) throw InputError(path, "", "", "the live map is not configured");
  // .bt keeps only free/occupied per cell (split at the tree's occupancy threshold of 0.5). Copy
  // just the cells that classify as free or occupied with our thresholds, so that reading the
  // file back as a prior gives the same projection; cells in the unknown band are left out.
  octomap::OcTree out(m.cfg.resolution_m);
  out.setClampingThresMin(m.cfg.clamp_min);
  out.setClampingThresMax(m.cfg.clamp_max);
  const float lo_min = logodds(m.cfg.clamp_min), lo_max = logodds(m.cfg.clamp_max);
  const unsigned max_depth = m.live->getTreeDepth();
  for (auto it = m.live->begin_leafs(), end = m.live->end_leafs(); it != end; ++it) {
    const Cell c = m.classify(it->getLogOdds());
    if (c == Cell::unknown) continue;
    const float value = c == Cell::occupied ? lo_max : lo_min;
    // A pruned leaf stands for a cube of 2^(16 - depth) cells per axis: write each.
    const unsigned span = 1u << (max_depth - it.getDepth());
    const octomap::OcTreeKey k = it.getIndexKey();
    for (unsigned i = 0; i < span; ++i)
      for (unsigned j = 0; j < span; ++j)
        for (unsigned l = 0; l < span; ++l) {
          const octomap::OcTreeKey sub(static_cast<octomap::key_type>(k[0] + i), static_cast<octomap::key_type>(k[1] + j),
                                       static_cast<octomap::key_type>(k[2] + l));
          out.setNodeValue(sub, value, true);
        }
  }
  out.updateInnerOccupancy();
  out.prune();
  if (!out.writeBinaryConst(path)) throw InputError(path, "", "", "cannot write the OctoMap file");
}

std::size_t LiveMap::leaf_count() const noexcept { return impl_->live ? impl_->live->getNumLeafNodes() : 0; }
std::size_t LiveMap::memory_bytes() const noexcept { return impl_->live ? impl_->live->memoryUsage() : 0; }
const RejectCounts& LiveMap::rejected_counts() const noexcept { return impl_->rejected; }

}  // namespace walkmate
