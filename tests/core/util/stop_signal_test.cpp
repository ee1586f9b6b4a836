// StopSignal (core/space/stop_condition.h): the deadline and the flags it is stopped by, with
// deadlines far in the past or the future (no clock is waited on).

#include "core/space/stop_condition.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

namespace nudge {
namespace {

using Clock = StopSignal::Clock;
using std::chrono::hours;

TEST(StopSignal, ByDefaultNeverStops) {
  const StopSignal none;
  EXPECT_FALSE(none.Stopped());
  EXPECT_FALSE(none.Reached().has_value());
  EXPECT_FALSE(none.Deadline().has_value());
  EXPECT_NO_THROW(none.ThrowIfStopped());
  EXPECT_FALSE(StopSignal::After(0.0).Deadline().has_value()) << "0: no limit";
}

TEST(StopSignal, TheDeadlineGivesTimeoutAndTheFlagsInterrupted) {
  std::atomic<bool> interrupt{false};
  const StopSignal past(&interrupt, Clock::now() - hours(1));
  EXPECT_EQ(past.Reached(), PlanStatus::kTimeout);
  try {
    past.ThrowIfStopped();
    ADD_FAILURE() << "no StopRequested";
  } catch (const StopRequested& e) {
    EXPECT_EQ(e.Status(), PlanStatus::kTimeout);
  }
  interrupt.store(true);
  EXPECT_EQ(past.Reached(), PlanStatus::kInterrupted) << "the interrupt says more than the clock";

  std::atomic<bool> cancel{false};
  const StopSignal future = StopSignal(nullptr, Clock::now() + hours(1)).WithCancel(&cancel);
  EXPECT_FALSE(future.Stopped());
  cancel.store(true);
  EXPECT_EQ(future.Reached(), PlanStatus::kInterrupted);
}

TEST(StopSignal, WithinTakesTheEarlierDeadline) {
  const auto late = Clock::now() + hours(2);
  const StopSignal run(nullptr, late);
  const auto within = run.Within(60.0).Deadline();
  ASSERT_TRUE(within.has_value());
  EXPECT_LT(*within, late);
  EXPECT_EQ(run.Within(1e9).Deadline(), late) << "a trial's limit never extends the run's";
  EXPECT_EQ(run.Within(0.0).Deadline(), late) << "0: no limit of its own";
  EXPECT_TRUE(StopSignal().Within(60.0).Deadline().has_value());
}

TEST(StopSignal, AStopConditionStopsAtItsSignalOrItsCounts) {
  const StopCondition counts(StopSignal(nullptr, Clock::now() + hours(1)), 10, 5);
  EXPECT_FALSE(counts.Check(9, 4).has_value());
  EXPECT_EQ(counts.Check(10, 0), PlanStatus::kTimeout);
  EXPECT_EQ(counts.Check(0, 5), PlanStatus::kNodeLimit);
  const StopCondition past(StopSignal(nullptr, Clock::now() - hours(1)), std::nullopt);
  EXPECT_EQ(past.Check(0, 0), PlanStatus::kTimeout);
  EXPECT_EQ(past.Deadline(), past.Signal().Deadline());
}

}  // namespace
}  // namespace nudge
