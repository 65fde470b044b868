#pragma once
// What the person wants, behind one interface: the push read from the joints (assisted and
// non-assisted loops) or the person followed on foot (follow mode). The step asks the source
// once per cycle and never looks at which one it has.
#include "walkmate/control/step_io.hpp"
#include "walkmate/controller/controller_config.hpp"
#include "walkmate/follow/follower.hpp"
#include "walkmate/intent/intent_estimator.hpp"
#include "walkmate/planning/corridor.hpp"

namespace walkmate {

/// One cycle's reading of what the person wants.
struct IntentReading {
  Twist2 u_h;                   ///< the wanted motion, base frame
  Vec2 walk;                    ///< the walk the person asks for (base frame, m/s): the corridor
                                ///< leads only within 90 deg of it, at its speed
  Status status = Status::ok;   ///< ok, a normal state (idle, locked, waiting, searching) or a fault
  bool wants_motion = true;     ///< false: the base decelerates to a stop
  bool wants_corridor = true;   ///< the planner is asked for a corridor this cycle
  bool has_goal = false;        ///< the corridor leads to `goal` (else along the route or the push)
  Pose2 goal;                   ///< map frame
  bool latch_reset_asked = false;  ///< the therapist's reset gesture (for the safety layer's latch)
  double push_force_n = 0.0;    ///< the pushed modes' estimate; 0 in follow mode
  Vec2 push_force;              ///< base frame (N)
  double confidence = 0.0;
  FollowedPersonOutput followed;
};

class IntentSource {
 public:
  virtual ~IntentSource() = default;
  /// The nearest obstacle (d, unit direction n in the base frame) as perception sees it; a
  /// source that knows of people the lasers may miss makes one of them the nearest.
  virtual void nearest_obstacle(double /*now*/, const Pose2& /*map_T_base*/, double& /*d*/, Vec2& /*n_base*/) const noexcept {}
  /// Reads this cycle's input. last_command: what the base was sent last cycle (base frame).
  virtual IntentReading read(const StepInput& in, const Pose2& map_T_base, bool pose_ok,
                             const Twist2& last_command) noexcept = 0;
  /// What the newest corridor suggests for this reading (base frame) in u_c, given the base's
  /// projection onto it (nullptr: the base does not project, e.g. a non-finite pose); false when
  /// the corridor does not lead this reading (the step then suggests the push's safe part).
  virtual bool suggestion(const Corridor& corridor, const CorridorProjection* pr, const Pose2& map_T_base,
                          const IntentReading& reading, Twist2& u_c) const noexcept = 0;
  /// A hard half-plane for the blend (base frame): motion along `toward` at most `allowed` m/s.
  virtual bool keep_off(const Pose2& /*map_T_base*/, Vec2& /*toward*/, double& /*allowed*/) const noexcept { return false; }
};

/// The pushed modes: the estimator's u_h from the joints; the assisted loop idles below the push
/// threshold K. `record` receives the estimator's full output each cycle (for session summaries).
class PushSource final : public IntentSource {
 public:
  PushSource(intent::IntentEstimator& estimator, intent::IntentOutput& record) : estimator_(estimator), record_(record) {}
  void set_mode(ControlMode mode) noexcept { mode_ = mode; }
  IntentReading read(const StepInput& in, const Pose2& map_T_base, bool pose_ok, const Twist2& last_command) noexcept override;
  bool suggestion(const Corridor& corridor, const CorridorProjection* pr, const Pose2& map_T_base,
                  const IntentReading& reading, Twist2& u_c) const noexcept override;

 private:
  intent::IntentEstimator& estimator_;
  intent::IntentOutput& record_;
  ControlMode mode_ = ControlMode::assisted;
};

/// Follow mode: the follow law's u_h toward its place beside the tracked person.
class FollowSource final : public IntentSource {
 public:
  FollowSource(Follower& follower, const FollowerConfig& config) : follower_(follower), config_(config) {}
  void nearest_obstacle(double now, const Pose2& map_T_base, double& d, Vec2& n_base) const noexcept override;
  IntentReading read(const StepInput& in, const Pose2& map_T_base, bool pose_ok, const Twist2& last_command) noexcept override;
  bool suggestion(const Corridor& corridor, const CorridorProjection* pr, const Pose2& map_T_base,
                  const IntentReading& reading, Twist2& u_c) const noexcept override;
  bool keep_off(const Pose2& map_T_base, Vec2& toward, double& allowed) const noexcept override;

 private:
  Follower& follower_;
  const FollowerConfig& config_;
};

}  // namespace walkmate
