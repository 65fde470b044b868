#pragma once
// Builds each cycle's StepInput from the topics' messages, without ROS. Messages are queued per
// source as they arrive and applied in order up to the cycle's time, so that the input of a cycle
// depends only on the messages' stamps, not on when the network delivered them: a recorded walk
// replayed through the node gives the step the inputs it had when it was recorded.
//
// Sources and their stamps: each laser and sonar its own; the joints the older of joint_states
// and joint_commands (the push is their difference); the base pose and velocity the odometry's;
// bumpers, head touch and infrared are events held between messages (naoqi_driver publishes them
// on change) and carry the joint_states stamp, the driver's 50 Hz heartbeat. Temperatures come
// from the 1 Hz diagnostics and are held.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "walkmate_ros/naoqi_adapter.hpp"

namespace walkmate::naoqi {

/// Turns ROS stamps (integer nanoseconds) into the step's seconds: relative to an epoch (a
/// whole second near the start, so that doubles keep their precision) and exact on the control
/// grid, where a stamp and the cycle it was taken in compare equal.
class StepClock {
 public:
  explicit StepClock(double rate_hz);
  std::int64_t period_ns() const noexcept { return period_ns_; }
  bool has_epoch() const noexcept { return has_epoch_; }
  /// The epoch: the whole second at or below now_ns. Set once.
  void start(std::int64_t now_ns) noexcept;
  double seconds(std::int64_t stamp_ns) const noexcept;
  /// The cycle at or below time t_ns (cycles are multiples of the period since the epoch).
  std::int64_t cycle_at(std::int64_t t_ns) const noexcept;
  /// The step's time of a cycle.
  double cycle_time(std::int64_t cycle) const noexcept;
  std::int64_t cycle_ns(std::int64_t cycle) const noexcept { return epoch_ns_ + cycle * period_ns_; }

 private:
  std::int64_t period_ns_;
  std::int64_t epoch_ns_ = 0;
  bool has_epoch_ = false;
};

class InputAssembler {
 public:
  /// capacity: messages queued per source (a source with more waiting drops its oldest and
  /// counts it in dropped()).
  explicit InputAssembler(SensorLayout layout, std::size_t capacity = 512);

  // Each add_* converts a message and queues it; a message that does not convert is not queued
  // and its reason returned (the caller reports it; the source then goes stale).
  std::string add_naoqi_scan(const LaserScanData& scan);
  std::string add_laser_scan(int laser, const LaserScanData& scan);
  std::string add_sonar(int sonar, const RangeData& range);
  std::string add_infrared(int spot, const RangeData& range);
  std::string add_joint_states(const JointStateData& msg);
  std::string add_joint_commands(const JointStateData& msg);
  std::string add_joint_diagnostics(double stamp, const std::vector<JointDiagnosticData>& statuses);
  std::string add_odometry(const OdometryData& odom);
  std::string add_touch(double stamp, const TouchEvent& event);
  void add_person(double stamp, const PersonObservation& person);

  /// Applies every queued message stamped at or before now and writes the cycle's input.
  /// map_T_odom: the localisation (REP-105); without it the pose is reported never received.
  void assemble(double now, const Pose2& map_T_odom, bool have_localisation, StepInput& in);

  /// The sources not heard from at or before now, e.g. "laser_front, joint_commands"; empty
  /// when every source the step needs has sent at least one message.
  std::string missing(double now) const;
  std::size_t dropped() const noexcept { return dropped_; }
  const SensorLayout& layout() const noexcept { return layout_; }

 private:
  template <class T>
  struct Timed {
    double stamp;
    T value;
  };
  template <class T>
  using Queue = std::deque<Timed<T>>;
  template <class T>
  void push(Queue<T>& q, double stamp, T value);
  template <class T, class F>
  static void drain(Queue<T>& q, double now, F&& apply);

  struct JointMeasurement {
    std::array<double, kJointCount> sensed{}, current{};
  };
  struct JointCommand {
    std::array<double, kJointCount> commanded{};
  };
  struct Touch {
    bool infrared;
    int index;
    TouchEvent event;
    bool detected;
  };

  SensorLayout layout_;
  std::size_t capacity_;
  std::size_t dropped_ = 0;

  std::array<Queue<LaserFrame>, kMaxLasers> laser_q_;
  std::array<Queue<SonarReading>, kMaxSonars> sonar_q_;
  Queue<JointMeasurement> measured_q_;
  Queue<JointCommand> command_q_;
  Queue<JointSignals> thermal_q_;
  Queue<OdometryData> odom_q_;
  Queue<Touch> touch_q_;
  Queue<PersonObservation> person_q_;

  // The state as of the last assemble().
  SensorFrame sensors_;
  Stamped<JointSignals> joints_;
  double measured_stamp_, command_stamp_;
  Stamped<OdometryData> odom_;
  ContactSensors contacts_;
  Stamped<PersonObservation> person_;
  // First stamps, for missing().
  std::array<double, kMaxLasers> first_laser_;
  std::array<double, kMaxSonars> first_sonar_;
  double first_measured_, first_command_, first_odom_;
};

}  // namespace walkmate::naoqi
