// tools/bench/cpu_clock_alarm.h: the limit counts the calling thread's CPU time, not the
// wall clock (what `nudge-bench ompl --clock cpu` relies on for tables on a loaded machine).

#include "tools/bench/cpu_clock_alarm.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace nudge::bench {
namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

TEST(CpuClockAlarm, SleepingUsesNoneOfTheLimit) {
  const CpuClockAlarm alarm(0.05);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // four times the limit, on the wall clock
  EXPECT_FALSE(alarm.Raised());
}

TEST(CpuClockAlarm, RaisedOnceTheThreadHasWorkedTheLimit) {
  const double start = ThreadCpuSeconds();
  const CpuClockAlarm alarm(0.05);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  volatile double sink = 0.0;
  while (!alarm.Raised() && std::chrono::steady_clock::now() < give_up)
    for (int i = 0; i < 1000; ++i) sink = sink + 1.0;
  ASSERT_TRUE(alarm.Raised()) << "not raised after 60 s of wall clock";
  EXPECT_GE(ThreadCpuSeconds() - start, 0.05);
  EXPECT_TRUE(alarm.Flag().load());
}

}  // namespace
}  // namespace nudge::bench
