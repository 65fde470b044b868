// Simulated sensors against the truth, and each fault kind's effect on what the controller gets.
#include <gtest/gtest.h>

#include <cmath>

#include "walkmate/sim/sim_sensors.hpp"

using namespace walkmate;
using namespace walkmate::sim;

namespace {
// A 10 m x 10 m room at 0.05 m with a wall at x = 6.0 (cells from column 120).
World room() {
  OccupancyGrid g(200, 200, 0.05, Pose2{0, 0, 0}, Cell::free);
  for (int r = 0; r < 200; ++r) g.set(120, r, Cell::occupied);
  return World(g, {});
}
FaultSpec fault(const char* sensor, double from, double to, FaultSpec::Kind k) {
  FaultSpec f;
  f.sensor = sensor, f.from = from, f.to = to, f.kind = k;
  return f;
}
}  // namespace

TEST(SimSensors, FrontLaserSeesTheWallAtItsRate) {
  const World w = room();
  const FaultSchedule none;
  SimSensors s(pepper_sensor_layout(), &none, 1);
  const Pose2 robot{4.0, 5.0, 0.0};
  int frames = 0;
  double last_stamp = -1.0;
  for (int k = 0; k < 500; ++k) {  // 10 s at 50 Hz
    s.update(k * 0.02, w, robot, std::nullopt);
    const auto& f = s.frame().lasers[0];
    if (f.received() && f.stamp != last_stamp) ++frames, last_stamp = f.stamp;
  }
  EXPECT_NEAR(frames, 67, 2);  // 6.66 Hz
  const LaserSpec spec = pepper_sensor_layout().lasers[0];  // a copy: the layout is a temporary
  const auto& f = s.frame().lasers[0].value;
  ASSERT_EQ(f.beam_count, 15);
  for (int b = 0; b < 15; ++b) {
    // The wall's face is x = 6.0; the laser sits 0.0562 m ahead of the base origin.
    const double expected = (6.0 - 4.0 - 0.0562) / std::cos(spec.beam_angle(b));
    EXPECT_NEAR(static_cast<double>(f.ranges[static_cast<std::size_t>(b)]), expected, 0.1) << b;
  }
  // The back sonar sees nothing within its 2.5 m (the left wall of the grid is 4 m away).
  EXPECT_TRUE(std::isinf(s.frame().sonars[1].value.range));
  EXPECT_NEAR(static_cast<double>(s.frame().sonars[0].value.range), 6.0 - 4.0 - 0.0699, 0.15);
}

TEST(SimSensors, DropoutStopsNewFramesAndStaleFreezesTheStamp) {
  const World w = room();
  const FaultSchedule faults({fault("laser_front", 2.0, 4.0, FaultSpec::Kind::dropout),
                              fault("laser_left", 2.0, 4.0, FaultSpec::Kind::stale)});
  SimSensors s(pepper_sensor_layout(), &faults, 1);
  double front_at_2 = 0, left_at_2 = 0;
  for (int k = 0; k <= 250; ++k) {
    const double t = k * 0.02;
    // The robot turns so the left laser's values change while its stamp is stuck.
    s.update(t, w, Pose2{4.0, 5.0, 0.01 * k}, std::nullopt);
    if (k == 100) front_at_2 = s.frame().lasers[0].stamp, left_at_2 = s.frame().lasers[1].stamp;
    if (t > 2.2 && t < 4.0) {
      EXPECT_EQ(s.frame().lasers[0].stamp, front_at_2);
      EXPECT_EQ(s.frame().lasers[1].stamp, left_at_2);
    }
  }
  EXPECT_GT(s.frame().lasers[0].stamp, 4.3);  // frames again after the fault
  EXPECT_GT(s.frame().lasers[1].stamp, 4.3);
}

TEST(SimSensors, NoiseAndGhostCorruptTheReadings) {
  const World w = room();
  const FaultSchedule faults({fault("laser_front", 0.0, 100.0, FaultSpec::Kind::noise),
                              fault("sonar_back", 0.0, 100.0, FaultSpec::Kind::ghost)});
  SimSensors s(pepper_sensor_layout(), &faults, 1);
  const FaultSchedule none;
  SimSensors clean(pepper_sensor_layout(), &none, 1);
  double err_noisy = 0.0, err_clean = 0.0;
  int n = 0, ghosts = 0, sonar_frames = 0;
  double last_sonar = -1;
  for (int k = 0; k < 1000; ++k) {
    s.update(k * 0.02, w, Pose2{4.0, 5.0, 0.0}, std::nullopt);
    clean.update(k * 0.02, w, Pose2{4.0, 5.0, 0.0}, std::nullopt);
    const double truth = 6.0 - 4.0 - 0.0562 / 1.0;
    err_noisy += std::pow(static_cast<double>(s.frame().lasers[0].value.ranges[7]) - truth, 2);
    err_clean += std::pow(static_cast<double>(clean.frame().lasers[0].value.ranges[7]) - truth, 2);
    ++n;
    const auto& sb = s.frame().sonars[1];
    if (sb.stamp != last_sonar) {
      last_sonar = sb.stamp, ++sonar_frames;
      if (std::isfinite(sb.value.range)) ++ghosts;  // nothing is behind within range
    }
  }
  EXPECT_GT(std::sqrt(err_noisy / n), 0.2);
  EXPECT_LT(std::sqrt(err_clean / n), 0.05);
  EXPECT_NEAR(static_cast<double>(ghosts) / sonar_frames, 0.6, 0.12);
}

TEST(SimSensors, BumperNearestTheContactIsPressed) {
  const World w = room();
  const FaultSchedule none;
  SimSensors s(pepper_sensor_layout(), &none, 1);
  s.update(0.0, w, Pose2{4.0, 5.0, 0.0}, Vec2{-0.25, 0.0});
  EXPECT_FALSE(s.frame().contacts.value.bumpers[0]);
  EXPECT_TRUE(s.frame().contacts.value.bumpers[2]);
  s.update(0.02, w, Pose2{4.0, 5.0, 0.0}, std::nullopt);
  EXPECT_FALSE(s.frame().contacts.value.bumpers[2]);
}

TEST(SimFaults, PublishRules) {
  Stamped<int> c{1.0, 10};
  publish(c, 2.0, 20, FaultSpec::Kind::dropout);
  EXPECT_EQ(c.stamp, 1.0);
  EXPECT_EQ(c.value, 10);
  publish(c, 3.0, 30, FaultSpec::Kind::stale);
  EXPECT_EQ(c.stamp, 1.0);
  EXPECT_EQ(c.value, 30);
  publish(c, 4.0, 40, FaultSpec::Kind::freeze);
  EXPECT_EQ(c.stamp, 4.0);
  EXPECT_EQ(c.value, 30);
  publish(c, 5.0, 50, std::nullopt);
  EXPECT_EQ(c.stamp, 5.0);
  EXPECT_EQ(c.value, 50);
}
