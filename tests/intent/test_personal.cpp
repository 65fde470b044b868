// Personalisation: people pushing 4x softer or harder end up walking at similar speeds; the
// learned state survives a session and a corrupt file is reported and ignored.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "harness.hpp"
#include "walkmate/core/error.hpp"

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

namespace {
// Walks bouts of 8 s pushing with 2 s rests; the mean forward speed over the last bout.
double walk(Harness& h, double force, int bouts) {
  double mean = 0.0;
  for (int b = 0; b < bouts; ++b) {
    const auto outs = h.hold({force, 0.0}, 8.0);
    double s = 0.0;
    int n = 0;
    for (std::size_t k = 100; k < outs.size(); ++k) {
      s += outs[k].u_h.vx;
      ++n;
    }
    mean = s / n;
    h.idle(2.0);
  }
  return mean;
}

std::string temp_path(const char* name) {
  return std::string(::testing::TempDir()) + "walkmate_" + std::to_string(::getpid()) + "_" + name;
}
}  // namespace

TEST(Personalisation, ForceScalesFrom05To2WalkWithin25Percent) {
  double fixed[3], adapted[3];
  const double scales[3] = {0.5, 1.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    PatientProfile p;
    p.adapt = false;
    Harness a(p, {}, 7);
    fixed[i] = walk(a, 15.0 * scales[i], 1);
    Harness b({}, {}, 7);
    adapted[i] = walk(b, 15.0 * scales[i], 9);
    std::printf("force_scale %.1f: fixed gain %.3f m/s, personalised %.3f m/s (K %.2f N, gain x%.2f)\n", scales[i],
                fixed[i], adapted[i], b.last.threshold, b.est.personal_state().gain_scale);
  }
  const double lo = std::min({adapted[0], adapted[1], adapted[2]});
  const double hi = std::max({adapted[0], adapted[1], adapted[2]});
  EXPECT_LE(hi / lo, 1.25);
  EXPECT_GT(lo, 0.15);
  // Without personalisation the soft pusher crawls and the hard one hits the speed limit.
  EXPECT_GT(std::max({fixed[0], fixed[1], fixed[2]}) / std::min({fixed[0], fixed[1], fixed[2]}), 2.0);
}

TEST(Personalisation, AdaptationStaysWithinSafeBounds) {
  Harness h({}, {}, 9);
  walk(h, 120.0, 6);  // absurdly hard
  PersonalState s = h.est.personal_state();
  EXPECT_GE(s.gain_scale, h.config.adaptation.gain_min);
  EXPECT_LE(s.threshold, h.config.adaptation.threshold_max);
  Harness soft({}, {}, 9);
  walk(soft, 3.0, 6);  // barely above the initial threshold
  s = soft.est.personal_state();
  EXPECT_LE(s.gain_scale, soft.config.adaptation.gain_max);
  EXPECT_GE(s.threshold, soft.config.adaptation.threshold_min);
}

TEST(PersonalState, RoundTripAcrossSessions) {
  const std::string path = temp_path("state_rt.yaml");
  Harness h({}, {}, 4);
  walk(h, 30.0, 5);
  const PersonalState learned = h.est.personal_state();
  h.est.save_personal_state_file(path, "patient-07");
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());  // the temporary file was renamed away

  const PersonalStateLoad r = load_personal_state(path);
  ASSERT_TRUE(r.state) << r.error;
  EXPECT_EQ(r.state->person, "patient-07");
  EXPECT_DOUBLE_EQ(r.state->gain_scale, learned.gain_scale);
  EXPECT_DOUBLE_EQ(r.state->threshold, learned.threshold);
  EXPECT_DOUBLE_EQ(r.state->push_level, learned.push_level);
  EXPECT_DOUBLE_EQ(r.state->noise_floor, learned.noise_floor);
  EXPECT_EQ(r.state->sessions, 1);

  // Next session: the learned gain applies from the first push.
  Harness next({}, {}, 5);
  EXPECT_EQ(next.est.load_personal_state_file(path), "");
  EXPECT_DOUBLE_EQ(next.est.personal_state().gain_scale, learned.gain_scale);
  const double v = next.hold({30.0, 0.0}, 3.0).back().u_h.vx;
  Harness fresh({}, {}, 5);
  const double v_fresh = fresh.hold({30.0, 0.0}, 3.0).back().u_h.vx;
  EXPECT_LT(v, v_fresh * 0.8);  // the hard pusher is not launched at the speed limit again
  std::remove(path.c_str());
}

TEST(PersonalState, CorruptFilesAreReportedAndIgnored) {
  const std::string path = temp_path("state_bad.yaml");
  Harness h({}, {}, 4);
  h.est.save_personal_state_file(path, "p1");
  std::string good;
  {
    std::ifstream in(path);
    good.assign(std::istreambuf_iterator<char>(in), {});
  }
  const PersonalState before = h.est.personal_state();
  const auto write = [&](const std::string& text) {
    std::ofstream out(path, std::ios::trunc);
    out << text;
  };
  const std::string cases[] = {
      "",                                            // empty
      good.substr(0, good.size() / 2),               // truncated
      [&] {                                          // a digit flipped: parses, checksum fails
        std::string s = good;
        const auto at = s.find("gain_scale: ") + 12;
        s[at] = s[at] == '9' ? '8' : '9';
        return s;
      }(),
      "\x01\x02garbage: [unclosed\n",                // not YAML
      "version: 1\nperson: x\nchecksum: 0000000000000000\n",
  };
  for (const std::string& c : cases) {
    write(c);
    const PersonalStateLoad r = load_personal_state(path);
    EXPECT_FALSE(r.state.has_value());
    EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
    const std::string msg = h.est.load_personal_state_file(path);
    EXPECT_NE(msg.find("ignored"), std::string::npos) << msg;
    EXPECT_DOUBLE_EQ(h.est.personal_state().gain_scale, before.gain_scale);
  }
  EXPECT_NE(h.est.load_personal_state_file("/nonexistent/dir/state.yaml").find("cannot open"), std::string::npos);
  // A valid file with values outside the safe bounds is refused too.
  PersonalState wild = before;
  wild.person = "p1";
  wild.gain_scale = 15.0;
  save_personal_state(path, wild);
  EXPECT_NE(h.est.load_personal_state_file(path).find("gain_scale"), std::string::npos);
  EXPECT_DOUBLE_EQ(h.est.personal_state().gain_scale, before.gain_scale);
  std::remove(path.c_str());
}

TEST(PersonalState, SaveFailureNamesTheFile) {
  PersonalState s;
  s.person = "p";
  EXPECT_THROW(save_personal_state("/nonexistent/dir/state.yaml", s), InputError);
  s.person = "bad name/../";
  EXPECT_THROW(save_personal_state(temp_path("x.yaml"), s), InputError);
}
