// End-to-end tests of `nudge min-play`: the built executable on bundled scenes with fixed
// seeds and iteration budgets (--trial-time far above what the budgets take), checked
// against the scene READMEs' minimal plays and necessity, and its interrupt path.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <regex>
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
using nlohmann::json;

/// nudge's exit code (-1 when it died or hung); its stdout and stderr in *out_text.
int RunNudge(const std::string& args, const fs::path& scratch, std::string* out_text = nullptr) {
  const nudge::test::RunResult run = nudge::test::RunNudge(args, scratch);
  if (out_text) *out_text = run.out + run.err;
  return run.exit_code;
}

// fig1-screws: screw-B needed with minimal play 1.590170 (README), screw-A not needed.
TEST(MinPlayCommand, Fig1ScrewsAsTheReadmeSays) {
  const fs::path dir = FreshScratch("fig1");
  const fs::path out = dir / "out";
  std::string text;
  const int code = RunNudge("min-play " + BundledScene("fig1-screws") + " -o " + out.string() +
                           " --seed 1 --max-iterations 4000 --trial-time 600 --trials 2 --precision 0.05 --time-limit 0",
                       dir, &text);
  ASSERT_EQ(code, 0) << text;
  const json r = json::parse(ReadFileText(out / "report.json"));
  EXPECT_EQ(r["command"], "min-play");
  EXPECT_EQ(r["status"], "complete");
  EXPECT_EQ(r["seed"], 1);
  EXPECT_EQ(r["settings"]["trials"], 2);
  EXPECT_EQ(r["settings"]["trial_iterations"], 4000);
  EXPECT_NE(r["note"].get<std::string>().find("not a proof"), std::string::npos);
  ASSERT_EQ(r["parts"].size(), 2u);
  for (const json& p : r["parts"]) {
    if (p["name"] == "screw-B") {
      EXPECT_EQ(p["needed"], "needed");
      EXPECT_EQ(p["necessity"]["trials"], 2);
      EXPECT_EQ(p["necessity"]["successes"], 0);
      const double m = p["min_play"].get<double>();
      EXPECT_LE(m, 1.05 * 1.590170);
      EXPECT_GE(m, 0.98 * 1.590170);
      EXPECT_LT(p["largest_failed"].get<double>(), m);
      // The needed verdict's evidence: the level with the largest play that failed.
      // The failed level that is the evidence (level 0 when the bisection's first level
      // succeeded and the necessity test proper ran then).
      EXPECT_LE(p["necessity"]["tested_play"].get<double>(), p["largest_failed"].get<double>());
      EXPECT_TRUE(p["best_source"] == "planner" || p["best_source"] == "local_optimisation");
      EXPECT_NEAR(p["displacement"]["max_displacement"].get<double>(), m, 1e-9);
      EXPECT_TRUE(p["moved"].get<bool>());
      EXPECT_TRUE(fs::exists(out / p["path_file"].get<std::string>()));
      for (const json& l : p["search"]["levels"]) {
        EXPECT_GE(l["trials"].get<int>(), 1);
        if (l["successes"] == 0) {
          EXPECT_EQ(l["trials"], 2) << "a failed level got every trial";
        }
      }
    } else {
      EXPECT_EQ(p["name"], "screw-A");
      EXPECT_EQ(p["needed"], "not_needed");
      EXPECT_EQ(p["min_play"].get<double>(), 0.0);
      EXPECT_EQ(p["best_source"], "necessity_test");
    }
  }
  ASSERT_TRUE(r["common"].is_object());
  // Common scale: every play (5) times s; screw-B binds: s = 1.590170 / 5.
  EXPECT_LE(r["common"]["min_play"].get<double>(), 1.05 * 1.590170 / 5);
  EXPECT_TRUE(fs::exists(out / "path.csv"));
  const std::string html = ReadFileText(out / "report.html");
  EXPECT_NE(html.find("screw-A need not move"), std::string::npos);
  EXPECT_NE(html.find("This path moved screw-B"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>status</th><td>complete</td>"), std::string::npos) << "report.json's word, not \"solved\"";
  EXPECT_NE(html.find("was enough"), std::string::npos);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

TEST(MinPlayCommand, BadInputIsExitTwo) {
  const fs::path dir = FreshScratch("bad");
  EXPECT_EQ(RunNudge("min-play " + BundledScene("pins-1") + " -o " + (dir / "o").string() + " --trials 0", dir), 2);
  EXPECT_EQ(RunNudge("min-play " + BundledScene("pins-1") + " -o " + (dir / "o").string() + " --precision 2", dir), 2);
  EXPECT_EQ(RunNudge("min-play " + (dir / "missing.yaml").string() + " -o " + (dir / "o").string(), dir), 2);
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

// A problem without units (an OMPL.app .cfg): the table says "1 unit", never "1 units"
// (issue 22), and "0 units" for a part that need not move.
TEST(MinPlayCommand, UnitlessProblemSaysUnitOrUnits) {
  const fs::path dir = FreshScratch("unitless");
  const std::string cfg = (fs::path(NUDGE_SOURCE_DIR) / "tests" / "data" / "cfg" / "good.cfg").string();
  std::string text;
  ASSERT_EQ(RunNudge("min-play " + cfg + " --active world:1 --time-limit 10 -o " + (dir / "o").string(), dir, &text), 0)
      << text;
  EXPECT_NE(text.find("not needed  1 unit "), std::string::npos) << text;
  EXPECT_NE(text.find("0 units"), std::string::npos) << text;
  EXPECT_EQ(text.find("1 units"), std::string::npos) << text;
  fs::remove_all(dir);
}

// The progress line (tools/nudge/min_play_progress.h): on stderr under a pseudo-terminal
// (util-linux's script(1)), erased before the summary; absent when stderr is a file.
TEST(MinPlayCommand, ProgressLineOnATerminalOnly) {
  const fs::path dir = FreshScratch("tty");
  const std::string args = "min-play " + BundledScene("pins-1") +
                           " --seed 1 --max-iterations 2000 --trial-time 600 --trials 1 --precision 0.05 --time-limit 0";
  std::string text;
  ASSERT_EQ(RunNudge(args + " -o " + (dir / "file").string(), dir, &text), 0) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find("best so far"), std::string::npos) << text;
  EXPECT_EQ(text.find("\033["), std::string::npos) << text;
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "script(1) not found";
  const std::string command = "script -qec \"" + NudgeBinary() + " " + args + " -o " + (dir / "tty").string() +
                              "\" /dev/null > " + (dir / "tty.txt").string();
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status));
  const std::string tty = ReadFileText(dir / "tty.txt");
  // The level, the part, the trial and the best so far.
  EXPECT_NE(tty.find("\rmin-play "), std::string::npos) << tty;
  EXPECT_NE(tty.find("pin-1, planning play "), std::string::npos) << tty;
  EXPECT_NE(tty.find(", trial 1/1"), std::string::npos) << tty;
  EXPECT_NE(tty.find(", best so far "), std::string::npos) << tty;
  EXPECT_NE(tty.find("\r\033[K"), std::string::npos) << "the line is erased before the summary";
  EXPECT_NE(tty.find("min-play complete in "), std::string::npos) << tty;
  // The run's time as the other commands print one ("8.67 s"), not at 17 digits.
  EXPECT_TRUE(std::regex_search(tty, std::regex("min-play complete in [0-9]+(\\.[0-9]{1,2})? s\\r?\\n"))) << tty;
  fs::remove_all(dir);
}

// SIGTERM during the search: exit 130, a complete report marked interrupted.
TEST(MinPlayCommand, SigtermWritesAnInterruptedReport) {
  const fs::path dir = FreshScratch("sigterm");
  const fs::path out = dir / "out";
  const std::string binary = NudgeBinary();
  // slot-tab with one tree: the start level's trials run long.
  std::vector<std::string> args = {binary, "min-play", BundledScene("slot-tab"), "-o", out.string(), "--trial-time", "600"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out_file = (dir / "stdout.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  for (int i = 0; i < 600 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(out));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  pid_t waited = 0;
  for (int i = 0; i < 600 && waited == 0; ++i) {
    waited = waitpid(pid, &status, WNOHANG);
    if (waited == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (waited == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "nudge min-play did not stop within a minute of SIGTERM";
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << ReadFileText(out_file);
  const json r = json::parse(ReadFileText(out / "report.json"));
  EXPECT_EQ(r["status"], "interrupted");
  EXPECT_TRUE(r["interrupted"].get<bool>());
  fs::remove_all(dir);
}

}  // namespace
