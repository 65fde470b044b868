// The session summary speaks to therapists and patients (issue 24): a real simulated walk past
// a chair not in the map, with a laser fault on the way, rendered to PNG (rsvg-convert, from
// scripts/install-deps.sh), its words checked for the plain sentences and for the absence of
// developer jargon; follow mode has its own words; the language is a checked setting.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scratch_files.hpp"
#include "sequence.hpp"
#include "session/strings.hpp"
#include "svg_words.hpp"
#include "walkmate/bench/runner.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/session/session_report.hpp"

using namespace walkmate;
using namespace walkmate::session;
using walkmate::session::test::svg_words;
using walkmate::session::test::slurp;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const char* name) { return test::scratch("walkmate_session_words", name); }

// The PNG's width and height from its IHDR chunk (0, 0 when it is not a PNG).
std::pair<unsigned, unsigned> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.compare(12, 4, "IHDR") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

// Words no therapist should have to read: symbols, status enumerators, reason codes.
const char* const kJargon[] = {"R_c",          "compliance",         "collision_predicted", "obstacle_too_close",
                               "way_blocked",  "input_stale_laser",  "low_compliance",      "safety_status",
                               "deviation",    "Takeover",           "follow mode?",        "Safety stop"};

}  // namespace

TEST(SessionPlainWords, RealWalkPastAChairWithALaserFaultRendersToPng) {
  // care_home_chair (a chair 0.2 m off the route, not in the robot's map) with
  // fault_laser_stale's fault moved to when the robot is at the chair.
  const fs::path dir = scratch("walk");
  const fs::path scenario = dir / "chair_and_stale_laser.yaml";
  std::ofstream(scenario) << "version: 1\n"
                             "name: chair_and_stale_laser\n"
                             "map: " << WALKMATE_MAPS_DIR << "/aaf_care_home.yaml\n"
                             "start: {x: -30.0, y: -70.2, yaw: 0.0}\n"
                             "mode: assisted\n"
                             "route:\n  - {x: -16.0, y: -70.2}\n"
                             "goal_tolerance: 0.5\nduration: 100\nseed: 3\n"
                             "user: {profile: steady, contact: back}\n"
                             "obstacles:\n  - {type: box, x: -23.0, y: -70.0, yaw: 0.3, size_x: 0.45, size_y: 0.45}\n"
                             "faults:\n  - {sensor: laser_left, from: 40, to: 44, kind: stale}\n";
  bench::RunOptions options;
  options.out_dir = (dir / "out").string();
  const auto rows = bench::run_scenarios({scenario.string()}, options);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_FALSE(rows[0].error) << *rows[0].error;
  ASSERT_TRUE(rows[0].metrics);
  const fs::path svg_path = dir / "out" / "chair_and_stale_laser.session.svg";
  const fs::path json_path = dir / "out" / "chair_and_stale_laser.session.json";
  const fs::path png_path = dir / "out" / "chair_and_stale_laser.session.png";

  // Rendered by librsvg as a browser would: a picture of the plot and the panel.
  const std::string command = "rsvg-convert -o '" + png_path.string() + "' '" + svg_path.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command << " (rsvg-convert: scripts/install-deps.sh, librsvg2-bin)";
  const auto [w, h] = png_size(slurp(png_path));
  EXPECT_GE(w, 1200u);
  EXPECT_GE(h, 600u);

  const std::string words = svg_words(slurp(svg_path));
  for (const char* sentence : {
           "Walking session",
           "Date: 20",
           "Patient: simulated walker (chair_and_stale_laser, seed 3)",
           "Profile: steady",
           "The person pushed the robot; it helped steer around obstacles.",
           "How much the robot steered",
           "The robot helped steer ",
           "% of the session)",
           "at its strongest it did ",
           "When the robot stopped by itself",
           "Stops for a fault of the robot's sensors or software:",
           "At 0:40 it stopped for ",
           "because a laser scanner stopped sending fresh readings.",
           "the robot stops at 70 \u00b0C",
           "the robot's own estimate.",
           "the simulator's true measurement.",
           "what it steered round or stopped for",
           "obstacles not on its map, where they really were (simulator)",
       }) {
    EXPECT_NE(words.find(sentence), std::string::npos) << "missing \"" << sentence << "\" in:\n" << words;
  }
  for (const char* jargon : kJargon) {
    EXPECT_EQ(words.find(jargon), std::string::npos) << "jargon \"" << jargon << "\" in:\n" << words;
  }

  const nlohmann::json j = nlohmann::json::parse(slurp(json_path));
  EXPECT_EQ(j.at("profile_id"), "steady");
  EXPECT_EQ(j.at("mode"), "assisted");
  EXPECT_EQ(j.at("truth").at("source"), "simulator");
  EXPECT_DOUBLE_EQ(j.at("truth").at("min_clearance_m").get<double>(), rows[0].metrics->min_clearance_m);
  EXPECT_EQ(j.at("min_clearance").at("source"), "robot_estimate");
  EXPECT_DOUBLE_EQ(j.at("thermal").at("knee_temperature_limit_c").get<double>(), 70.0);
  // The fault: found within the laser's 0.5 s timeout (and two cycles), held until fresh frames.
  bool fault = false;
  for (const auto& e : j.at("robot_stops")) {
    if (e.at("status") != "input_stale_laser") continue;
    fault = true;
    EXPECT_EQ(e.at("kind"), "fault");
    EXPECT_GE(e.at("start_s").get<double>(), 40.0);
    EXPECT_LE(e.at("start_s").get<double>(), 40.6);
    EXPECT_NEAR(e.at("duration_s").get<double>(), 3.7, 0.4);
  }
  EXPECT_TRUE(fault) << j.at("robot_stops").dump();
  // What it steered round or stopped for includes the chair (0.45 m square at -23, -70): a cause
  // within its half-diagonal and the clearance estimate's cell of it.
  const Vec2 chair{-23.0, -70.0};
  auto near_chair = [&](const nlohmann::json& o) {
    return !o.is_null() && norm(Vec2{o.at("x_m").get<double>(), o.at("y_m").get<double>()} - chair) < 0.4;
  };
  int causes_at_chair = 0;
  for (const auto& e : j.at("takeovers").at("episodes")) causes_at_chair += near_chair(e.at("obstacle"));
  for (const auto& e : j.at("robot_stops")) causes_at_chair += near_chair(e.at("obstacle"));
  EXPECT_GT(causes_at_chair, 0);
  int seen_at_chair = 0;
  for (const auto& p : j.at("obstacles_near").at("points")) {
    seen_at_chair += norm(Vec2{p.at(0).get<double>(), p.at(1).get<double>()} - chair) < 0.4;
  }
  EXPECT_GT(seen_at_chair, 0);
  fs::remove_all(dir);
}

TEST(SessionPlainWords, FollowModeHasItsOwnWords) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  SessionInfo info;
  info.mode = ControlMode::follow;
  info.patient_id = "P-017";
  info.profile_id = "crutch_left";
  info.date = "2026-12-19T09:30:00Z";
  rec.set_info(info);
  test::Sequence seq(rec);
  test::Cycle walk = test::walking(0.3, 0.0);  // nobody pushes in follow mode
  walk.out.followed_person.tracking = true;
  walk.out.followed_person.position = Vec2{1.0, 0.8};
  seq.begin(walk);
  seq.run(20.0, walk);
  test::Cycle lost = walk;
  lost.out.followed_person.tracking = false;
  lost.out.status = Status::searching_person;
  seq.run(25.0, lost);
  const std::string words = svg_words(session_svg_text(rec.summary(), rec.config(), nullptr, ""));
  for (const char* sentence : {"Date: 2026-12-19 09:30 UTC", "Patient: P-017", "Profile: crutch_left",
                               "Follow mode: the robot walked beside the person; nobody pushes it.",
                               "The robot kept track of the person 80 % of the time.",
                               "It lost sight of the person once and looked for them (5 s).",
                               "the person it followed (robot's estimate)"}) {
    EXPECT_NE(words.find(sentence), std::string::npos) << "missing \"" << sentence << "\" in:\n" << words;
  }
  EXPECT_EQ(words.find("ushed the robot"), std::string::npos) << words;  // no push figures
  EXPECT_EQ(words.find("follow mode?"), std::string::npos) << words;
  EXPECT_NE(words.find("Highest 35.0 \u00b0C"), std::string::npos) << words;  // no limit given: no limit told
  EXPECT_EQ(words.find("the robot stops at"), std::string::npos) << words;
  const nlohmann::json j = nlohmann::json::parse(session_json_text(rec.summary(), rec.config()));
  EXPECT_EQ(j.at("mode"), "follow");
  EXPECT_EQ(j.at("patient_id"), "P-017");
  EXPECT_EQ(j.at("date"), "2026-12-19T09:30:00Z");
  EXPECT_NEAR(j.at("person").at("tracked_s").get<double>(), 20.0, 0.03);
  EXPECT_TRUE(j.at("thermal").at("knee_temperature_limit_c").is_null());
}

TEST(SessionPlainWords, LanguageIsACheckedSettingWithEnglishByDefault) {
  SessionConfig c;
  EXPECT_EQ(c.language, "en");
  EXPECT_EQ(c.check(), "");
  c.language = "xx";
  EXPECT_EQ(c.check(), "session.language = \"xx\": must be one of: en");
  SessionRecorder rec;
  try {
    rec.configure(c);
    FAIL() << "configure() accepted an unknown language";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("session.language"), std::string::npos) << e.what();
  }
}

TEST(SessionPlainWords, StringsTableFillsPlaceholdersAndNeverLosesAWord) {
  EXPECT_EQ(text::say("en", "safety.many", {{"count", "6"}, {"reason", text::phrase("en", "reason.-204")},
                                            {"time", text::duration("en", 7.4)}}),
            "The robot stopped 6 times because it would otherwise have touched something (7 s in all).");
  EXPECT_EQ(text::counted("safety", 1), "safety.one");
  EXPECT_EQ(text::duration("en", 200.0), "3 min 20 s");
  EXPECT_EQ(text::duration("en", 3900.0), "1 h 05 min");
  EXPECT_EQ(text::clock(3725.0), "1:02:05");
  EXPECT_EQ(text::duration("en", 0.3), "less than 1 s");
  EXPECT_EQ(text::duration("en", 0.0), "0 s");
  EXPECT_EQ(text::number("en", -0.01, 1), "0.0");
  // A key no table has shows itself instead of vanishing; every status has a reason.
  EXPECT_EQ(text::phrase("en", "no.such.key"), "no.such.key");
  for (int code = -700; code < 0; ++code) {
    const std::string key = "reason." + std::to_string(code);
    const std::string name = to_string(static_cast<Status>(code));
    if (name.find("unknown") != std::string::npos) continue;
    EXPECT_NE(text::phrase("en", key.c_str()), key) << name << " has no plain reason";
  }
}
