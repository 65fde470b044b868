// The JSON (parsed back, every figure with its unit in the key), the SVG, and the atomic write:
// a failed write names the file and never leaves a partial target behind.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scratch_files.hpp"
#include "sequence.hpp"
#include "svg_words.hpp"
#include "walkmate/session/session_report.hpp"

using namespace walkmate;
using namespace walkmate::session;
using walkmate::session::test::Cycle;
using walkmate::session::test::Sequence;
using walkmate::session::test::still;
using walkmate::session::test::walking;
using walkmate::session::test::slurp;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const char* name) { return test::scratch("walkmate_session", name); }

// A short session with a push, a takeover and a stop.
void sample(SessionRecorder& rec, const OccupancyGrid* map = nullptr) {
  rec.configure(SessionConfig{}, map);
  Sequence seq(rec);
  seq.begin(still());
  seq.run(4.0, walking(0.3, 12.0));
  Cycle low = walking(0.1, 15.0);
  low.out.compliance = 0.25;
  low.out.obstacle_direction = Vec2{0.6, 0.8};  // ahead-left: 0.06 m/s of the push toward it
  low.out.clearance_m = 0.35;
  seq.run(5.0, low);
  seq.run(8.0, still(Status::obstacle_too_close));
  seq.run(10.0, walking(0.3, 12.0));
}

}  // namespace

TEST(SessionJson, RoundTripGivesBackEveryFigure) {
  SessionRecorder rec;
  sample(rec);
  const SessionSummary s = rec.summary();
  const fs::path dir = scratch("json");
  const fs::path file = dir / "walk.session.json";
  rec.write_json(file.string());
  const nlohmann::json j = nlohmann::json::parse(slurp(file));
  EXPECT_EQ(j.at("format"), "walkmate.session");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_DOUBLE_EQ(j.at("session_time_s").get<double>(), s.session_time_s);
  EXPECT_DOUBLE_EQ(j.at("walking_time_s").get<double>(), s.walking_time_s);
  EXPECT_DOUBLE_EQ(j.at("distance_m").get<double>(), s.distance_m);
  EXPECT_DOUBLE_EQ(j.at("mean_walking_speed_mps").get<double>(), s.mean_walking_speed_mps);
  EXPECT_DOUBLE_EQ(j.at("max_speed_mps").get<double>(), s.max_speed_mps);
  EXPECT_EQ(j.at("stops").at("count").get<int>(), s.stops);
  EXPECT_EQ(j.at("stops").at("count").get<int>(), 1);
  EXPECT_DOUBLE_EQ(j.at("stops").at("total_s").get<double>(), s.stopped_time_s);
  EXPECT_DOUBLE_EQ(j.at("stops").at("episodes").at(0).at("x_m").get<double>(), s.stop_episodes.at(0).position.x);
  EXPECT_EQ(j.at("pushes").at("count").get<int>(), s.pushes);
  EXPECT_DOUBLE_EQ(j.at("pushes").at("mean_force_n").get<double>(), s.mean_push_force_n);
  EXPECT_DOUBLE_EQ(j.at("pushes").at("force_std_n").get<double>(), s.push_force_std_n);
  EXPECT_DOUBLE_EQ(j.at("pushes").at("max_force_n").get<double>(), 15.0);
  const auto& tk = j.at("takeovers");
  EXPECT_EQ(tk.at("count").get<int>(), s.takeovers);
  EXPECT_EQ(tk.at("count").get<int>(), 1);  // low R_c runs straight into the safety stop
  EXPECT_EQ(tk.at("episodes").at(0).at("reason"), "low_compliance");
  EXPECT_DOUBLE_EQ(tk.at("episodes").at(0).at("duration_s").get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(tk.at("episodes").at(0).at("x_m").get<double>(), s.takeover_episodes.at(0).position.x);
  EXPECT_DOUBLE_EQ(j.at("statuses").at("obstacle_too_close").at("time_s").get<double>(), 3.0);
  EXPECT_EQ(j.at("safety_stops").at("obstacle_too_close").at("count").get<int>(), 1);
  EXPECT_DOUBLE_EQ(j.at("min_clearance").at("clearance_m").get<double>(), 0.35);
  EXPECT_DOUBLE_EQ(j.at("thermal").at("max_knee_temperature_c").get<double>(), 35.0);
  const auto& pts = j.at("path").at("points");
  ASSERT_EQ(pts.size(), s.path.size());
  EXPECT_DOUBLE_EQ(pts.back().at(1).get<double>(), s.path.back().position.x);
  EXPECT_EQ(j.at("path").at("columns").at(3), "compliance");
  EXPECT_EQ(j.at("path").at("columns").at(4), "robot_steering");
  // Who and when: the date of the first cycle (none was given), the mode's default.
  const std::string date = j.at("date").get<std::string>();
  ASSERT_EQ(date.size(), 20u) << date;
  EXPECT_EQ(date[10], 'T');
  EXPECT_EQ(date[19], 'Z');
  EXPECT_EQ(j.at("mode"), "assisted");
  EXPECT_EQ(j.at("language"), "en");
  // What it steered round: ahead-left of the robot, 0.35 m beyond the footprint's edge facing it
  // (Pepper's shell reaches about 0.25 m that way).
  const auto& obstacle = tk.at("episodes").at(0).at("obstacle");
  const double x0 = s.takeover_episodes.at(0).position.x;
  EXPECT_NEAR(obstacle.at("x_m").get<double>(), x0 + 0.6 * 0.6, 0.05);
  EXPECT_NEAR(obstacle.at("y_m").get<double>(), 0.8 * 0.6, 0.05);
  EXPECT_DOUBLE_EQ(obstacle.at("clearance_m").get<double>(), 0.35);
  // The safety stop: when, how long, where.
  const auto& stop = j.at("robot_stops").at(0);
  EXPECT_EQ(stop.at("status"), "obstacle_too_close");
  EXPECT_EQ(stop.at("kind"), "safety");
  EXPECT_DOUBLE_EQ(stop.at("start_s").get<double>(), 5.0);
  EXPECT_NEAR(stop.at("duration_s").get<double>(), 3.0, 1e-9);
  EXPECT_EQ(j.at("min_clearance").at("source"), "robot_estimate");
  EXPECT_TRUE(j.at("truth").is_null());  // no simulator: only the robot's estimate
  EXPECT_GT(j.at("steering").at("time_s").get<double>(), 3.9);
  EXPECT_NEAR(j.at("steering").at("strongest_robot_share").get<double>(), 0.75, 1e-9);
  // Every figure at the top level names its unit.
  for (const auto& [key, value] : j.items()) {
    if (value.is_number_float()) {
      EXPECT_TRUE(key.size() > 2 && (key.rfind("_s") == key.size() - 2 || key.rfind("_m") == key.size() - 2 ||
                                     key.rfind("_mps") == key.size() - 4))
          << key;
    }
  }
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(SessionJson, EmptySessionIsValidJsonWithNulls) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  const nlohmann::json j = nlohmann::json::parse(session_json_text(rec.summary(), rec.config()));
  EXPECT_EQ(j.at("distance_m").get<double>(), 0.0);
  EXPECT_TRUE(j.at("min_clearance").is_null());
  EXPECT_TRUE(j.at("thermal").at("max_knee_temperature_c").is_null());
  EXPECT_TRUE(j.at("path").at("points").empty());
}

TEST(SessionAtomicWrite, FailedWriteNamesTheFileAndKeepsTheOldOne) {
  SessionRecorder rec;
  sample(rec);
  const fs::path dir = scratch("atomic");
  const fs::path file = dir / "walk.session.json";
  { std::ofstream(file) << "previous complete file\n"; }
  // The temporary file cannot be created (a folder is in its place): works even as root.
  fs::create_directory(file.string() + ".tmp");
  try {
    rec.write_json(file.string());
    FAIL() << "the write should have failed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string() + ".tmp");
    EXPECT_NE(std::string(e.what()).find("walk.session.json"), std::string::npos);
  }
  EXPECT_EQ(slurp(file), "previous complete file\n");
  fs::remove(file.string() + ".tmp");
  rec.write_json(file.string());
  EXPECT_TRUE(nlohmann::json::accept(slurp(file)));
}

TEST(SessionAtomicWrite, MissingFolderFailsCleanly) {
  SessionRecorder rec;
  sample(rec);
  const fs::path file = scratch("missing") / "no_such_folder" / "walk.session.svg";
  EXPECT_THROW(rec.write_svg(file.string()), InputError);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

TEST(SessionAtomicWrite, ReadOnlyFolderFailsCleanly) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  SessionRecorder rec;
  sample(rec);
  const fs::path dir = scratch("readonly");
  ::chmod(dir.c_str(), 0555);
  const fs::path file = dir / "walk.session.json";
  try {
    rec.write_json(file.string());
    ADD_FAILURE() << "the write should have failed";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("walk.session.json"), std::string::npos);
  }
  EXPECT_TRUE(fs::is_empty(dir));
  ::chmod(dir.c_str(), 0755);
}

TEST(SessionSvg, DrawsMapPathTakeoversStopsAndHeadlines) {
  // A 10 m x 4 m room with walls around it.
  OccupancyGrid map(200, 80, 0.05, Pose2{-2.0, -2.0, 0.0}, Cell::free);
  for (int c = 0; c < 200; ++c) map.set(c, 0, Cell::occupied), map.set(c, 79, Cell::occupied);
  for (int r = 0; r < 80; ++r) map.set(0, r, Cell::occupied), map.set(199, r, Cell::occupied);
  SessionRecorder rec;
  sample(rec, &map);
  const fs::path file = scratch("svg") / "walk.session.svg";
  rec.write_svg(file.string(), "Corridor walk <test>");
  const std::string svg = slurp(file);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("Corridor walk &lt;test&gt;"), std::string::npos);
  EXPECT_NE(svg.find("fill='#7a7a7a' points="), std::string::npos);  // walls drawn
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  const std::string words = walkmate::session::test::svg_words(svg);
  EXPECT_NE(words.find("1: at 0:04 the robot helped steer for 4 s, at most 75 % of the steering"), std::string::npos)
      << words;
  EXPECT_EQ(words.find("2: at"), std::string::npos);
  EXPECT_NE(words.find("stood still for 3 s at 0:05"), std::string::npos) << words;
  EXPECT_NE(words.find("Walked 1.9 m in 7 s (the session lasted 10 s)"), std::string::npos) << words;
  EXPECT_NE(words.find("The robot helped steer once, for 4 s"), std::string::npos) << words;
  EXPECT_NE(words.find("The robot stopped once because something was too close in its way (3 s)."), std::string::npos)
      << words;
  EXPECT_NE(words.find("at 0:05 the robot stopped for 3 s because something was too close in its way"),
            std::string::npos)
      << words;
  EXPECT_EQ(words.find("R_c"), std::string::npos) << words;
  EXPECT_EQ(words.find("obstacle_too_close"), std::string::npos) << words;
  // The robot steering at 75 % (the person's share 0.25, tenths: 0.3) is drawn orange-red; the
  // rest of the walk, where it did not steer, green.
  EXPECT_NE(svg.find("stroke='#e66c20'"), std::string::npos);
  EXPECT_NE(svg.find("stroke='#00b420'"), std::string::npos);
}

TEST(SessionReport, IdsThatAreNotUtf8StillGiveValidFiles) {
  SessionRecorder rec;
  sample(rec);
  SessionInfo info;
  info.patient_id = "P\xff-1";  // a stray Latin-1 byte
  info.profile_id = "steady\x01";
  rec.set_info(info);
  const nlohmann::json j = nlohmann::json::parse(session_json_text(rec.summary(), rec.config()));
  EXPECT_EQ(j.at("patient_id"), "P\xef\xbf\xbd-1");
  const std::string svg = session_svg_text(rec.summary(), rec.config(), nullptr, "walk");
  EXPECT_NE(svg.find("Patient: P\xef\xbf\xbd-1"), std::string::npos);
  EXPECT_NE(svg.find("Profile: steady\xef\xbf\xbd"), std::string::npos);
  EXPECT_EQ(svg.find('\xff'), std::string::npos);
}
