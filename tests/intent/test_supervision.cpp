// The therapist's gestures on the head touch sensors, and the bumper latch.
#include <gtest/gtest.h>

#include "harness.hpp"

using namespace walkmate;
using namespace walkmate::intent;
using walkmate::intent::test::Harness;

namespace {
// Holds the given head sensors for `seconds` while the person pushes forward.
void touch_for(Harness& h, bool front, bool middle, bool rear, double seconds) {
  h.touch.head_front = front;
  h.touch.head_middle = middle;
  h.touch.head_rear = rear;
  h.hold({15.0, 0.0}, seconds);
  h.touch.head_front = h.touch.head_middle = h.touch.head_rear = false;
}
void brush(Harness& h) {  // a hand sweeping front to back over the head
  touch_for(h, true, false, false, 0.1);
  touch_for(h, true, true, false, 0.06);
  touch_for(h, false, true, false, 0.1);
  touch_for(h, false, true, true, 0.06);
  touch_for(h, false, false, true, 0.1);
}
void triple_tap(Harness& h) {
  for (int i = 0; i < 3; ++i) {
    touch_for(h, false, true, false, 0.1);
    h.hold({15.0, 0.0}, 0.2);
  }
}
}  // namespace

TEST(Supervision, StartsLockedUntilTheTherapistEnables) {
  Harness h({}, {}, 1, /*unlock=*/false);
  IntentOutput o = h.hold({15.0, 0.0}, 1.0).back();
  EXPECT_TRUE(o.locked);
  EXPECT_EQ(o.status, Status::locked);
  EXPECT_TRUE(o.u_h.is_zero());
  EXPECT_TRUE(o.pushing);  // the push is still estimated and reported
  touch_for(h, true, false, true, 1.2);  // front + rear held together >= 1 s
  EXPECT_TRUE(h.saw(IntentEventType::unlocked));
  o = h.hold({15.0, 0.0}, 0.5).back();
  EXPECT_FALSE(o.locked);
  EXPECT_GT(o.u_h.vx, 0.1);
}

TEST(Supervision, HoldTogglesOnceAndBrushOrShortTouchDoesNothing) {
  Harness h;
  touch_for(h, true, false, true, 3.0);  // a long hold toggles once, not every second
  IntentOutput o = h.hold({15.0, 0.0}, 0.2).back();
  EXPECT_TRUE(o.locked);
  touch_for(h, true, false, true, 1.2);
  EXPECT_FALSE(h.hold({15.0, 0.0}, 0.2).back().locked);
  h.events.clear();
  brush(h);
  brush(h);
  touch_for(h, true, false, true, 0.5);   // together, but too short
  touch_for(h, true, false, false, 2.0);  // one sensor, long
  touch_for(h, false, true, false, 2.0);  // middle, long
  o = h.hold({15.0, 0.0}, 0.2).back();
  EXPECT_FALSE(o.locked);
  EXPECT_FALSE(h.saw(IntentEventType::locked));
  EXPECT_GT(o.u_h.vx, 0.1);
}

// The estimator reports the bumper and the reset gesture; the latch itself is the safety
// layer's (tests/controller/test_one_guard_per_hazard.cpp).
TEST(Supervision, BumperPressIsReportedAndTheResetGestureAsked) {
  Harness h;
  h.hold({15.0, 0.0}, 1.0);
  h.touch.bumpers[1] = true;  // front-right bumper
  IntentOutput o = h.hold({15.0, 0.0}, 0.1).back();
  EXPECT_TRUE(o.bumper_pressed);
  ASSERT_TRUE(h.saw(IntentEventType::bumper_pressed));
  EXPECT_NE(o.status, Status::bumper_latched);  // not the estimator's decision
  triple_tap(h);  // while still pressed: no reset asked
  EXPECT_FALSE(h.saw(IntentEventType::latch_reset_asked));
  h.touch.bumpers[1] = false;
  o = h.hold({15.0, 0.0}, 1.0).back();
  EXPECT_FALSE(o.bumper_pressed);
  touch_for(h, true, false, true, 1.2);  // the lock gesture is not the reset gesture
  EXPECT_FALSE(h.saw(IntentEventType::latch_reset_asked));
  EXPECT_TRUE(h.last.locked);
  h.hold({15.0, 0.0}, 0.2);  // release between gestures
  touch_for(h, true, false, true, 1.2);  // (unlock again)
  EXPECT_FALSE(h.last.locked);
  brush(h);
  brush(h);
  brush(h);
  EXPECT_FALSE(h.saw(IntentEventType::latch_reset_asked));
  triple_tap(h);
  EXPECT_TRUE(h.saw(IntentEventType::latch_reset_asked));
  o = h.hold({15.0, 0.0}, 0.5).back();
  EXPECT_FALSE(o.latch_reset_asked);  // one cycle's report
  EXPECT_FALSE(o.locked);
  EXPECT_GT(o.u_h.vx, 0.1);
}

TEST(Supervision, ConsoleCallsMatchTheGestures) {
  Harness h;
  h.est.set_locked(true);
  EXPECT_TRUE(h.hold({15.0, 0.0}, 0.1).back().locked);
  h.est.set_locked(false);
  EXPECT_FALSE(h.hold({15.0, 0.0}, 0.1).back().locked);
}

TEST(Supervision, EventRingKeepsTheNewestWithoutAllocating) {
  EventRing<4> r;
  for (int i = 0; i < 6; ++i) r.push({static_cast<double>(i), IntentEventType::push_started, 0.0});
  EXPECT_EQ(r.size(), 4u);
  EXPECT_EQ(r.dropped(), 2u);
  IntentEvent e;
  ASSERT_TRUE(r.pop(e));
  EXPECT_EQ(e.time, 2.0);
  while (r.pop(e)) {
  }
  EXPECT_EQ(e.time, 5.0);
  EXPECT_TRUE(r.empty());
}
