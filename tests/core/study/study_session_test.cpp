// Studies run in-process on a bundled scene with the Bullet backend (core/study/study_session.h,
// core/study/study_runner.h, core/study/study_directory.h): deterministic trials, shards merged equal
// to the unsharded study trial for trial, resuming runs exactly the missing trials, a
// rerun with other arguments is refused naming the option. Stopped by iteration budget.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/plan/planner.h"
#include "core/scene/scene_loader.h"
#include "core/study/study_journal.h"
#include "core/study/study_session.h"
#include "core/study/study_trial.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("nudge_study_session_" + name);
  fs::remove_all(d);
  return d;
}

StudyBackend Bullet() {
  StudyBackend b;
  b.make_checker = [](const Scene& s) { return collision::MakeBulletChecker(s); };
  b.make_analyser = [](const Scene& s, const CollisionChecker& c) { return collision::MakePenetrationAnalyser(s, c); };
  return b;
}

struct Fixture {
  Scene scene;
  StudySpec spec;
};

Fixture SlotTab() {
  Fixture f;
  f.spec.scene_file = std::string(NUDGE_SOURCE_DIR) + "/models/slot-tab/scene.yaml";
  f.scene = LoadScene(f.spec.scene_file);
  f.spec.scene_name = f.scene.name;
  f.spec.units = UnitsName(f.scene.units);
  for (const std::size_t i : f.scene.ActivePartIndices())
    f.spec.parts.push_back({f.scene.parts[i].name, f.scene.parts[i].play});
  f.spec.grid.plays = {3.0, 2.0};
  f.spec.grid.variants = {"configured", "+alg2"};
  f.spec.grid.runs = 2;
  f.spec.grid.seed = 5;
  f.spec.planner = f.scene.planner;
  f.spec.planner.time_limit_s = 0.0;  // no clock: stopped by iterations only
  f.spec.planner.max_iterations = 300;
  return f;
}

/// Trials by grid key, timing removed.
std::map<std::string, nlohmann::json> ByKey(const std::vector<StudyTrialRecord>& trials) {
  std::map<std::string, nlohmann::json> out;
  for (const StudyTrialRecord& t : trials) {
    const std::string key = PlayLevelText(t.play) + "/" + t.variant + "/" + std::to_string(t.run);
    EXPECT_TRUE(out.emplace(key, WithoutTiming(t)).second) << "twice: " << key;
  }
  return out;
}

std::vector<StudyTrialRecord> Journal(const fs::path& dir) { return ReadTrialJournal(dir / kTrialsFile, false).trials; }

TEST(StudySession, ShardsMergeToTheUnshardedStudyAndResumeLosesNothing) {
  const Fixture f = SlotTab();
  const fs::path whole = Scratch("whole");
  StudySessionOptions options;
  options.dir = whole;
  options.jobs = 2;
  const StudySessionResult r = RunStudy(f.scene, f.spec, options, Bullet());
  EXPECT_EQ(r.shard_trials, 8u);
  EXPECT_EQ(r.run.finished, 8u);
  EXPECT_EQ(r.remaining, 0u);
  const auto reference = ByKey(Journal(whole));
  ASSERT_EQ(reference.size(), 8u);
  // Something was solved, with a depth bracket below the used displacement below the play.
  int solved = 0;
  for (const auto& [key, t] : reference) {
    if (t["status"] != "solved") continue;
    ++solved;
    const auto& part = t["parts"][0];
    EXPECT_LE(part["pd_lower"].get<double>(), part["pd_upper"].get<double>() + 1e-9) << key;
    EXPECT_LE(part["pd_upper"].get<double>(), part["used_displacement"].get<double>() + 1e-6) << key;
    EXPECT_LE(part["used_displacement"].get<double>(), t["play"].get<double>() + 1e-9) << key;
  }
  EXPECT_GT(solved, 0);
  for (const char* f2 : {"study.json", "summary.csv", "summary.json", "table.md"}) EXPECT_TRUE(fs::exists(whole / f2)) << f2;

  // Shards, one thread each, merged: the same trials.
  std::vector<fs::path> shards;
  for (int i = 1; i <= 3; ++i) {
    StudySpec s = f.spec;
    s.shard = {i, 3};
    StudySessionOptions o;
    o.dir = Scratch("shard" + std::to_string(i));
    RunStudy(f.scene, s, o, Bullet());
    shards.push_back(o.dir);
  }
  EXPECT_EQ(Journal(shards[0]).size(), 3u);
  EXPECT_EQ(Journal(shards[2]).size(), 2u);
  const fs::path merged = Scratch("merged");
  const MergeResult m = MergeStudyDirs(shards, merged, {}, "", nullptr);
  EXPECT_EQ(m.missing, 0u);
  EXPECT_EQ(ByKey(Journal(merged)), reference);
  // A shard missing: the merge says so.
  EXPECT_EQ(MergeStudyDirs({shards[0], shards[1]}, Scratch("partial_merge"), {}, "", nullptr).missing, 2u);

  // Rerun: nothing to do.
  const StudySessionResult again = RunStudy(f.scene, f.spec, options, Bullet());
  EXPECT_EQ(again.already_done, 8u);
  EXPECT_EQ(again.run.finished, 0u);

  // Killed after 5 lines, in the middle of the sixth: the rerun runs exactly 3 trials.
  const fs::path resumed = Scratch("resumed");
  fs::create_directories(resumed);
  fs::copy_file(whole / kStudyFile, resumed / kStudyFile);
  {
    std::ifstream in(whole / kTrialsFile);
    std::ofstream out(resumed / kTrialsFile, std::ios::binary);
    std::string line;
    for (int i = 0; i < 5 && std::getline(in, line); ++i) out << line << "\n";
    std::getline(in, line);
    out << line.substr(0, 40);
  }
  StudySessionOptions ro;
  ro.dir = resumed;
  const StudySessionResult rr = RunStudy(f.scene, f.spec, ro, Bullet());
  EXPECT_TRUE(rr.dropped_partial_line);
  EXPECT_EQ(rr.already_done, 5u);
  EXPECT_EQ(rr.run.finished, 3u);
  EXPECT_EQ(ByKey(Journal(resumed)), reference);
}

TEST(StudySession, OtherArgumentsIntoTheSameFolderAreRefused) {
  Fixture f = SlotTab();
  f.spec.grid.plays = {3.0};
  f.spec.grid.variants = {"configured"};
  f.spec.grid.runs = 1;
  f.spec.planner.max_iterations = 50;
  const fs::path dir = Scratch("refused");
  StudySessionOptions o;
  o.dir = dir;
  RunStudy(f.scene, f.spec, o, Bullet());
  StudySpec other = f.spec;
  other.grid.runs = 2;
  other.planner.max_iterations = 60;
  try {
    RunStudy(f.scene, other, o, Bullet());
    ADD_FAILURE() << "accepted other arguments";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--runs: 2 here, 1 there"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-iterations: 60 here, 50 there"), std::string::npos) << m;
  }
  // --jobs and the OMPL log do not change a trial: accepted.
  StudySpec same = f.spec;
  same.jobs = 2;
  EXPECT_NO_THROW(RunStudy(f.scene, same, o, Bullet()));
}

TEST(StudySession, TrialOptionsFollowTheVariantAndThePlayLevel) {
  const Fixture f = SlotTab();
  const Scene tight = PlayLevelScene(f.scene, 0.5);
  for (std::size_t i = 0; i < tight.parts.size(); ++i) {
    EXPECT_EQ(tight.parts[i].play, f.scene.parts[i].Active() ? 0.5 : 0.0) << tight.parts[i].name;
  }
  const PlannerOptions o = TrialOptions(f.spec.planner, tight, "naive", 42);
  EXPECT_EQ(o.seed, 42u);
  EXPECT_EQ(o.extend, ExtendKind::kStandard);
  EXPECT_EQ(o.max_iterations, 300u);
  EXPECT_DOUBLE_EQ(*o.resolution, DefaultResolution(tight));  // play / 10 enters it
  EXPECT_LT(*o.resolution, DefaultResolution(f.scene) + 1e-12);
  const PlannerOptions c = TrialOptions(f.spec.planner, tight, kConfiguredVariant, 42);
  EXPECT_EQ(c.extend, f.spec.planner.extend);
}

}  // namespace
}  // namespace nudge
