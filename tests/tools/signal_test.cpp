// Nothing lost on SIGINT and SIGTERM (tools/nudge/interrupt.h): every long-running command
// is started on a problem it cannot finish (a scene without a solution, a huge time
// limit), signalled once it is working, and must exit within a second with the interrupted
// exit code (130 for both signals: tools/nudge/exit_codes.h) and a complete report marked
// "interrupted". A second case runs into a folder holding an earlier complete report: after
// the interruption, report.json and path.csv are each complete (old or new, never cut
// short), agree with each other, and no temporary file is left.
//
// The one-second promise is a wall-clock limit, measured here with a margin for a loaded
// machine and slower sanitizer builds: NUDGE_TEST_TIME_FACTOR (default 1; tools/sanitize
// sets 3) multiplies the allowance of 1 s + 0.5 s.
//
// Adding a command, or a long loop of one, is one row in LongRuns(): besides each
// command's long search, a plan stuck in one motion check of millions of poses, one still
// reading a scene of 1000 parts (the signal arrives before the output folder exists) and
// one in --needed's trials (tests/tools/long_scenes.h writes the generated scenes).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <functional>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/long_scenes.h"
#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::BundledScene;
using nudge::test::TestTimeFactor;
using json = nlohmann::json;
using nudge::test::FreshScratch;
using nudge::test::NudgeProcess;
using nudge::test::ReadFileText;
using nudge::test::RunResult;

/// A run of a command that cannot end by itself within minutes, and what its complete,
/// interrupted report looks like.
struct LongRun {
  std::string name;               ///< the test's name
  std::string command;            ///< the subcommand, e.g. "plan"
  /// After the subcommand; "{out}" is the output folder, "{slab}" and "{many}" the
  /// generated scenes of tests/tools/long_scenes.h (written beside the output folder).
  std::vector<std::string> args;
  std::string report;             ///< the report file in {out}
  /// Checks the parsed report (and the command's stdout) of an interrupted run.
  std::function<void(const json& report, const std::string& out)> check_interrupted;
  /// The signal is sent half a second after the output folder appears; false: one second
  /// after the start (a command still reading its scene has not created it yet).
  bool wait_for_output = true;
};

void StatusIsInterrupted(const json& report, const std::string&) {
  EXPECT_EQ(report.value("status", std::string()), "interrupted");
}

/// An interrupted plan writes no path.glb and says why (docs/report-format.md).
void PlanIsInterrupted(const json& report, const std::string& out) {
  StatusIsInterrupted(report, out);
  EXPECT_TRUE(report["path_glb"].is_null()) << report.dump();
  EXPECT_EQ(report.value("path_glb_missing", std::string()), "the run was interrupted before it was written");
  EXPECT_NE(out.find("no path.glb: the run was interrupted"), std::string::npos) << out;
}

std::vector<LongRun> LongRuns() {
  const std::string scene = BundledScene("slot-tab");
  return {
      // slot-tab with its tab made passive has no solution: only the clock could stop it.
      {"plan", "plan",
       {scene, "--active", "tab:0", "--time-limit", "600", "-o", "{out}"},
       "report.json",
       PlanIsInterrupted},
      // 50 trials per level down to a millionth of the play: minutes of bisection.
      {"min-play", "min-play",
       {scene, "--trials", "50", "--precision", "0.000001", "-o", "{out}"},
       "report.json",
       StatusIsInterrupted},
      // Plays below the minimal 0.5 mm: every trial runs to its 600 s limit.
      {"study", "study",
       {scene, "--plays", "0.1,0.05", "--runs", "20", "--time-limit", "600", "--no-charts", "-o",
        "{out}"},
       "summary.json",
       [](const json& summary, const std::string& out) {
         // A study is resumable: its summary covers the complete trials, fewer than expected,
         // and the command says it was interrupted.
         EXPECT_LT(summary.value("trials", -1), summary.value("expected_trials", 0)) << summary.dump();
         EXPECT_NE(out.find("interrupted"), std::string::npos);
       }},
      // One motion check of tens of millions of poses (no path through the slab).
      {"plan_motion", "plan",
       {"{slab}", "--resolution", "1e-5", "--range", "100", "--threads", "1", "--time-limit", "600",
        "--no-pictures", "-o", "{out}"},
       "report.json",
       StatusIsInterrupted},
      // Reading 1000 parts takes 10 s or more: the signal arrives while reading.
      {"plan_loading", "plan",
       {"{many}", "--time-limit", "600", "--no-pictures", "-o", "{out}"},
       "report.json",
       [](const json& report, const std::string&) {
         EXPECT_EQ(report.value("status", std::string()), "interrupted");
         EXPECT_NE(report.value("message", std::string()).find("reading the scene"), std::string::npos)
             << report.dump();
       },
       false},
      // The tab fixed in place has no path: --needed's trials run until the signal.
      {"plan_needed", "plan",
       {scene, "--needed", "--time-limit", "600", "--no-pictures", "-o", "{out}"},
       "report.json",
       StatusIsInterrupted},
  };
}

std::vector<std::string> Arguments(const LongRun& run, const fs::path& out) {
  std::vector<std::string> args = {run.command};
  const fs::path dir = out.parent_path();
  for (const std::string& a : run.args) {
    if (a == "{out}") args.push_back(out.string());
    else if (a == "{slab}") args.push_back(nudge::test::SlabScene(dir).string());
    else if (a == "{many}") args.push_back(nudge::test::ManyPartsScene(dir, 1000).string());
    else args.push_back(a);
  }
  return args;
}

json ParseJson(const fs::path& file) {
  const std::string text = ReadFileText(file);
  return json::parse(text, nullptr, /*allow_exceptions=*/false);
}

/// Starts `run`, waits until it is working (its output folder exists: commands create it
/// after installing the handlers and reading the scene), lets it work for half a second,
/// sends `signal_number` and returns what happened, with the seconds from signal to exit.
RunResult InterruptAfterStart(const LongRun& run, const fs::path& out, const fs::path& logs,
                              int signal_number, double& stop_seconds, bool out_exists_before) {
  NudgeProcess process(Arguments(run, out), logs);
  EXPECT_TRUE(process.Running());
  if (out_exists_before) {
    // The folder is there already: wait for the command to be past reading the scene.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  } else if (!run.wait_for_output) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  } else {
    for (int i = 0; i < 1200 && !fs::exists(out); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_TRUE(fs::exists(out)) << "nudge " << run.command << " never created its output folder";
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double sent_at = process.Elapsed();
  EXPECT_TRUE(process.Signal(signal_number));
  RunResult r = process.Wait(60.0);
  stop_seconds = r.seconds - sent_at;
  return r;
}

class Interrupt : public testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  void SetUp() override {
    const std::string name = std::get<0>(GetParam());
    for (const LongRun& r : LongRuns())
      if (r.name == name) run_ = r;
    const std::string& command = run_.command;
    if (!nudge::test::NudgeHasCommand(command))
      GTEST_SKIP() << "`nudge " << command << "` does not exist in this build yet; its "
                   << "interruption test runs once it does";
  }
  LongRun run_;
};

TEST_P(Interrupt, StopsWithinASecondWithACompleteInterruptedReport) {
  const int signal_number = std::get<1>(GetParam());
  const fs::path dir = FreshScratch("signal_" + run_.name + std::to_string(signal_number));
  const fs::path out = dir / "out";
  double stop_s = 0.0;
  const RunResult r = InterruptAfterStart(run_, out, dir, signal_number, stop_s, false);
  SCOPED_TRACE(run_.name + ": nudge " + run_.command + ", signal " + std::to_string(signal_number) +
               "\nstdout:\n" + r.out + "\nstderr:\n" + r.err);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 130) << "130 for SIGINT and SIGTERM alike (tools/nudge/exit_codes.h)";
  const double allowed = (1.0 + 0.5) * TestTimeFactor();
  EXPECT_LE(stop_s, allowed) << "took " << stop_s << " s from the signal to the exit";
  std::printf("%s: nudge %s stopped %.3f s after signal %d\n", run_.name.c_str(), run_.command.c_str(), stop_s,
              signal_number);
  const json report = ParseJson(out / run_.report);
  ASSERT_FALSE(report.is_discarded()) << run_.report << " is not complete JSON";
  run_.check_interrupted(report, r.out);
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary file left: " << e.path();
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Commands, Interrupt,
                         testing::Combine(testing::Values("plan", "min-play", "study", "plan_motion",
                                                          "plan_loading", "plan_needed"),
                                          testing::Values(SIGINT, SIGTERM)),
                         [](const testing::TestParamInfo<std::tuple<std::string, int>>& info) {
                           std::string name = std::get<0>(info.param);
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name +
                                  (std::get<1>(info.param) == SIGINT ? "_sigint" : "_sigterm");
                         });

/// Rows of path.csv after its header.
std::size_t CsvRows(const std::string& text) {
  std::size_t rows = 0;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) ++rows;
  return rows;
}

TEST(InterruptIntoAnExistingReport, OldFilesAreWhollyOldOrWhollyNew) {
  const fs::path dir = FreshScratch("signal_existing");
  const fs::path out = dir / "out";
  // An earlier, complete report: pins-1 solved with a fixed seed and iteration budget.
  const RunResult first = nudge::test::RunNudgeArgs(
      {"plan", BundledScene("pins-1"), "-o", out.string(), "--seed", "1", "--threads", "1",
       "--max-iterations", "20000", "--time-limit", "0", "--no-pictures"},
      dir, 300.0);
  ASSERT_TRUE(first.exited && first.exit_code == 0) << first.Describe() << first.out << first.err;
  const std::string old_report = ReadFileText(out / "report.json");
  const std::string old_path = ReadFileText(out / "path.csv");
  ASSERT_EQ(ParseJson(out / "report.json").value("status", std::string()), "solved");

  const LongRun run = LongRuns().front();
  double stop_s = 0.0;
  const RunResult r = InterruptAfterStart(run, out, dir, SIGINT, stop_s, true);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 130) << r.out << r.err;

  const std::string new_report = ReadFileText(out / "report.json");
  const std::string new_path = ReadFileText(out / "path.csv");
  const json report = json::parse(new_report, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "report.json is not complete JSON";
  // Each file is either the old one or a complete new one; and the two agree.
  if (new_report == old_report) {
    EXPECT_EQ(new_path, old_path) << "report.json is the old one but path.csv is not";
  } else {
    EXPECT_EQ(report.value("status", std::string()), "interrupted");
    ASSERT_TRUE(report.contains("path"));
    EXPECT_EQ(CsvRows(new_path), report["path"].size())
        << "path.csv does not belong to the new report.json";
  }
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary file left: " << e.path();
  fs::remove_all(dir);
}

// Ctrl-C while `nudge plan` draws its pictures (pins-8 has 19 files to write: seconds of
// rendering): report.json is already complete and keeps its status, the picture being
// drawn is finished and no other started, the page links those written, every file is in
// the folder's manifest, and the exit code says the run was interrupted.
TEST(InterruptWhileDrawing, KeepsTheReportAndThePicturesDrawn) {
  const fs::path dir = FreshScratch("signal_pictures");
  const fs::path out = dir / "out";
  NudgeProcess process({"plan", BundledScene("pins-8"), "-o", out.string(), "--seed", "1", "--threads", "1",
                        "--max-iterations", "100000"},
                       dir);
  ASSERT_TRUE(process.Running());
  for (int i = 0; i < 12000 && !fs::exists(out / "overview.png"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(out / "overview.png")) << "no picture after a minute";
  const double sent_at = process.Elapsed();
  EXPECT_TRUE(process.Signal(SIGINT));
  const RunResult r = process.Wait(60.0);
  SCOPED_TRACE("stdout:\n" + r.out + "\nstderr:\n" + r.err);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 130);
  // Finishing the picture being drawn is CPU work: stretched by the machine's load as the
  // limit tests' allowances are (LoadStretch).
  EXPECT_LE(r.seconds - sent_at, (1.0 + 0.5) * TestTimeFactor() * nudge::test::LoadStretch(r.cpu_seconds, r.seconds));
  EXPECT_NE(r.out.find("(interrupted: the rest not drawn)"), std::string::npos);
  const json report = ParseJson(out / "report.json");
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report.value("status", std::string()), "solved");

  std::vector<std::string> pictures;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary file left: " << name;
    if (e.path().extension() == ".png") pictures.push_back(name);
  }
  EXPECT_GE(pictures.size(), 1u);
  EXPECT_LT(pictures.size(), 18u) << "the pictures were not interrupted";
  EXPECT_EQ(nudge::test::ManifestNames(out), nudge::test::ReportFolderFiles(out));
  const std::string html = ReadFileText(out / "report.html");
  for (const std::string& p : pictures)
    EXPECT_NE(html.find("<img src=\"" + p + "\""), std::string::npos) << p << " is not on the page";
  fs::remove_all(dir);
}

}  // namespace
