// Tests of tools/bench/run_statistics.h against hand-computed values.

#include "tools/bench/run_statistics.h"

#include <gtest/gtest.h>

namespace nudge::bench {
namespace {

std::vector<RunTime> Times(const std::vector<double>& solved, int censored, double limit) {
  std::vector<RunTime> out;
  for (const double t : solved) out.push_back({t, true});
  for (int i = 0; i < censored; ++i) out.push_back({limit, false});
  return out;
}

TEST(BenchRunStatistics, SummaryOfSolvedRuns) {
  // 1, 2, 3, 4: mean 2.5, median 2.5, sample variance ((1.5^2 + 0.5^2) * 2) / 3 = 5/3.
  const RunStats s = Summarise(Times({4, 1, 3, 2}, 0, 10));
  EXPECT_EQ(s.runs, 4u);
  EXPECT_EQ(s.solved, 4u);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0);
  EXPECT_DOUBLE_EQ(s.mean_s, 2.5);
  EXPECT_DOUBLE_EQ(s.median_s, 2.5);
  EXPECT_DOUBLE_EQ(s.stddev_s, std::sqrt(5.0 / 3.0));
  EXPECT_FALSE(s.mean_is_lower_bound);
  EXPECT_FALSE(s.median_is_lower_bound);
}

TEST(BenchRunStatistics, OddCountMedianAndSingleRun) {
  EXPECT_DOUBLE_EQ(Summarise(Times({5, 1, 3}, 0, 10)).median_s, 3.0);
  const RunStats one = Summarise(Times({7}, 0, 10));
  EXPECT_DOUBLE_EQ(one.median_s, 7.0);
  EXPECT_DOUBLE_EQ(one.stddev_s, 0.0);
  const RunStats none = Summarise({});
  EXPECT_EQ(none.runs, 0u);
  EXPECT_DOUBLE_EQ(none.median_s, 0.0);
}

TEST(BenchRunStatistics, MedianIsLowerBoundExactlyWhenHalfTheRunsAreCensored) {
  // n = 10: the median uses sorted indices 4 and 5; censored runs take the last indices,
  // so index 5 is censored from 5 timeouts on.
  const RunStats four = Summarise(Times({1, 2, 3, 4, 5, 6}, 4, 10));
  EXPECT_TRUE(four.mean_is_lower_bound);
  EXPECT_FALSE(four.median_is_lower_bound);
  EXPECT_DOUBLE_EQ(four.median_s, 5.5);
  const RunStats five = Summarise(Times({1, 2, 3, 4, 5}, 5, 10));
  EXPECT_TRUE(five.median_is_lower_bound);
  EXPECT_DOUBLE_EQ(five.median_s, 7.5);
  EXPECT_DOUBLE_EQ(five.success_rate, 0.5);
  // n = 9: the median is index 4, censored from 5 timeouts on.
  EXPECT_FALSE(Summarise(Times({1, 2, 3, 4, 5}, 4, 10)).median_is_lower_bound);
  EXPECT_TRUE(Summarise(Times({1, 2, 3, 4}, 5, 10)).median_is_lower_bound);
  EXPECT_TRUE(Summarise(Times({}, 3, 10)).median_is_lower_bound);
}

TEST(BenchRunStatistics, RatioKindsAndText) {
  const RunStats slow_exact = Summarise(Times({8, 8, 8}, 0, 10));
  const RunStats fast_exact = Summarise(Times({0.5, 0.5, 0.5}, 0, 10));
  const RunStats censored = Summarise(Times({}, 3, 10));

  const Ratio exact = MedianRatio(slow_exact, fast_exact);
  EXPECT_DOUBLE_EQ(exact.value, 16.0);
  EXPECT_EQ(exact.kind, RatioKind::kExact);
  EXPECT_EQ(RatioText(exact), "16.0");
  EXPECT_TRUE(MeetsAtLeast(exact, 10.0));
  EXPECT_FALSE(MeetsAtMost(exact, 8.0));

  // The baseline never solved: its median is the limit, the ratio a lower bound 10 / 0.5.
  const Ratio lower = MedianRatio(censored, fast_exact);
  EXPECT_EQ(lower.kind, RatioKind::kLowerBound);
  EXPECT_DOUBLE_EQ(lower.value, 20.0);
  EXPECT_EQ(RatioText(lower), ">= 20.0");
  EXPECT_TRUE(MeetsAtLeast(lower, 10.0));
  EXPECT_FALSE(MeetsAtMost(lower, 100.0));

  const Ratio upper = MedianRatio(fast_exact, censored);
  EXPECT_EQ(upper.kind, RatioKind::kUpperBound);
  EXPECT_EQ(RatioText(upper, 2), "<= 0.05");
  EXPECT_FALSE(MeetsAtLeast(upper, 0.01));
  EXPECT_TRUE(MeetsAtMost(upper, 8.0));

  const Ratio unknown = MedianRatio(censored, censored);
  EXPECT_EQ(unknown.kind, RatioKind::kUnknown);
  EXPECT_EQ(RatioText(unknown), "n/a");
  EXPECT_FALSE(MeetsAtLeast(unknown, 0.0));
  EXPECT_FALSE(MeetsAtMost(unknown, 1e9));
  EXPECT_EQ(ToString(RatioKind::kLowerBound), "lower_bound");
  EXPECT_EQ(Verdict(lower, true), "PASS");
  EXPECT_EQ(Verdict(upper, false), "FAIL");
  EXPECT_EQ(Verdict(unknown, false), "FAIL (undecided: both medians at the time limit)");
}

}  // namespace
}  // namespace nudge::bench
