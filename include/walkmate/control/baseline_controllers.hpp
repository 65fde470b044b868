#pragma once
// The benchmark's baseline controllers, against which the shared-control blend is compared:
//   non_assisted     the study's non-assisted loop: the push, as the intent estimator reads it
//                    from the joint signals, mapped straight to velocity; only the motion limits
//                    (speed, acceleration) are applied. Nothing about obstacles.
//   reactive         the same, scaled as a whole by the compliance law R_c(d), d being the robot's
//                    own clearance estimate: the prior map's distance field sampled along the
//                    footprint's outline, and the fresh laser and sonar returns' distance to the
//                    footprint (a pressed bumper is d = 0).
//   follow_reactive  follow mode: the follow module's target twist (leg tracking on the lasers)
//                    clamped to the limits and scaled by R_c(d) like reactive.
// configure() may allocate and throws InputError; step() is noexcept and allocation-free.
#include <memory>
#include <vector>

#include "walkmate/clearance/distance_field.hpp"
#include "walkmate/clearance/footprint.hpp"
#include "walkmate/control/controller.hpp"
#include "walkmate/core/compliance.hpp"
#include "walkmate/core/limits.hpp"
#include "walkmate/core/sensor_layout.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/intent/intent_estimator.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

struct BaselineConfig {
  MotionLimits limits;
  intent::IntentConfig intent;
  intent::PatientProfile profile;
  ComplianceParams compliance;       ///< the study's law (eq. 5, B = 6/m)
  SensorLayout layout = pepper_sensor_layout();
  FootprintConfig footprint;
  FollowerConfig follower;
  double sensor_timeout_s = 0.5;     ///< returns older than this are not used for clearance
  double odometry_timeout_s = 0.2;   ///< no fresh pose: safe stop
  double outline_step_m = 0.05;      ///< spacing of the footprint outline samples
};

/// Accelerates the previous command toward the wanted one within the limits (speed, planar and
/// yaw acceleration) over dt. Used by every baseline so they respect the same limits.
Twist2 limit_command(const Twist2& wanted, const Twist2& previous, const MotionLimits& limits, double dt) noexcept;

/// The robot's own clearance estimate (prior map + sensors), as the reactive baselines use it.
class ClearanceEstimate {
 public:
  void configure(const OccupancyGrid& prior_map, const BaselineConfig& config);
  /// d (m) and the unit direction toward the nearest obstacle (base frame).
  double estimate(double now, const Pose2& map_T_base, const SensorFrame& sensors, Vec2& direction) const noexcept;
  /// The estimate at the step's pose through the compliance law: sets out.clearance_m,
  /// out.obstacle_direction and out.compliance, and returns R_c(d).
  double compliance(const ComplianceLaw& law, const StepInput& in, StepOutput& out) const noexcept;
  /// The prior map's distance field it measures against (shared with the follow law's places).
  std::shared_ptr<const DistanceField> prior_field() const noexcept { return field_; }

 private:
  std::shared_ptr<DistanceField> field_ = std::make_shared<DistanceField>();
  Footprint footprint_;
  std::vector<Vec2> outline_;  // base frame
  SensorLayout layout_;
  double timeout_ = 0.5;
};

class NonAssistedController : public Controller {
 public:
  void configure(const BaselineConfig& config);
  const char* name() const noexcept override { return "non_assisted"; }
  Status step(const StepInput& in, StepOutput& out) noexcept override;

 protected:
  /// Intent -> limited command; scale multiplies the wanted twist (R_c for reactive).
  Status drive(const StepInput& in, StepOutput& out, double scale) noexcept;
  BaselineConfig config_;
  intent::IntentEstimator intent_;
  Twist2 previous_{};
  double last_now_ = -1.0;
  bool configured_ = false;
};

class ReactiveController : public NonAssistedController {
 public:
  void configure(const BaselineConfig& config, const OccupancyGrid& prior_map);
  const char* name() const noexcept override { return "reactive"; }
  Status step(const StepInput& in, StepOutput& out) noexcept override;

 private:
  ClearanceEstimate clearance_;
  ComplianceLaw law_;
};

class FollowReactiveController : public Controller {
 public:
  void configure(const BaselineConfig& config, const OccupancyGrid& prior_map);
  const char* name() const noexcept override { return "follow_reactive"; }
  Status step(const StepInput& in, StepOutput& out) noexcept override;

 private:
  BaselineConfig config_;
  Follower follower_;
  ClearanceEstimate clearance_;
  ComplianceLaw law_;
  Twist2 previous_{};
  double last_now_ = -1.0;
  bool configured_ = false;
};

}  // namespace walkmate
