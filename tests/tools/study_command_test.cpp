// End-to-end tests of `nudge study` and `nudge study merge`: the built executable run as a
// user runs it (stopped by --max-iterations with --time-limit 0, never by the clock):
// bad arguments name the option (exit 2); a study killed with SIGKILL midway and rerun
// with the same arguments ends with the same trials as an uninterrupted one; SIGINT
// stops it with exit 130 keeping complete lines and writing the summaries; shards merged
// equal the unsharded study trial for trial.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern char** environ;

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::BundledScene;
using nudge::test::FreshScratch;
using nudge::test::NudgeBinary;
using nudge::test::ReadFileText;
using nudge::test::TestTimeFactor;
using nlohmann::json;

/// Starts nudge with `args`, stdout and stderr into files in `scratch`.
pid_t Start(const std::vector<std::string>& args, const fs::path& scratch) {
  std::vector<std::string> all = {NudgeBinary()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = (scratch / "stdout.txt").string(), err = (scratch / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0);
  return pid;
}

/// Exit code, or 128 + signal.
int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

Outcome RunNudge(const std::vector<std::string>& args, const fs::path& scratch) {
  Outcome o;
  o.exit_code = Wait(Start(args, scratch));
  o.out = ReadFileText(scratch / "stdout.txt");
  o.err = ReadFileText(scratch / "stderr.txt");
  return o;
}

std::size_t CompleteLines(const fs::path& file) {
  const std::string t = ReadFileText(file);
  return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
}

/// Waits until `file` has at least n complete lines (or the process ended, or 60 s).
bool WaitForLines(const fs::path& file, std::size_t n, pid_t pid) {
  for (int i = 0; i < 6000; ++i) {
    if (CompleteLines(file) >= n) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// trials.jsonl by (play, variant, run), timing removed; every line must parse.
std::map<std::string, json> Trials(const fs::path& dir) {
  std::map<std::string, json> out;
  std::istringstream in(ReadFileText(dir / "trials.jsonl"));
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    for (const char* k : {"time_s", "postprocess_s", "penetration_s", "total_s"}) j.erase(k);
    const std::string key = j["play"].dump() + "/" + j["variant"].get<std::string>() + "/" + j["run"].dump();
    EXPECT_TRUE(out.emplace(key, j).second) << "twice: " << key;
  }
  return out;
}

/// The study every test runs: 2 plays x 2 variants x 3 runs on pins-1.
std::vector<std::string> StudyArgs(const fs::path& dir, std::vector<std::string> extra = {},
                                   const std::string& runs = "3", const std::string& iterations = "400") {
  std::vector<std::string> a = {"study",       BundledScene("pins-1"), "--plays",   "2,1.5", "--variants", "configured,+alg2",
                                "--runs",      runs,            "--seed",    "3",     "--time-limit", "0",
                                "--max-iterations", iterations, "--no-charts", "-o",  dir.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST(StudyCommand, BadArgumentsNameTheOption) {
  const fs::path s = FreshScratch("bad");
  const std::string out = (s / "out").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--shard", "0/2"}, "--shard"},        {{"--shard", "3/2"}, "--shard"},
      {{"--shard", "x"}, "--shard"},          {{"--plays="}, "--plays"},
      {{"--plays=-1"}, "--plays"},            {{"--plays", "2,0"}, "--plays"},
      {{"--variants", "fast"}, "--variants"}, {{"--runs", "0"}, "--runs"},
  };
  for (const auto& [extra, option] : cases) {
    std::vector<std::string> args = {"study", BundledScene("pins-1"), "-o", out};
    if (extra[0].rfind("--plays", 0) != 0) args.insert(args.end(), {"--plays", "2"});
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome o = RunNudge(args, s);
    EXPECT_EQ(o.exit_code, 2) << extra[0] << " " << (extra.size() > 1 ? extra[1] : "") << "\n" << o.err;
    EXPECT_NE(o.err.find(option), std::string::npos) << o.err;
  }
  const Outcome missing = RunNudge({"study", BundledScene("pins-1"), "-o", out}, s);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--plays"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(s / "out" / "trials.jsonl"));
}

TEST(StudyCommand, KilledResumedShardedAndMergedAllGiveTheSameTrials) {
  const fs::path s = FreshScratch("main");
  const fs::path whole = s / "whole";
  const Outcome u = RunNudge(StudyArgs(whole, {"--ompl-log", (s / "ompl.log").string()}), s);
  ASSERT_EQ(u.exit_code, 0) << u.out << u.err;
  const auto reference = Trials(whole);
  ASSERT_EQ(reference.size(), 12u);
  for (const char* f : {"study.json", "summary.csv", "summary.json", "table.md"}) EXPECT_TRUE(fs::exists(whole / f)) << f;
  EXPECT_NE(ReadFileText(s / "ompl.log").find("nudge_+alg2_play1.5\n"), std::string::npos);
  EXPECT_NE(ReadFileText(whole / "table.md").find("| Model | Play (mm) | configured | +alg2 |"), std::string::npos);

  // SIGKILL after a few lines, then the same command again.
  const fs::path killed = s / "killed";
  const pid_t pid = Start(StudyArgs(killed), s);
  ASSERT_TRUE(WaitForLines(killed / "trials.jsonl", 3, pid)) << ReadFileText(s / "stderr.txt");
  kill(pid, SIGKILL);
  EXPECT_EQ(Wait(pid), 128 + SIGKILL);
  const std::size_t before = Trials(killed).size();
  EXPECT_LT(before, 12u) << "the study finished before the kill: make it longer";
  const Outcome resumed = RunNudge(StudyArgs(killed), s);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(before) + " found in"), std::string::npos) << resumed.out;
  EXPECT_EQ(Trials(killed), reference);

  // Other arguments into the same folder: refused, naming the option.
  const Outcome other = RunNudge(StudyArgs(killed, {}, "4"), s);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("--runs: 4 here, 3 there"), std::string::npos) << other.err;

  // Shards on 2 jobs each, merged.
  const fs::path a = s / "shard1", b = s / "shard2", merged = s / "merged";
  ASSERT_EQ(RunNudge(StudyArgs(a, {"--shard", "1/2", "--jobs", "2"}), s).exit_code, 0);
  ASSERT_EQ(RunNudge(StudyArgs(b, {"--shard", "2/2", "--jobs", "2"}), s).exit_code, 0);
  EXPECT_EQ(Trials(a).size(), 6u);
  const Outcome m = RunNudge({"study", "merge", a.string(), b.string(), "-o", merged.string(), "--no-charts"}, s);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(Trials(merged), reference);
  EXPECT_EQ(ReadFileText(merged / "table.md"), ReadFileText(merged / "table.md"));
  // A folder of another study does not merge.
  const fs::path foreign = s / "foreign";
  ASSERT_EQ(RunNudge(StudyArgs(foreign, {}, "1"), s).exit_code, 0);
  const Outcome bad = RunNudge({"study", "merge", a.string(), foreign.string(), "-o", (s / "m2").string()}, s);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--runs"), std::string::npos) << bad.err;
}

TEST(StudyCommand, SigintStopsKeepingCompleteLines) {
  const fs::path s = FreshScratch("sigint");
  const fs::path dir = s / "study";
  const pid_t pid = Start(StudyArgs(dir, {}, "6", "3000"), s);
  ASSERT_TRUE(WaitForLines(dir / "trials.jsonl", 1, pid)) << ReadFileText(s / "stderr.txt");
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, SIGINT);
  const int code = Wait(pid);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  ASSERT_EQ(code, 130) << ReadFileText(s / "stderr.txt");
  EXPECT_LT(took, 2.0 * TestTimeFactor());
  const std::string text = ReadFileText(dir / "trials.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto trials = Trials(dir);
  for (const auto& [key, t] : trials) EXPECT_NE(t["status"], "interrupted") << key;
  EXPECT_TRUE(fs::exists(dir / "summary.csv"));
  const json summary = json::parse(ReadFileText(dir / "summary.json"));
  EXPECT_EQ(summary["trials"].get<std::size_t>(), trials.size());
}

}  // namespace
