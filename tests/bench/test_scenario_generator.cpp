// The scenario generator (issue 19) on real maps and on the project's own office map: 200
// scenarios per map that the validator accepts, covering every kind, profile, contact, mode,
// obstacle type, passer-by, fault and recorded walk; routes of 2-4 legs and 7-40 m; obstacles
// that leave a way round; the same seed giving the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "bench/map_space.hpp"
#include "bench/obstacle_placer.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/bench/scenario_generator.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/scenario/scenario.hpp"

using namespace walkmate;
using namespace walkmate::bench;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("walkmate_generator_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

GeneratorOptions options(int count, std::uint64_t seed, bool twins) {
  GeneratorOptions o;
  o.count = count;
  o.seed = seed;
  o.twins = twins;
  o.tracks_dir = WALKMATE_MAPS_DIR "/pedestrians";
  return o;
}

// Generates 200 scenarios (with twins) for a map, writes them, and checks each with the
// validator and the coverage the issue asks for.
void check_map(const std::string& stem) {
  const std::string map = WALKMATE_MAPS_DIR "/" + stem + ".yaml";
  const fs::path dir = temp_dir(stem);
  const std::vector<GeneratedScenario> generated = generate_scenarios(map, dir.string(), options(200, 11, true));
  write_generated(generated);
  std::size_t originals = 0;
  std::set<std::string> kinds, profiles, contacts, modes, obstacle_types, fault_kinds, fault_sensors;
  int blocked = 0, crowds = 0, tracks = 0;
  MapSpace space(map);
  for (const GeneratedScenario& g : generated) {
    if (!g.twin) ++originals;
    // A twin differs from its walk only in name, mode and expect: the parser checks it, the
    // validator (which also loads the map and the recordings) checks every walk.
    const std::vector<std::string> problems = g.twin ? std::vector<std::string>{} : validate_scenario(g.file);
    ASSERT_TRUE(problems.empty()) << g.file << ": " << problems.front();
    const Scenario s = load_scenario(g.file);
    EXPECT_EQ(s.kind, g.kind);
    kinds.insert(s.kind);
    profiles.insert(to_string(s.user.profile));
    modes.insert(to_string(s.mode));
    if (s.mode != ControlMode::follow) {
      contacts.insert(to_string(s.user.contact));
      ASSERT_GE(s.route.size(), 2u) << g.file;
      ASSERT_LE(s.route.size(), 4u) << g.file;
      std::vector<Vec2> poly{s.start.position()};
      poly.insert(poly.end(), s.route.begin(), s.route.end());
      double length = 0.0;
      for (std::size_t i = 1; i < poly.size(); ++i) length += norm(poly[i] - poly[i - 1]);
      EXPECT_GE(length, 7.0 - 1e-3) << g.file;
      EXPECT_LE(length, 40.0 + 1e-3) << g.file;
      ASSERT_TRUE(s.user.speed.has_value());
      EXPECT_GE(*s.user.speed, 0.2 - 1e-3);
      EXPECT_LE(*s.user.speed, 0.35 + 1e-3);
      EXPECT_GE(s.user.force_scale, 0.5 - 1e-3);
      EXPECT_LE(s.user.force_scale, 2.0 + 1e-3);
      const double heading = std::atan2(s.route[0].y - s.start.y, s.route[0].x - s.start.x);
      const double want = s.user.contact == ContactPoint::front_shoulders ? heading + kPi : heading;
      EXPECT_NEAR(wrap_angle(s.start.yaw - want), 0.0, 1e-3) << g.file;
    }
    std::vector<ObstacleSpec> statics;
    for (const ObstacleSpec& o : s.obstacles) {
      obstacle_types.insert(o.type == ObstacleSpec::Type::box ? "box" : o.type == ObstacleSpec::Type::cylinder ? "cylinder" : "moving");
      if (o.type != ObstacleSpec::Type::moving) statics.push_back(o);
    }
    const bool is_blocked = g.yaml.find("no way round") != std::string::npos;
    blocked += is_blocked && !g.twin;
    if (!statics.empty() && !g.twin) {
      // Re-checked from the file as written: the obstacles leave a way round, or the file says not.
      SampledRoute route;
      route.start = s.start.position();
      route.points = s.route;
      EXPECT_EQ(check_way_round(space, route, statics) == WayRound::clear, !is_blocked) << g.file;
    }
    for (const FaultSpec& f : s.faults) {
      fault_sensors.insert(f.sensor);
      fault_kinds.insert(std::to_string(static_cast<int>(f.kind)));
    }
    tracks += s.user.track.has_value();
    crowds += s.crowd.has_value();
    if (g.twin) {
      EXPECT_EQ(s.mode, ControlMode::non_assisted);
    }
  }
  EXPECT_EQ(originals, 200u);
  EXPECT_EQ(kinds.size(), scenario_kinds().size());
  EXPECT_EQ(profiles.size(), 6u);  // steady fatigue tremor hemiplegic heavy_leaner crutch
  EXPECT_EQ(contacts.size(), 3u);
  EXPECT_EQ(modes.size(), 3u);
  EXPECT_EQ(obstacle_types.size(), 3u);
  EXPECT_EQ(fault_kinds.size(), 5u);
  EXPECT_GE(fault_sensors.size(), 8u);
  EXPECT_GE(blocked, 1);
  EXPECT_GE(tracks, 10);
  EXPECT_GE(crowds, 5);
}

}  // namespace

TEST(ScenarioGenerator, CareHomeGivesValidVariedScenarios) { check_map("aaf_care_home"); }

TEST(ScenarioGenerator, UnseenOfficeMapGivesValidVariedScenarios) { check_map("walkmate_office"); }

TEST(ScenarioGenerator, SameSeedSameBytesOtherSeedOtherWalks) {
  for (const std::string stem : {"intel_lab", "walkmate_office"}) {
    const std::string map = WALKMATE_MAPS_DIR "/" + stem + ".yaml";
    const std::string dir = temp_dir("seed_" + stem).string();
    const auto a = generate_scenarios(map, dir, options(40, 5, true));
    const auto b = generate_scenarios(map, dir, options(40, 5, true));
    const auto c = generate_scenarios(map, dir, options(40, 6, true));
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].file, b[i].file);
      EXPECT_EQ(a[i].yaml, b[i].yaml) << a[i].file;
      if (i < c.size() && c[i].yaml != a[i].yaml) ++differ;
    }
    EXPECT_GT(differ, a.size() / 2) << stem;
    // A larger count keeps the first scenarios as they were.
    const auto more = generate_scenarios(map, dir, options(50, 5, true));
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].yaml, more[i].yaml) << a[i].file;
  }
}

TEST(ScenarioGenerator, MixWeightsTheKinds) {
  GeneratorOptions o = options(30, 3, false);
  o.mix = parse_mix("pushed_obstacles=2,follow_track=1");
  std::map<std::string, int> n;
  for (const GeneratedScenario& g : generate_scenarios(WALKMATE_MAPS_DIR "/intel_lab.yaml", temp_dir("mix").string(), o)) {
    ++n[g.kind];
  }
  EXPECT_EQ(n.size(), 2u);
  EXPECT_EQ(n["pushed_obstacles"], 20);
  EXPECT_EQ(n["follow_track"], 10);
}

TEST(ScenarioGenerator, BadMixAndBadMapAreClearErrors) {
  EXPECT_THROW(parse_mix("pushed_clear=1,teleport=2"), InputError);
  EXPECT_THROW(parse_mix("pushed_clear"), InputError);
  EXPECT_THROW(parse_mix("pushed_clear=x"), InputError);
  EXPECT_THROW(parse_mix("pushed_clear=0"), InputError);
  try {
    parse_mix("teleport=2");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("teleport"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pushed_obstacles"), std::string::npos);
  }
  EXPECT_THROW(generate_scenarios(WALKMATE_MAPS_DIR "/no_such_map.yaml", temp_dir("bad").string(), options(3, 1, false)),
               InputError);
}

TEST(ScenarioGenerator, GeneratedWalkRunsAndItsRowCarriesKindMapAndContact) {
  GeneratorOptions o = options(1, 2, false);
  o.mix = parse_mix("pushed_people=1");
  const fs::path dir = temp_dir("run");
  const auto generated = generate_scenarios(WALKMATE_MAPS_DIR "/walkmate_office.yaml", dir.string(), o);
  write_generated(generated);
  Scenario s = load_scenario(generated.at(0).file);
  s.duration = 4.0;  // a few seconds show that it runs
  const ScenarioResult r = run_one(s, "non_assisted");
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_EQ(r.kind, "pushed_people");
  EXPECT_EQ(r.map, "walkmate_office");
  EXPECT_EQ(r.contact, to_string(s.user.contact));
  const std::string json = results_json_text({r});
  EXPECT_NE(json.find("\"kind\": \"pushed_people\""), std::string::npos);
  EXPECT_NE(json.find("\"map\": \"walkmate_office\""), std::string::npos);
  EXPECT_NE(json.find("\"contact\": \""), std::string::npos);
}
