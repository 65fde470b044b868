// The scenario contract (docs/scenarios.md v1): every field read as specified, every broken
// file reported with its file, key and reason.
#include <gtest/gtest.h>

#include <string>

#include "walkmate/core/error.hpp"
#include "walkmate/scenario/pedestrian_tracks.hpp"
#include "walkmate/scenario/scenario.hpp"

using namespace walkmate;

namespace {
const std::string kData = std::string(WALKMATE_SOURCE_DIR) + "/tests/data/scenarios";

std::string joined_problems(const std::string& file) {
  std::string all;
  for (const std::string& p : validate_scenario(kData + "/broken/" + file)) all += p + "\n";
  return all;
}
}  // namespace

TEST(Scenario, ReadsEveryFieldOfTheContract) {
  const Scenario s = load_scenario(kData + "/good/full.yaml");
  EXPECT_EQ(s.version, 1);
  EXPECT_EQ(s.name, "g4s_every_field");
  EXPECT_NE(s.map_path.find("maps/g4s_office.yaml"), std::string::npos);
  EXPECT_DOUBLE_EQ(s.start.x, 12.73);
  EXPECT_EQ(s.mode, ControlMode::assisted);
  ASSERT_EQ(s.route.size(), 2u);
  EXPECT_DOUBLE_EQ(s.route[1].y, 21.0);
  EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.4);
  EXPECT_DOUBLE_EQ(s.duration, 60.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.user.profile, UserProfile::tremor);
  EXPECT_DOUBLE_EQ(s.user.force_scale, 1.5);
  ASSERT_TRUE(s.user.speed.has_value());
  EXPECT_DOUBLE_EQ(*s.user.speed, 0.25);
  EXPECT_EQ(s.user.contact, ContactPoint::front_shoulders);
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].type, ObstacleSpec::Type::box);
  EXPECT_DOUBLE_EQ(s.obstacles[0].pose.yaw, 0.3);
  EXPECT_DOUBLE_EQ(s.obstacles[0].size_y, 0.4);
  EXPECT_EQ(s.obstacles[1].type, ObstacleSpec::Type::cylinder);
  EXPECT_DOUBLE_EQ(s.obstacles[1].radius, 0.2);
  EXPECT_EQ(s.obstacles[2].type, ObstacleSpec::Type::moving);
  ASSERT_EQ(s.obstacles[2].waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(s.obstacles[2].waypoints[1].t, 10.0);
  EXPECT_DOUBLE_EQ(s.limits.max_speed, 0.3);
  EXPECT_DOUBLE_EQ(s.limits.max_accel, 0.25);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[1].sensor, "sonar_front");
  EXPECT_EQ(s.faults[1].kind, FaultSpec::Kind::ghost);
  EXPECT_DOUBLE_EQ(s.faults[0].to, 25.0);
  EXPECT_EQ(s.expect.success, true);
  EXPECT_EQ(s.expect.collisions, 0);
}

TEST(Scenario, DefaultsOfOptionalFieldsAreTheSpecs) {
  const Scenario s = load_scenario(kData + "/good/minimal.yaml");
  EXPECT_DOUBLE_EQ(s.start.yaw, 0.0);
  EXPECT_EQ(s.mode, ControlMode::non_assisted);
  EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.5);
  EXPECT_DOUBLE_EQ(s.duration, 180.0);
  EXPECT_EQ(s.user.profile, UserProfile::steady);
  EXPECT_DOUBLE_EQ(s.user.force_scale, 1.0);
  EXPECT_FALSE(s.user.speed.has_value());
  EXPECT_EQ(s.user.contact, ContactPoint::back);
  EXPECT_DOUBLE_EQ(s.limits.max_speed, 0.35);  // the clinical trial's
  EXPECT_DOUBLE_EQ(s.limits.max_accel, 0.3);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_TRUE(s.faults.empty());
  EXPECT_FALSE(s.expect.success.has_value());
}

TEST(Scenario, FollowTrackInsteadOfRoute) {
  const Scenario s = load_scenario(kData + "/good/follow_track.yaml");
  EXPECT_EQ(s.mode, ControlMode::follow);
  EXPECT_TRUE(s.route.empty());
  ASSERT_TRUE(s.user.track.has_value());
  EXPECT_EQ(s.user.track->id, 12);
  EXPECT_DOUBLE_EQ(s.user.track->frame_dt, 0.04);
  EXPECT_DOUBLE_EQ(s.user.track->time_scale, 2.0);
  EXPECT_DOUBLE_EQ(s.user.track->transform.x, 3.0);
  EXPECT_NE(s.user.track->path.find("maps/pedestrians/biwi_hotel.txt"), std::string::npos);
}

TEST(ScenarioValidation, GoodFilesHaveNoProblems) {
  for (const char* f : {"full.yaml", "minimal.yaml", "follow_track.yaml"}) {
    const auto problems = validate_scenario(kData + "/good/" + f);
    EXPECT_TRUE(problems.empty()) << f << ": " << (problems.empty() ? "" : problems[0]);
  }
}

TEST(ScenarioValidation, UnclosedYamlNamesTheFileAndLine) {
  const std::string p = joined_problems("unclosed_yaml.yaml");
  EXPECT_NE(p.find("unclosed_yaml.yaml:"), std::string::npos) << p;
  EXPECT_NE(p.find("YAML syntax error"), std::string::npos) << p;
}

TEST(ScenarioValidation, NanIsRejectedByKey) {
  const std::string p = joined_problems("nan_value.yaml");
  EXPECT_NE(p.find("start.x = '.nan'"), std::string::npos) << p;
  EXPECT_NE(p.find("finite"), std::string::npos) << p;
}

TEST(ScenarioValidation, MissingMapIsNamed) {
  const std::string p = joined_problems("missing_map.yaml");
  EXPECT_NE(p.find("map = '../../../../maps/no_such_building.yaml'"), std::string::npos) << p;
  EXPECT_NE(p.find("does not exist"), std::string::npos) << p;
}

TEST(ScenarioValidation, UnknownProfileListsTheKnownOnes) {
  const std::string p = joined_problems("unknown_profile.yaml");
  EXPECT_NE(p.find("user.profile = 'sprinter'"), std::string::npos) << p;
  EXPECT_NE(p.find("steady | fatigue | tremor | hemiplegic | heavy_leaner | crutch"), std::string::npos) << p;
}

TEST(ScenarioValidation, MissingRouteWithoutTrack) {
  EXPECT_NE(joined_problems("missing_route.yaml").find("route"), std::string::npos);
}

TEST(ScenarioValidation, StartOutsideTheMap) {
  EXPECT_NE(joined_problems("start_outside_map.yaml").find("start = '500"), std::string::npos);
}

TEST(ScenarioValidation, UnknownKeyIsNotSilentlyDropped) {
  const std::string p = joined_problems("unknown_key.yaml");
  EXPECT_NE(p.find("goal_tolerence: unknown key (did you mean 'goal_tolerance'?)"), std::string::npos) << p;
}

TEST(ScenarioValidation, TrackIdMustExistInTheFile) {
  EXPECT_NE(joined_problems("unknown_track_id.yaml").find("user.track.id = '999999'"), std::string::npos);
}

TEST(ScenarioValidation, FaultSensorVersionAndWaypointTimes) {
  EXPECT_NE(joined_problems("unknown_fault_sensor.yaml").find("faults[0].sensor = 'lidar_top'"), std::string::npos);
  EXPECT_NE(joined_problems("wrong_version.yaml").find("version = '2'"), std::string::npos);
  EXPECT_NE(joined_problems("waypoint_time_backwards.yaml").find("waypoint times must increase"), std::string::npos);
}

TEST(ScenarioFiles, FoldersAreSearchedAndMissingPathsReported) {
  std::vector<std::string> missing;
  const auto files = find_scenario_files({kData + "/broken", kData + "/good/minimal.yaml", "/no/such/dir"}, &missing);
  EXPECT_EQ(files.size(), 12u);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], "/no/such/dir");
  EXPECT_TRUE(std::is_sorted(files.begin(), files.begin() + 11));
}

TEST(PedestrianTracks, ReadsTheRecordedFilesAndReplaysThem) {
  const PedestrianTracks t = load_pedestrian_tracks(std::string(WALKMATE_MAPS_DIR) + "/pedestrians/biwi_hotel.txt");
  EXPECT_EQ(t.by_id.size(), 389u);  // SOURCES.md: 389 pedestrians
  std::size_t rows = 0;
  for (const auto& [id, s] : t.by_id) rows += s.size();
  EXPECT_EQ(rows, 6543u);
  const auto& samples = t.by_id.at(12);
  ASSERT_GE(samples.size(), 2u);
  // Replay at half speed, shifted: the k-th sample is reached at k * 10 frames * 0.04 s * 2.
  const ReplayedTrack r(samples, 0.04, 2.0, Pose2{3.0, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(r.start_time(), 0.0);
  const double t1 = (samples[1].frame - samples[0].frame) * 0.04 * 2.0;
  EXPECT_NEAR(r.times()[1], t1, 1e-12);
  EXPECT_NEAR(r.position_at(t1).x, samples[1].position.x + 3.0, 1e-12);
  EXPECT_NEAR(r.position_at(t1).y, samples[1].position.y + 1.0, 1e-12);
  const Vec2 mid = r.position_at(t1 / 2);
  EXPECT_NEAR(mid.x, 3.0 + 0.5 * (samples[0].position.x + samples[1].position.x), 1e-12);
  EXPECT_EQ(r.position_at(1e9), r.positions().back());  // holds the end
}

TEST(PedestrianTracks, MalformedRowsNameTheLine) {
  EXPECT_THROW(load_pedestrian_tracks("/no/such/file.txt"), InputError);
  const std::string path = ::testing::TempDir() + "/bad_tracks.txt";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("10\t1\t0.5\t0.5\n20\t1\tabc\t0.5\n", f);
  std::fclose(f);
  try {
    load_pedestrian_tracks(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "x");
    EXPECT_EQ(e.value(), "abc");
  }
}

// Extension (issue 19): a scenario's kind is read, optional, and one word.
TEST(ScenarioKind, IsReadOptionalAndOneWord) {
  const std::string base =
      "version: 1\nname: k\nmap: m.yaml\nstart: {x: 0, y: 0}\nmode: assisted\nroute:\n  - {x: 1, y: 0}\n";
  EXPECT_EQ(walkmate::parse_scenario(base, "k.yaml").kind, "");
  EXPECT_EQ(walkmate::parse_scenario(base + "kind: pushed_obstacles\n", "k.yaml").kind, "pushed_obstacles");
  EXPECT_THROW(walkmate::parse_scenario(base + "kind: two words\n", "k.yaml"), walkmate::InputError);
  EXPECT_THROW(walkmate::parse_scenario(base + "kind: [a]\n", "k.yaml"), walkmate::InputError);
}
