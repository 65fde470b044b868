// record() runs in the 20 ms control cycle: it must never allocate, whatever happens (path
// thinning, episode buffers overflowing, every status, faults, the intent overload, reset()).
// Counted with a replaced global operator new in this test binary.
#include <gtest/gtest.h>

#include "support/sanitizer.hpp"

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

#include "sequence.hpp"
#include "walkmate/session/recording_controller.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

#if !WALKMATE_TEST_UNDER_SANITIZER  // the sanitizer owns the allocator (support/sanitizer.hpp)
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#endif

using namespace walkmate;
using namespace walkmate::session;

namespace {

// A controller that answers from a fixed pattern (the recorder only reads what it returns).
class PatternController final : public Controller {
 public:
  const char* name() const noexcept override { return "pattern"; }
  Status step(const StepInput& in, StepOutput& out) noexcept override {
    const long k = static_cast<long>(in.now / 0.02 + 0.5);
    out = StepOutput{};
    out.status = k % 700 < 50 ? Status::obstacle_too_close : (k % 900 < 30 ? Status::input_stale_laser : Status::ok);
    out.compliance = k % 300 < 40 ? 0.2 : 1.0;
    out.push_force_n = k % 200 < 120 ? 5.0 + static_cast<double>(k % 37) : 0.0;
    out.intent_confidence = out.push_force_n > 0.0 ? 0.8 : 0.0;
    out.intent = Twist2{0.3, 0.0, 0.0};
    out.obstacle_direction = k % 600 < 300 ? Vec2{1.0, 0.0} : Vec2{0.0, -1.0};
    out.command = k % 500 < 20 ? Twist2{} : out.intent;
    out.active_constraint = k % 2 ? ActiveConstraint::none : ActiveConstraint::acceleration;
    out.clearance_m =
        k % 1000 == 3 ? std::numeric_limits<double>::quiet_NaN() : 0.3 + 0.001 * static_cast<double>(k % 97);
    out.followed_person.tracking = k % 400 < 300;  // the follow-mode person, tracked and lost
    out.followed_person.position = Vec2{0.01 * static_cast<double>(k), 1.0};
    ++steps;
    return out.status;
  }
  long steps = 0;
};

}  // namespace

TEST(SessionRealtime, RecordNeverAllocates) {
  if (WALKMATE_TEST_UNDER_SANITIZER) GTEST_SKIP() << "allocation counting is off under a sanitizer";
  SessionConfig c;
  c.path_capacity = 64;    // small, so the path thins itself many times
  c.episode_capacity = 8;  // small, so episodes overflow
  c.obstacle_capacity = 16;  // small, so the obstacles seen thin themselves too
  c.footprint = {{0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}, {-0.2, -0.2}};
  SessionRecorder rec;
  rec.configure(c);
  SessionInfo info;
  info.patient_id = "a patient id longer than any short-string buffer";
  info.mode = ControlMode::follow;
  rec.set_info(info);
  PatternController inner;
  RecordingController wrapped(inner, rec);
  intent::IntentOutput io;
  StepInput in;
  StepOutput out;
  g_allocations = 0;
  g_counting = true;
  for (int round = 0; round < 2; ++round) {
    double x = 0.0;
    for (long k = 0; k < 30000; ++k) {                                   // 10 minutes at 50 Hz
      in.now = static_cast<double>(k) * 0.02 + (k > 20000 ? 5.0 : 0.0);  // one pause
      const double v = (k / 250) % 3 == 0 ? 0.0 : 0.3;
      x += v * 0.02;
      in.map_T_base = stamped(in.now, Pose2{x, 0.1 * std::sin(x), 0.0});
      in.base_velocity = k % 1000 == 5 ? Stamped<Twist2>{} : stamped(in.now, Twist2{v, 0.0, 0.0});
      JointSignals js;
      js[JointId::knee_pitch].temperature = 40.0 + 0.0003 * static_cast<double>(k);
      in.joints = stamped(in.now, js);
      if (k % 3 == 0) {
        wrapped.step(in, out);
      } else {
        out = StepOutput{};
        inner.step(in, out);
        io.thermal = k % 800 < 100 ? intent::ThermalState::warning : intent::ThermalState::normal;
        io.ask_less_load = k % 800 < 50;
        rec.record(in, out, &io);
      }
    }
    StepInput bad = in;
    bad.now = std::numeric_limits<double>::quiet_NaN();
    rec.record(bad, out);
    bad.now = in.now - 1.0;  // backwards: ignored
    rec.record(bad, out);
    rec.reset();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(inner.steps, 0);
  // The new buffers were exercised: full, thinned, kept.
  for (long k = 1; k < 3000; ++k) {
    in.now = 0.02 * static_cast<double>(k);
    in.map_T_base = stamped(in.now, Pose2{0.006 * static_cast<double>(k), 0.0, 0.0});
    wrapped.step(in, out);
  }
  const SessionSummary s = rec.summary();
  EXPECT_GT(s.obstacles_near.size(), 4u);
  EXPECT_LE(s.obstacles_near.size(), 16u);
  EXPECT_EQ(s.status_episodes.size(), 8u);
  EXPECT_GT(s.person_tracked_s, 0.0);
  // The counter itself works.
  g_counting = true;
  int* probe = new int(1);
  g_counting = false;
  delete probe;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(SessionRealtime, RecordingControllerForwardsAndRecords) {
  SessionRecorder rec;
  rec.configure(SessionConfig{});
  PatternController inner;
  RecordingController wrapped(inner, rec);
  EXPECT_STREQ(wrapped.name(), "pattern");
  StepInput in;
  StepOutput out;
  for (int k = 0; k <= 100; ++k) {
    in.now = 0.02 * k;
    in.map_T_base = stamped(in.now, Pose2{0.006 * k, 0.0, 0.0});
    in.base_velocity = stamped(in.now, Twist2{0.3, 0.0, 0.0});
    EXPECT_EQ(wrapped.step(in, out), out.status);
  }
  const SessionSummary s = rec.summary();
  EXPECT_EQ(s.cycles, 101u);
  EXPECT_EQ(inner.steps, 101);
  EXPECT_NEAR(s.distance_m, 0.6, 1e-9);
  EXPECT_EQ(s.takeovers, 1);  // the first 50 cycles are a safety stop
}

TEST(SessionRealtime, RecordBeforeConfigureDoesNothing) {
  SessionRecorder rec;
  StepInput in;
  StepOutput out;
  rec.record(in, out);
  EXPECT_FALSE(rec.configured());
  EXPECT_EQ(rec.summary().cycles, 0u);
}
