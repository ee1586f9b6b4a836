// Statistics and summaries of a study (core/study/study_aggregate.h, core/study/study_tables.h),
// against hand-computed values.

#include <cmath>

#include <gtest/gtest.h>

#include "core/study/study_aggregate.h"
#include "core/study/study_tables.h"

namespace nudge {
namespace {

TEST(StudyAggregate, DescribeByHand) {
  const SampleStats s = DescribeSamples({4, 1, 3, 2});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(5.0 / 3.0));  // sum of squares 5, n - 1 = 3
  EXPECT_DOUBLE_EQ(s.q25, 1.75);                      // numpy.percentile([1,2,3,4], 25)
  EXPECT_DOUBLE_EQ(s.q75, 3.25);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  const SampleStats one = DescribeSamples({7});
  EXPECT_DOUBLE_EQ(one.median, 7);
  EXPECT_DOUBLE_EQ(one.stddev, 0);
  EXPECT_EQ(DescribeSamples({}).n, 0u);
  EXPECT_DOUBLE_EQ(DescribeSamples({5, 1, 3}).median, 3);
}

StudyTrialRecord Trial(double play, const std::string& variant, int run, double time, bool solved, double used,
                  double upper) {
  StudyTrialRecord t;
  t.play = play;
  t.variant = variant;
  t.run = run;
  t.status = solved ? PlanStatus::kSolved : PlanStatus::kTimeout;
  t.time_s = time;
  t.total_s = time + 0.5;
  t.iterations = static_cast<std::uint64_t>(100 * time);
  StudyTrialPart p{"tab", play, used, solved, std::nullopt, std::nullopt, std::nullopt};
  if (solved) {
    p.pd_lower = upper - 0.1;
    p.pd_upper = upper;
  }
  t.parts = {p};
  return t;
}

StudySpec Spec() {
  StudySpec s;
  s.scene_name = "slot-tab";
  s.units = "mm";
  s.grid.plays = {3, 2};
  s.grid.variants = {"configured", "naive"};
  s.grid.runs = 3;
  s.parts = {{"tab", 3}};
  return s;
}

TEST(StudyAggregate, CellsByHand) {
  const StudySpec spec = Spec();
  const std::vector<StudyTrialRecord> trials = {
      Trial(3, "configured", 0, 1.0, true, 1.6, 1.5), Trial(3, "configured", 1, 2.0, true, 2.0, 1.5),
      Trial(3, "configured", 2, 6.0, false, 0, 0),    Trial(2, "naive", 0, 10.0, false, 0, 0),
      Trial(9, "naive", 0, 1.0, true, 1, 1),  // not in the grid: ignored
  };
  const StudySummary s = SummariseStudy(spec, trials);
  ASSERT_EQ(s.cells.size(), 4u);
  EXPECT_EQ(s.trials, 4u);
  EXPECT_EQ(s.expected_trials, 12u);
  const CellStats& c = s.Cell(0, 0, 2);
  EXPECT_EQ(c.trials, 3u);
  EXPECT_EQ(c.solved, 2u);
  EXPECT_DOUBLE_EQ(c.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.time_s.mean, 3.0);
  EXPECT_DOUBLE_EQ(c.time_s.median, 2.0);
  EXPECT_DOUBLE_EQ(c.time_s.stddev, std::sqrt((4.0 + 1.0 + 9.0) / 2.0));
  EXPECT_DOUBLE_EQ(c.time_solved_s.mean, 1.5);
  EXPECT_DOUBLE_EQ(c.max_used_displacement.mean, 1.8);
  EXPECT_DOUBLE_EQ(c.parts[0].pd_upper.mean, 1.5);
  EXPECT_DOUBLE_EQ(c.parts[0].pd_lower.mean, 1.4);
  EXPECT_EQ(s.Cell(0, 1, 2).trials, 0u);
  EXPECT_EQ(s.Cell(1, 1, 2).solved, 0u);

  const std::string table = TableMarkdown(spec, s);
  EXPECT_NE(table.find("| Model | Play (mm) | configured | naive |"), std::string::npos) << table;
  EXPECT_NE(table.find("| slot-tab | 3 | 2/3: 3.000 / 2.000 / 2.646 | - |"), std::string::npos) << table;
  EXPECT_NE(table.find("| slot-tab | 2 | - | 0/1: 10.000 / 10.000 / 0.000 |"), std::string::npos) << table;
  const std::string csv = SummaryCsv(spec, s);
  EXPECT_NE(csv.find("\nslot-tab,3,configured,3,3,2,0.666667,3,2,2.64575,1,6,1.5,4,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("tab_used_mean"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(spec, s));
  EXPECT_EQ(j["cells"].size(), 4u);
  EXPECT_EQ(j["cells"][0]["statuses"]["timeout"], 1);
  EXPECT_EQ(j["status"], "partial");  // 4 of 12 trials: an interrupted run or one shard

  std::vector<StudyTrialRecord> all;
  for (double play : spec.grid.plays)
    for (const std::string& variant : spec.grid.variants)
      for (int run = 0; run < spec.grid.runs; ++run) all.push_back(Trial(play, variant, run, 1.0, true, 1, 1));
  EXPECT_EQ(nlohmann::json::parse(SummaryJson(spec, SummariseStudy(spec, all)))["status"], "complete");
}

}  // namespace
}  // namespace nudge
