#include "walkmate/follow/person_tracker.hpp"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "walkmate/core/error.hpp"
#include "follow/follow_fields.hpp"

namespace walkmate {

namespace {
using Mat4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat2 = Eigen::Matrix2d;

Eigen::Map<Mat4> cov(PersonTrack& t) { return Eigen::Map<Mat4>(t.covariance.data()); }
Eigen::Map<const Mat4> cov(const PersonTrack& t) { return Eigen::Map<const Mat4>(t.covariance.data()); }


// Cost of a pair outside the gate: never chosen over any gated pair, and recognisable after.
constexpr double kForbidden = 1e9;
}  // namespace

std::string check(const PersonTrackerConfig& c) { return schema::check_fields(c, "follow.tracker"); }

double PersonTrack::position_std_m() const noexcept {
  const Eigen::Map<const Mat4> P = cov(*this);
  const Mat2 S = P.topLeftCorner<2, 2>();
  // Largest eigenvalue of a symmetric 2x2 in closed form.
  const double m = 0.5 * (S(0, 0) + S(1, 1));
  const double d = std::sqrt(std::max(0.0, 0.25 * (S(0, 0) - S(1, 1)) * (S(0, 0) - S(1, 1)) + S(0, 1) * S(0, 1)));
  return std::sqrt(std::max(0.0, m + d));
}

void PersonTracker::configure(const PersonTrackerConfig& config) {
  if (const std::string e = check(config); !e.empty()) throw InputError("<config>", "follow.tracker", "", e);
  config_ = config;
  count_ = 0;
  steady_id_ = 0;
  last_time_ = -std::numeric_limits<double>::infinity();
  configured_ = true;
}

const PersonTrack* PersonTracker::find(int id) const noexcept {
  for (int i = 0; i < count_; ++i) {
    if (tracks_[static_cast<std::size_t>(i)].id == id) return &tracks_[static_cast<std::size_t>(i)];
  }
  return nullptr;
}

double PersonTracker::measurement_std(const PersonCandidate& z) const noexcept {
  switch (z.kind) {
    case CandidateKind::leg_pair: return config_.leg_pair_std_m;
    case CandidateKind::single_leg: return config_.single_leg_std_m;
    case CandidateKind::blob: return config_.blob_std_m;
    case CandidateKind::external: break;
  }
  // A less confident external tracker counts as a noisier one (never below 5 %).
  return config_.external_std_m / std::clamp(z.confidence, 0.05, 1.0);
}

double PersonTracker::mahalanobis2(const PersonTrack& t, Vec2 p, double measurement_std_m) noexcept {
  const Mat2 S = cov(t).topLeftCorner<2, 2>() + Mat2::Identity() * (measurement_std_m * measurement_std_m);
  const Eigen::Vector2d r(p.x - t.position.x, p.y - t.position.y);
  return r.dot(S.inverse() * r);
}

void PersonTracker::predict(PersonTrack& t, double to) const noexcept {
  const double dt = to - t.time_s;
  if (!(dt > 0.0)) return;
  Mat4 F = Mat4::Identity();
  F(0, 2) = F(1, 3) = dt;
  // Discrete white-acceleration noise: q^2 [dt^4/4 I, dt^3/2 I; dt^3/2 I, dt^2 I].
  const double q = t.id == steady_id_ ? config_.steady_accel_std_mps2 : config_.accel_std_mps2;
  const double q2 = q * q;
  Mat4 Q = Mat4::Zero();
  Q(0, 0) = Q(1, 1) = q2 * dt * dt * dt * dt / 4.0;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q2 * dt * dt * dt / 2.0;
  Q(2, 2) = Q(3, 3) = q2 * dt * dt;
  auto P = cov(t);
  P = F * P * F.transpose() + Q;
  t.position += t.velocity * dt;
  t.time_s = to;
}

void PersonTracker::correct(PersonTrack& t, const PersonCandidate& z, double stamp) const noexcept {
  const double sd = measurement_std(z);
  auto P = cov(t);
  const Mat2 R = Mat2::Identity() * (sd * sd);
  const Mat2 S = P.topLeftCorner<2, 2>() + R;
  // K = P H^T S^-1 with H = [I 0]: the first two columns of P.
  const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
  const Eigen::Vector2d r(z.position.x - t.position.x, z.position.y - t.position.y);
  Vec4 x(t.position.x, t.position.y, t.velocity.x, t.velocity.y);
  x += K * r;
  // Joseph form keeps P symmetric and positive definite in finite precision; K H puts K in
  // the first two columns (H = [I 0]).
  Mat4 KH = Mat4::Zero();
  KH.leftCols<2>() = K;
  const Mat4 IKH = Mat4::Identity() - KH;
  P = IKH * P * IKH.transpose() + K * R * K.transpose();
  t.position = {x(0), x(1)};
  t.velocity = {x(2), x(3)};
  const double speed = norm(t.velocity);
  if (speed > config_.max_speed_mps) t.velocity *= config_.max_speed_mps / speed;
  t.last_update_s = stamp;
  t.last_kind = z.kind;
  ++t.hits;
  if (t.state == TrackState::tentative && t.hits >= config_.confirm_hits) t.state = TrackState::confirmed;
}

int PersonTracker::spawn(double stamp, const PersonCandidate& z, TrackState state) noexcept {
  if (count_ >= kMaxPersonTracks || !is_finite(z.position)) return 0;
  PersonTrack& t = tracks_[static_cast<std::size_t>(count_++)];
  t = PersonTrack{};
  t.id = next_id_++;
  t.state = state;
  t.position = z.position;
  t.velocity = {};
  const double sd = measurement_std(z), sv = config_.initial_speed_std_mps;
  auto P = cov(t);
  P.setZero();
  P(0, 0) = P(1, 1) = sd * sd;
  P(2, 2) = P(3, 3) = sv * sv;
  t.time_s = t.born_s = t.last_update_s = stamp;
  t.hits = 1;
  t.last_kind = z.kind;
  if (t.hits >= config_.confirm_hits) t.state = TrackState::confirmed;
  return t.id;
}

int PersonTracker::add_confirmed(double stamp, const PersonCandidate& z) noexcept {
  if (!configured_ || !std::isfinite(stamp)) return 0;
  return spawn(stamp, z, TrackState::confirmed);
}

bool PersonTracker::update_track(int id, double stamp, const PersonCandidate& z) noexcept {
  if (!configured_ || !std::isfinite(stamp) || !is_finite(z.position)) return false;
  for (int i = 0; i < count_; ++i) {
    PersonTrack& t = tracks_[static_cast<std::size_t>(i)];
    if (t.id != id) continue;
    // An observation older than the estimate is applied at the estimate's time (a small error
    // for the tens of milliseconds a camera lags; never a prediction backwards).
    predict(t, stamp);
    const double d2 = mahalanobis2(t, z.position, measurement_std(z));
    if (d2 > config_.gate_chi2 || norm(z.position - t.position) > config_.gate_max_distance_m) return false;
    correct(t, z, std::max(stamp, t.time_s));
    return true;
  }
  return false;
}

Status PersonTracker::update(double now, const PersonCandidates& candidates) noexcept {
  if (!configured_) return Status::not_configured;
  if (!std::isfinite(now) || now < last_time_) return Status::input_invalid_time;
  last_time_ = now;
  for (int i = 0; i < count_; ++i) predict(tracks_[static_cast<std::size_t>(i)], now);

  const int rows = count_;
  const int cols = std::min(candidates.count, kMaxPersonCandidates);
  const int n = std::max(rows, cols);
  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  for (int r = 0; r < rows; ++r) row_match_[at(r)] = -1;
  if (rows > 0 && cols > 0) {
    // Cost: negative log-likelihood of the innovation (squared Mahalanobis distance plus the
    // log-determinant, so an uncertain coasting track does not win by its wide gate alone).
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        double cost = kForbidden;
        if (r < rows && c < cols) {
          const PersonTrack& t = tracks_[at(r)];
          const PersonCandidate& z = candidates[c];
          const double sd = measurement_std(z);
          const Mat2 S = cov(t).topLeftCorner<2, 2>() + Mat2::Identity() * (sd * sd);
          const Eigen::Vector2d res(z.position.x - t.position.x, z.position.y - t.position.y);
          const double d2 = res.dot(S.inverse() * res);
          if (d2 <= config_.gate_chi2 && res.norm() <= config_.gate_max_distance_m) {
            cost = d2 + std::log(S.determinant()) + (t.confirmed() ? 0.0 : config_.tentative_cost_penalty);
          }
        }
        cost_[at((r + 1) * (kN + 1) + c + 1)] = cost;
      }
    }
    solve_assignment(n, n);
  }
  // Matched tracks take their measurement.
  std::array<bool, kMaxPersonCandidates> taken{};
  for (int r = 0; r < rows; ++r) {
    const int c = row_match_[at(r)];
    if (c < 0 || c >= cols) continue;
    if (cost_[at((r + 1) * (kN + 1) + c + 1)] >= kForbidden) continue;
    correct(tracks_[at(r)], candidates[c], now);
    taken[at(c)] = true;
  }
  // Deletions (compact the array, keeping the order of birth).
  int kept = 0;
  for (int i = 0; i < count_; ++i) {
    const PersonTrack& t = tracks_[at(i)];
    const double timeout = t.confirmed() ? config_.confirmed_timeout_s : config_.tentative_timeout_s;
    if (now - t.last_update_s > timeout) continue;
    if (kept != i) tracks_[at(kept)] = t;
    ++kept;
  }
  count_ = kept;
  // Births from what nobody claimed, away from existing tracks (a person's unpaired other leg).
  const double sep2 = config_.birth_separation_m * config_.birth_separation_m;
  for (int c = 0; c < cols; ++c) {
    if (taken[at(c)]) continue;
    const PersonCandidate& z = candidates[c];
    bool near = false;
    for (int i = 0; i < count_ && !near; ++i) near = squared_norm(tracks_[at(i)].position - z.position) < sep2;
    if (!near) spawn(now, z, TrackState::tentative);
  }
  return Status::ok;
}

void PersonTracker::solve_assignment(int rows, int cols) noexcept {
  // Hungarian algorithm with potentials (Kuhn-Munkres, O(n^2 m)), rows <= cols, 1-based.
  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  const auto a = [&](int i, int j) { return cost_[at(i * (kN + 1) + j)]; };
  const double inf = std::numeric_limits<double>::infinity();
  std::fill(u_.begin(), u_.end(), 0.0);
  std::fill(v_.begin(), v_.end(), 0.0);
  std::fill(p_.begin(), p_.end(), 0);
  std::fill(way_.begin(), way_.end(), 0);
  for (int i = 1; i <= rows; ++i) {
    p_[0] = i;
    int j0 = 0;
    std::fill(minv_.begin(), minv_.begin() + cols + 1, inf);
    std::fill(used_.begin(), used_.begin() + cols + 1, false);
    do {
      used_[at(j0)] = true;
      const int i0 = p_[at(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used_[at(j)]) continue;
        const double cur = a(i0, j) - u_[at(i0)] - v_[at(j)];
        if (cur < minv_[at(j)]) { minv_[at(j)] = cur; way_[at(j)] = j0; }
        if (minv_[at(j)] < delta) { delta = minv_[at(j)]; j1 = j; }
      }
      for (int j = 0; j <= cols; ++j) {
        if (used_[at(j)]) { u_[at(p_[at(j)])] += delta; v_[at(j)] -= delta; }
        else minv_[at(j)] -= delta;
      }
      j0 = j1;
    } while (p_[at(j0)] != 0);
    do {
      const int j1 = way_[at(j0)];
      p_[at(j0)] = p_[at(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= cols; ++j) {
    const int i = p_[at(j)];
    if (i >= 1 && i <= rows && i - 1 < kN) row_match_[at(i - 1)] = j - 1;
  }
}

}  // namespace walkmate
