// trials.jsonl (core/study/study_journal.h) and its records (core/study/study_trial_record.h).

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/util/input_error.h"
#include "core/study/study_journal.h"
#include "tests/core/file_text.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

StudyTrialRecord Record(int run) {
  StudyTrialRecord t;
  t.play = 2.5;
  t.variant = "+alg2";
  t.run = run;
  t.seed = 18446744073709551557ull;  // above 2^63: must survive JSON as unsigned
  t.status = PlanStatus::kSolved;
  t.search_status = PlanStatus::kSolved;
  t.iterations = 10;
  t.time_s = 0.1 + run;
  t.path_length = 1.0 / 3.0;
  StudyTrialPart p;
  p.name = "tab";
  p.play = 2.5;
  p.used_displacement = 1.5000000000000002;
  p.pd_lower = 1.4;
  p.pd_upper = 1.5;
  p.pd_exact = false;
  t.parts = {p, StudyTrialPart{"other", 2.5, 0.0, false, std::nullopt, std::nullopt, std::nullopt}};
  return t;
}

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("nudge_study_journal_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(StudyJournal, RecordRoundTripsExactly) {
  const StudyTrialRecord r = Record(3);
  const StudyTrialRecord back = StudyTrialRecordFromJson(nlohmann::json::parse(TrialLine(r)));
  EXPECT_EQ(ToJson(back), ToJson(r));
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.parts[0].used_displacement, 1.5000000000000002);
  EXPECT_FALSE(back.parts[1].pd_upper.has_value());
  EXPECT_EQ(TrialLine(r).back(), '\n');
  EXPECT_EQ(TrialLine(r).find('\n'), TrialLine(r).size() - 1);
  // Timing is what reruns may change.
  StudyTrialRecord later = r;
  later.time_s = 9;
  later.total_s = 10;
  EXPECT_EQ(WithoutTiming(later), WithoutTiming(r));
  later.iterations = 11;
  EXPECT_NE(WithoutTiming(later), WithoutTiming(r));
  EXPECT_THROW(StudyTrialRecordFromJson(nlohmann::json::object()), std::invalid_argument);
}

TEST(StudyJournal, AppendsAndDropsAPartialLastLine) {
  const fs::path dir = Scratch("partial");
  const fs::path file = dir / "trials.jsonl";
  {
    TrialJournalWriter w(file);
    w.Append(Record(0));
    w.Append(Record(1));
  }
  const std::string two = test::ReadFileText(file);
  // A kill while writing the third line.
  {
    std::ofstream out(file, std::ios::app | std::ios::binary);
    const std::string third = TrialLine(Record(2));
    out << third.substr(0, third.size() / 2);
  }
  const JournalContents read = ReadTrialJournal(file, false);
  EXPECT_TRUE(read.dropped_partial_line);
  ASSERT_EQ(read.trials.size(), 2u);
  EXPECT_EQ(read.trials[1].run, 1);
  EXPECT_NE(test::ReadFileText(file), two);  // not repaired
  const JournalContents repaired = ReadTrialJournal(file, true);
  EXPECT_EQ(repaired.trials.size(), 2u);
  EXPECT_EQ(test::ReadFileText(file), two);  // cut back to the complete lines
  {
    TrialJournalWriter w(file);
    w.Append(Record(2));
  }
  const JournalContents after = ReadTrialJournal(file, true);
  EXPECT_FALSE(after.dropped_partial_line);
  ASSERT_EQ(after.trials.size(), 3u);
  EXPECT_EQ(after.trials[2].run, 2);
  EXPECT_TRUE(ReadTrialJournal(dir / "missing.jsonl", true).trials.empty());
}

TEST(StudyJournal, ACorruptCompleteLineIsAnErrorNamingIt) {
  const fs::path dir = Scratch("corrupt");
  const fs::path file = dir / "trials.jsonl";
  {
    std::ofstream out(file, std::ios::binary);
    out << TrialLine(Record(0)) << "{\"play\": 1}\n" << TrialLine(Record(1));
  }
  try {
    ReadTrialJournal(file, true);
    ADD_FAILURE() << "accepted a corrupt line";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("trials.jsonl"), std::string::npos);
  }
}

TEST(StudyJournal, AsyncJournalWritesEveryLineInOrder) {
  const fs::path dir = Scratch("async");
  const fs::path file = dir / "trials.jsonl";
  {
    AsyncTrialJournal j(file);
    for (int i = 0; i < 20; ++i) j.Push(Record(i));
    j.Close();
    EXPECT_EQ(ReadTrialJournal(file, false).trials.size(), 20u);  // all on disk at Close()
  }
  const JournalContents read = ReadTrialJournal(file, false);
  ASSERT_EQ(read.trials.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(read.trials[static_cast<std::size_t>(i)].run, i);
  EXPECT_THROW(AsyncTrialJournal(dir / "no" / "such" / "folder.jsonl"), fs::filesystem_error);
}

}  // namespace
}  // namespace nudge
