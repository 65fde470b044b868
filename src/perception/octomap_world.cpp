#include "perception/octomap_world.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "perception/key_dedup.hpp"
#include "perception/octree_erase.hpp"
#include "perception/octree_leaf_finder.hpp"

namespace walkmate::perception_detail {

namespace {
float logodds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }
constexpr int kMaxLayers = 32;  // band voxels per column (one bit each)
constexpr std::int64_t kKeyOffset = 32768;  // OctoMap's key of coordinate 0 (tree depth 16)

std::int64_t column_id(std::int64_t gx, std::int64_t gy) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(gx) << 32) ^ (gy & 0xffffffffLL);
}
}  // namespace

struct OctomapWorld::Impl {
  OctomapWorldConfig cfg;
  std::unique_ptr<octomap::OcTree> tree;
  float lo_laser_hit = 0, lo_laser_miss = 0, lo_sonar_hit = 0, lo_sonar_miss = 0, lo_ir_hit = 0;
  float lo_clamp_min = 0, lo_clamp_max = 0, lo_occupied = 0;
  int band_lo_key = 0, layers = 0;  // z key of the band's lowest voxel, band voxels per column
  octomap::KeyRay ray;
  KeyDedup free_cells, hit_cells;  // one reading's (or one laser frame's) updates, each cell once
  std::vector<octomap::OcTreeKey> sonar_voxels;  // the voxels sonar echoes made (see sonar())
  KeyDedup sonar_seen;
  struct Hit {
    octomap::OcTreeKey key;
    double stamp;
    bool laser;
  };
  std::vector<Hit> frame_hits;     // this frame's hits, for the renewals
  double laser_stamp = 0.0;        // stamp of the beams given since the last commit_laser()
  struct Column {
    std::uint32_t voxels = 0;      // occupied band voxels, bit per layer
    double last_hit = 0.0;
  };
  std::unordered_map<std::int64_t, Column> columns;  // the columns with an occupied band voxel
  std::vector<ColumnEvent> events;
  std::size_t changed = 0;
  bool rolled = false;  // last_centre is set
  Vec2 last_centre;     // the robot at the last frame: the rolling bounds' centre
  std::vector<std::pair<octomap::OcTreeKey, unsigned>> doomed;

  octomap::point3d to_tree(Vec2 p, double z) const {
    return octomap::point3d(static_cast<float>(p.x - cfg.anchor.x), static_cast<float>(p.y - cfg.anchor.y), static_cast<float>(z));
  }
  int layer_of(const octomap::OcTreeKey& k) const { return static_cast<int>(k[2]) - band_lo_key; }

  // One voxel's update. A voxel that exists at full depth and keeps its state is updated in
  // place; a new voxel, or one whose state flips, goes through updateNode(), so OctoMap's change
  // detection records exactly the voxels whose state changed, as it does for its own insertions.
  OctreeLeafFinder leaves;
  void update(const octomap::OcTreeKey& k, float lo) {
    octomap::OcTreeNode* node = leaves.find(*tree, k);
    if (node) {
      const float before = node->getLogOdds();
      const float after = std::min(lo_clamp_max, std::max(lo_clamp_min, before + lo));
      if ((before >= lo_occupied) == (after >= lo_occupied)) {
        node->setLogOdds(after);
        return;
      }
    }
    tree->updateNode(k, lo, true);
  }
  void begin() {
    free_cells.clear();
    hit_cells.clear();
  }
  void add_free_ray(const octomap::point3d& a, const octomap::point3d& b) {
    if (!tree->computeRayKeys(a, b, ray)) return;  // the cells from a's up to (excluding) b's
    for (const octomap::OcTreeKey& k : ray) free_cells.insert(k);
  }
  void add_hit(const octomap::point3d& p) {
    octomap::OcTreeKey k;
    if (tree->coordToKeyChecked(p, k)) hit_cells.insert(k);
  }
  // Applies one reading: hits once each, free cells once each unless also hit by it.
  void commit(float lo_free, float lo_hit, double stamp, bool laser) {
    leaves.forget();
    for (const octomap::OcTreeKey& k : hit_cells.keys()) {
      update(k, lo_hit);
      frame_hits.push_back(Hit{k, stamp, laser});
    }
    for (const octomap::OcTreeKey& k : free_cells.keys()) {
      if (!hit_cells.contains(k)) update(k, lo_free);
    }
  }
  bool occupied(const octomap::OcTreeKey& k) const {
    const octomap::OcTreeNode* n = tree->search(k);
    return n != nullptr && n->getLogOdds() >= lo_occupied;
  }
  ColumnEvent event_of(const octomap::OcTreeKey& k, bool occ) const {
    ColumnEvent e;
    e.gx = static_cast<std::int64_t>(k[0]) - kKeyOffset;
    e.gy = static_cast<std::int64_t>(k[1]) - kKeyOffset;
    e.occupied = occ;
    return e;
  }
  // Deletes a column's band voxels (its evidence is forgotten).
  void forget(std::int64_t gx, std::int64_t gy, std::uint32_t voxels) {
    const unsigned depth = tree->getTreeDepth();
    for (int l = 0; l < layers; ++l) {
      if ((voxels & (1u << l)) == 0) continue;
      const octomap::OcTreeKey k(static_cast<octomap::key_type>(gx + kKeyOffset), static_cast<octomap::key_type>(gy + kKeyOffset),
                                 static_cast<octomap::key_type>(band_lo_key + l));
      erase_leaf(*tree, k, depth);
    }
  }
};

OctomapWorld::OctomapWorld() : impl_(std::make_unique<Impl>()) {}
OctomapWorld::~OctomapWorld() = default;

void OctomapWorld::configure(const OctomapWorldConfig& config) {
  Impl& m = *impl_;
  m.cfg = config;
  m.tree = std::make_unique<octomap::OcTree>(config.resolution_m);
  m.tree->setClampingThresMin(config.clamp_min);
  m.tree->setClampingThresMax(config.clamp_max);
  m.tree->setOccupancyThres(0.5);
  m.tree->enableChangeDetection(true);
  m.lo_laser_hit = logodds(config.laser_hit);
  m.lo_laser_miss = logodds(config.laser_miss);
  m.lo_sonar_hit = logodds(config.sonar_hit);
  m.lo_sonar_miss = logodds(config.sonar_miss);
  m.lo_ir_hit = logodds(config.infrared_hit);
  m.lo_clamp_min = m.tree->getClampingThresMinLog();
  m.lo_clamp_max = m.tree->getClampingThresMaxLog();
  m.lo_occupied = m.tree->getOccupancyThresLog();
  octomap::OcTreeKey lo;
  m.tree->coordToKeyChecked(octomap::point3d(0.0f, 0.0f, static_cast<float>(config.band_min_z_m)), lo);
  m.band_lo_key = lo[2];
  const int span = static_cast<int>(std::ceil((config.band_max_z_m - config.band_min_z_m) / config.resolution_m - 1e-9));
  m.layers = std::clamp(span, 1, kMaxLayers);
  m.frame_hits.clear();
  m.frame_hits.reserve(4096);
  m.columns.clear();
  m.sonar_voxels.clear();
  m.sonar_voxels.reserve(4096);
  m.events.clear();
  m.events.reserve(4096);
  m.changed = 0;
  m.rolled = false;
}

void OctomapWorld::begin_frame() {
  Impl& m = *impl_;
  m.frame_hits.clear();
  m.events.clear();
  m.begin();
}

void OctomapWorld::laser_beam(Vec2 origin, Vec2 end, double height_m, bool hit, double stamp) {
  Impl& m = *impl_;
  const octomap::point3d a = m.to_tree(origin, height_m), b = m.to_tree(end, height_m);
  m.add_free_ray(a, b);
  if (hit) m.add_hit(b);
  m.laser_stamp = stamp;
}

void OctomapWorld::commit_laser() {
  Impl& m = *impl_;
  m.commit(m.lo_laser_miss, m.lo_laser_hit, m.laser_stamp, true);
  m.begin();
}

void OctomapWorld::sonar(const Pose2& map_T_sensor, const SonarSpec& spec, double r, double stamp) {
  Impl& m = *impl_;
  const double res = m.cfg.resolution_m, half = 0.5 * spec.cone_rad;
  const bool echo = r < spec.range_max_m;
  // Free space stops one cell short of the echo so that the arc is not carved by its own cone.
  const double free_r = echo ? std::max(0.0, r - res) : spec.range_max_m;
  const Vec2 o = map_T_sensor.position();
  const double z = spec.height_m;
  m.begin();
  if (echo) {
    const int points = std::max(3, static_cast<int>(std::ceil(2.0 * spec.cone_rad * r / res)) + 1);
    for (int i = 0; i < points; ++i) {
      const double a = map_T_sensor.yaw - half + spec.cone_rad * i / (points - 1);
      m.add_hit(m.to_tree(o + Vec2{std::cos(a), std::sin(a)} * r, z));
    }
  }
  // The cone's inside weakens the evidence already there: the sonar voxels (the only ones of the
  // sonars' layers) whose centre lies in the sector. A miss on an unknown voxel would make a node
  // per cell of a 3 m^2 cone for nothing the window reads. The list keeps the voxels a miss can
  // still weaken: it drops those at clamp_min, those the tree forgot, duplicates, and those
  // beyond the rolling bounds.
  octomap::OcTreeKey zk;
  m.tree->coordToKeyChecked(m.to_tree(o, z), zk);
  const double cos_half = std::cos(half), ux = std::cos(map_T_sensor.yaw), uy = std::sin(map_T_sensor.yaw);
  const Vec2 ot{o.x - m.cfg.anchor.x, o.y - m.cfg.anchor.y};
  const double reach = m.cfg.rolling_half_extent_m + 1.0;  // from the sonar, past the bounds round the base
  m.sonar_seen.clear();
  std::size_t kept = 0;
  for (const octomap::OcTreeKey& k : m.sonar_voxels) {
    const double dx = m.tree->keyToCoord(k[0]) - ot.x, dy = m.tree->keyToCoord(k[1]) - ot.y;
    if (std::fabs(dx) > reach || std::fabs(dy) > reach || !m.sonar_seen.insert(k)) continue;
    const double d2 = dx * dx + dy * dy, along = dx * ux + dy * uy;
    // Within free_r, and inside the cone: along >= |d| cos(half) (both sides squared, along >= 0).
    const bool inside = k[2] == zk[2] && !m.hit_cells.contains(k) && d2 <= free_r * free_r &&
                        (d2 == 0.0 || (along >= 0.0 && along * along >= d2 * cos_half * cos_half));
    if (!inside) {
      m.sonar_voxels[kept++] = k;
      continue;
    }
    const octomap::OcTreeNode* node = m.tree->search(k);
    if (node == nullptr) continue;  // forgotten
    m.free_cells.insert(k);
    if (node->getLogOdds() + m.lo_sonar_miss > m.lo_clamp_min) m.sonar_voxels[kept++] = k;
  }
  m.sonar_voxels.resize(kept);
  for (const octomap::OcTreeKey& k : m.hit_cells.keys()) {
    if (m.sonar_seen.insert(k)) m.sonar_voxels.push_back(k);
  }
  m.commit(m.lo_sonar_miss, m.lo_sonar_hit, stamp, false);
  m.begin();
}

void OctomapWorld::infrared(const Pose2& map_T_sensor, const InfraredSpec& spec, bool fired, double stamp) {
  Impl& m = *impl_;
  const double res = m.cfg.resolution_m;
  const Vec2 o = map_T_sensor.position(), u{std::cos(map_T_sensor.yaw), std::sin(map_T_sensor.yaw)};
  m.begin();
  if (fired) {
    // Somewhere on the axis within range, beyond the first cell (the shell the spot sits in).
    for (double d = res; d <= spec.range_m + 1e-9; d += 0.5 * res) m.add_hit(m.to_tree(o + u * d, spec.height_m));
    m.commit(0.0f, m.lo_ir_hit, stamp, false);
  } else {
    m.add_free_ray(m.to_tree(o, spec.height_m), m.to_tree(o + u * spec.range_m, spec.height_m));
    m.commit(m.lo_laser_miss, 0.0f, stamp, false);
  }
  m.begin();
}

void OctomapWorld::bumper(const Pose2& map_T_bumper, double height_m, double stamp) {
  Impl& m = *impl_;
  m.begin();
  m.add_hit(m.to_tree(map_T_bumper.position() + map_T_bumper.rotate_vector({0.5 * m.cfg.resolution_m, 0.0}), height_m));
  // Contact is the most certain evidence there is: straight to clamp_max.
  m.commit(0.0f, 2.0f * m.lo_clamp_max - 2.0f * m.lo_clamp_min, stamp, false);
  m.begin();
}

void OctomapWorld::finish_frame(double now, Vec2 robot_map) {
  Impl& m = *impl_;
  // 1. The voxels whose state changed (OctoMap's change detection), folded into columns.
  m.changed = 0;
  for (auto it = m.tree->changedKeysBegin(), end = m.tree->changedKeysEnd(); it != end; ++it) {
    const octomap::OcTreeKey& k = it->first;
    const int layer = m.layer_of(k);
    if (layer < 0 || layer >= m.layers) continue;
    ++m.changed;
    const bool occ = m.occupied(k);
    const ColumnEvent e = m.event_of(k, occ);
    const std::int64_t id = column_id(e.gx, e.gy);
    const std::uint32_t bit = 1u << layer;
    if (occ) {
      Impl::Column& c = m.columns[id];
      if (c.voxels == 0) m.events.push_back(e);
      c.voxels |= bit;
    } else if (auto found = m.columns.find(id); found != m.columns.end()) {
      found->second.voxels &= ~bit;
      if (found->second.voxels == 0) {
        m.columns.erase(found);
        m.events.push_back(e);
      }
    }
  }
  m.tree->resetChangeDetection();
  // 2. The frame's hits on occupied voxels renew their columns.
  for (const Impl::Hit& h : m.frame_hits) {
    const int layer = m.layer_of(h.key);
    if (layer < 0 || layer >= m.layers || !m.occupied(h.key)) continue;
    ColumnEvent e = m.event_of(h.key, true);
    Impl::Column& c = m.columns[column_id(e.gx, e.gy)];
    c.voxels |= 1u << layer;
    c.last_hit = std::max(c.last_hit, h.stamp);
    e.hit = true;
    e.laser = h.laser;
    e.stamp = h.stamp;
    m.events.push_back(e);
  }
  // 3. Decay: a column no reading hit for forget_after_s, or outside the rolling bounds, is
  // forgotten (the window would no longer count it anyway).
  const double res = m.cfg.resolution_m, half = m.cfg.rolling_half_extent_m;
  const auto outside = [&](std::int64_t gx, std::int64_t gy) {
    const double x = m.cfg.anchor.x + (static_cast<double>(gx) + 0.5) * res, y = m.cfg.anchor.y + (static_cast<double>(gy) + 0.5) * res;
    return std::fabs(x - robot_map.x) > half || std::fabs(y - robot_map.y) > half;
  };
  for (auto it = m.columns.begin(); it != m.columns.end();) {
    const std::int64_t gx = it->first >> 32, gy = static_cast<std::int32_t>(it->first & 0xffffffffLL);
    if (now - it->second.last_hit > m.cfg.forget_after_s || outside(gx, gy)) {
      m.forget(gx, gy, it->second.voxels);
      ColumnEvent e;
      e.gx = gx, e.gy = gy;
      m.events.push_back(e);
      it = m.columns.erase(it);
    } else {
      ++it;
    }
  }
  // 4. The rolling bounds for the rest (free voxels, voxels above the band): the strips the
  // bounds left since the last frame, so the cost follows the motion, not the tree's size.
  // Strips at least a cell wide: rolling on every small motion would walk the tree each cycle.
  const bool moved = std::fabs(robot_map.x - m.last_centre.x) >= res || std::fabs(robot_map.y - m.last_centre.y) >= res;
  if (m.rolled && moved) {
    m.doomed.clear();
    const Vec2 c0 = m.last_centre;
    const auto strip = [&](double x0, double y0, double x1, double y1) {
      if (!(x0 < x1 && y0 < y1)) return;
      const octomap::point3d lo = m.to_tree({x0, y0}, -1.0), hi = m.to_tree({x1, y1}, 3.0);
      for (auto it = m.tree->begin_leafs_bbx(lo, hi), end = m.tree->end_leafs_bbx(); it != end; ++it) {
        const double hs = 0.5 * it.getSize();
        const double x = it.getX() + m.cfg.anchor.x, y = it.getY() + m.cfg.anchor.y;
        if (std::fabs(x - robot_map.x) - hs > half || std::fabs(y - robot_map.y) - hs > half) m.doomed.emplace_back(it.getKey(), it.getDepth());
      }
    };
    const double margin = 2.0 * res;  // leaves straddling the old bounds
    const double ox0 = c0.x - half - margin, ox1 = c0.x + half + margin, oy0 = c0.y - half - margin, oy1 = c0.y + half + margin;
    strip(ox0, oy0, std::min(ox1, robot_map.x - half), oy1);   // left the bounds on the low x side
    strip(std::max(ox0, robot_map.x + half), oy0, ox1, oy1);   // ... the high x side
    strip(ox0, oy0, ox1, std::min(oy1, robot_map.y - half));   // ... low y
    strip(ox0, std::max(oy0, robot_map.y + half), ox1, oy1);   // ... high y
    std::sort(m.doomed.begin(), m.doomed.end(), [](const auto& a, const auto& b) {
      return a.first[0] != b.first[0] ? a.first[0] < b.first[0] : a.first[1] != b.first[1] ? a.first[1] < b.first[1] : a.first[2] < b.first[2];
    });
    m.doomed.erase(std::unique(m.doomed.begin(), m.doomed.end()), m.doomed.end());  // the strips overlap at corners
    for (const auto& [key, depth] : m.doomed) erase_leaf(*m.tree, key, depth);
  }
  if (!m.rolled || moved) m.last_centre = robot_map;
  m.rolled = true;
}

const std::vector<ColumnEvent>& OctomapWorld::events() const noexcept { return impl_->events; }
std::size_t OctomapWorld::changed_voxels() const noexcept { return impl_->changed; }
std::size_t OctomapWorld::leaf_count() const noexcept { return impl_->tree ? impl_->tree->getNumLeafNodes() : 0; }

double OctomapWorld::probability(Vec2 p, double z) const noexcept {
  const Impl& m = *impl_;
  if (!m.tree) return -1.0;
  const octomap::OcTreeNode* n = m.tree->search(m.to_tree(p, z));
  return n ? n->getOccupancy() : -1.0;
}

}  // namespace walkmate::perception_detail
