#include "core/util/demand.h"

#include <gtest/gtest.h>

#include <csignal>

#include <string>

namespace nudge {
namespace {

int CountedCheck(int& calls, int value) {
  ++calls;
  return value;
}

TEST(DemandDeathTest, PrintsFileLineConditionAndMessageThenAborts) {
  const int parts = 2;
  // The whole report: the message, this file and the line of the check, the condition.
  EXPECT_DEATH(NUDGE_DEMAND(parts == 3, "the scene has " + std::to_string(parts) + " parts"),
               "nudge: internal error: the scene has 2 parts\n"
               "  at .*demand_test\\.cpp:[0-9]+: `parts == 3` is false");
}

TEST(DemandDeathTest, AbortsRatherThanExits) {
  EXPECT_EXIT(NUDGE_DEMAND(false, "broken"), testing::KilledBySignal(SIGABRT), "broken");
}

TEST(DemandDeathTest, IsOnInReleaseBuilds) {
#ifndef NDEBUG
  GTEST_SKIP() << "this build defines no NDEBUG; the check below is for Release builds";
#endif
  EXPECT_DEATH(NUDGE_DEMAND(1 + 1 == 3, "arithmetic"), "arithmetic");
}

TEST(Demand, EvaluatesTheConditionOnceAndTheMessageOnlyOnFailure) {
  int condition_calls = 0;
  int message_calls = 0;
  const auto message = [&] {
    ++message_calls;
    return std::string("never built");
  };
  NUDGE_DEMAND(CountedCheck(condition_calls, 1) == 1, message());
  EXPECT_EQ(condition_calls, 1);
  EXPECT_EQ(message_calls, 0);
}

}  // namespace
}  // namespace nudge
