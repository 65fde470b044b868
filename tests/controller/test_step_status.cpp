// The step's status merge (step_status.hpp): faults outrank notices, each in its table order,
// whichever stages report in the same cycle.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "controller/step_status.hpp"

namespace walkmate {
namespace {

using Slot = Status StatusVotes::*;

// The table of step_status.hpp, highest first.
const std::vector<std::pair<Slot, Status>> kFaultOrder = {
    {&StatusVotes::safety, Status::input_stale_laser},    {&StatusVotes::source, Status::input_invalid_joints},
    {&StatusVotes::proxemics, Status::person_too_close},  {&StatusVotes::blend, Status::collision_predicted},
    {&StatusVotes::blind_lead, Status::blind_way_blocked}, {&StatusVotes::stop_zone, Status::way_blocked},
    {&StatusVotes::applied, Status::obstacle_too_close},
};
const std::vector<std::pair<Slot, Status>> kNoticeOrder = {
    {&StatusVotes::proxemics, Status::giving_way}, {&StatusVotes::blend, Status::limited},
    {&StatusVotes::source, Status::idle},          {&StatusVotes::safety, Status::limited},
    {&StatusVotes::corridor, Status::no_corridor}, {&StatusVotes::route, Status::finished},
};

TEST(StepStatus, NothingToReportIsOk) { EXPECT_EQ(merge_status(StatusVotes{}), Status::ok); }

TEST(StepStatus, EachFaultOutranksEveryFaultBelowItInTheTable) {
  for (std::size_t hi = 0; hi < kFaultOrder.size(); ++hi) {
    for (std::size_t lo = hi + 1; lo < kFaultOrder.size(); ++lo) {
      StatusVotes v;
      v.*kFaultOrder[lo].first = kFaultOrder[lo].second;
      EXPECT_EQ(merge_status(v), kFaultOrder[lo].second);
      v.*kFaultOrder[hi].first = kFaultOrder[hi].second;
      EXPECT_EQ(merge_status(v), kFaultOrder[hi].second) << "fault rows " << hi << " over " << lo;
    }
  }
}

TEST(StepStatus, EachNoticeOutranksEveryNoticeBelowItInTheTable) {
  for (std::size_t hi = 0; hi < kNoticeOrder.size(); ++hi) {
    for (std::size_t lo = hi + 1; lo < kNoticeOrder.size(); ++lo) {
      StatusVotes v;
      v.*kNoticeOrder[lo].first = kNoticeOrder[lo].second;
      v.*kNoticeOrder[hi].first = kNoticeOrder[hi].second;
      EXPECT_EQ(merge_status(v), kNoticeOrder[hi].second) << "notice rows " << hi << " over " << lo;
    }
  }
}

TEST(StepStatus, AnyFaultOutranksEveryNotice) {
  for (const auto& [fault_slot, fault] : kFaultOrder) {
    StatusVotes v;
    for (const auto& [slot, notice] : kNoticeOrder)
      if (slot != fault_slot) v.*slot = notice;
    v.*fault_slot = fault;
    EXPECT_EQ(merge_status(v), fault);
  }
}

TEST(StepStatus, TheRobotIsStoppedForAPersonTooCloseEvenWhenTheBlendAlsoFailed) {
  StatusVotes v;
  v.blend = Status::collision_predicted;
  v.proxemics = Status::person_too_close;
  EXPECT_EQ(merge_status(v), Status::person_too_close);
}

}  // namespace
}  // namespace walkmate
