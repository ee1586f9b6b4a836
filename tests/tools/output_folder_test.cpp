// Two nudge processes and one -o folder, end to end (core/report/output_folder.h,
// core/report/report_folder.h): a run into a folder that another run holds exits 2 at once, naming
// the holder, and touches nothing, so the holder's report is wholly its own; the folder is
// free again when the run ends, and when it is killed with SIGKILL (the kernel drops the
// lock); a user's file that has a report file's name is refused before anything is
// written and left as it was; -o naming a dangling symbolic link is refused in words.
//
// The holder is stopped with SIGSTOP while the others run, so that what they meet does not
// depend on the machine's speed: a run stopped while its lock file exists holds the lock
// (it removes the file before it lets go).

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/report/output_folder.h"
#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nudge::OutputFolder;
using nudge::test::BundledScene;
using nudge::test::FolderSnapshot;
using nudge::test::FreshScratch;
using nudge::test::NudgeProcess;
using nudge::test::ReadFileText;
using nudge::test::RunNudgeArgs;
using nudge::test::RunResult;
using nudge::test::TestTimeFactor;

fs::path LockFile(const fs::path& out) { return out / OutputFolder::kLockFile; }

/// Waits up to a minute for `file` to exist.
bool WaitFor(const fs::path& file) {
  for (int i = 0; i < 12000 && !fs::exists(file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return fs::exists(file);
}

/// The pid in `out`'s lock file once its holder has written it (up to a minute), else "".
std::string WaitForHolder(const fs::path& out) {
  for (int i = 0; i < 12000; ++i) {
    const std::string text = fs::exists(LockFile(out)) ? ReadFileText(LockFile(out)) : "";
    if (!text.empty() && text.back() == '\n') return text.substr(0, text.size() - 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "";
}

/// `nudge plan` of a bundled scene into `out` with a fixed seed and iteration budget.
std::vector<std::string> Plan(const std::string& scene, const fs::path& out, int seed) {
  return {"plan", BundledScene(scene), "-o", out.string(), "--seed", std::to_string(seed),
          "--threads", "1", "--max-iterations", "100000"};
}

/// A run into `out` while `holder_pid` holds it: exits 2 at once, says so, changes nothing.
void ExpectRefusedWhileHeld(const std::vector<std::string>& args, const std::string& command, const fs::path& out,
                            const std::string& holder_pid, const fs::path& scratch) {
  const auto before = FolderSnapshot(out);
  const RunResult r = RunNudgeArgs(args, scratch, 60.0 * TestTimeFactor());
  SCOPED_TRACE(command + ": " + r.Describe() + "\nstdout:\n" + r.out + "\nstderr:\n" + r.err);
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "nudge " + command + ": --output: " + out.string() + " is in use by another nudge run (pid " +
                       holder_pid + "): wait for it to end, or choose another folder\n");
  EXPECT_LT(r.seconds, 10.0 * TestTimeFactor()) << "it waited for the holder";
  EXPECT_EQ(FolderSnapshot(out), before) << "the refused run touched the folder";
}

TEST(OutputFolderLock, ASecondRunExitsAtOnceAndTheFirstReportIsWhollyItsOwn) {
  const fs::path dir = FreshScratch("lock_two_runs");
  const fs::path out = dir / "out";
  fs::create_directories(dir / "first");
  // pins-8: 19 files of pictures, seconds of rendering after report.json.
  NudgeProcess first(Plan("pins-8", out, 1), dir / "first");
  ASSERT_TRUE(first.Running());
  const std::string pid = WaitForHolder(out);
  ASSERT_FALSE(pid.empty()) << "no lock file after a minute";

  // While it plans (or loads): plan, min-play and study into the folder are refused.
  ASSERT_TRUE(first.Signal(SIGSTOP));
  ASSERT_TRUE(fs::exists(LockFile(out)));
  ExpectRefusedWhileHeld(Plan("pins-8", out, 2), "plan", out, pid, dir);
  ExpectRefusedWhileHeld({"min-play", BundledScene("slot-tab"), "-o", out.string(), "--max-iterations", "100"},
                         "min-play", out, pid, dir);
  ExpectRefusedWhileHeld({"study", BundledScene("slot-tab"), "--plays", "1", "--runs", "1", "--max-iterations", "100",
                          "--time-limit", "0", "-o", out.string()},
                         "study", out, pid, dir);
  ASSERT_TRUE(first.Signal(SIGCONT));

  // While it draws its pictures, after report.json: still its own.
  ASSERT_TRUE(WaitFor(out / "overview.png")) << "no picture after a minute";
  ASSERT_TRUE(first.Signal(SIGSTOP));
  ASSERT_TRUE(fs::exists(LockFile(out))) << "the first run ended before it could be stopped while drawing";
  ExpectRefusedWhileHeld(Plan("pins-8", out, 2), "plan", out, pid, dir);
  ASSERT_TRUE(first.Signal(SIGCONT));

  const RunResult r = first.Wait(600.0 * TestTimeFactor());
  SCOPED_TRACE("first run: " + r.Describe() + "\nstdout:\n" + r.out + "\nstderr:\n" + r.err);
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(LockFile(out))) << "the lock file outlived the run";
  const json report = json::parse(ReadFileText(out / "report.json"));
  EXPECT_EQ(report["run_seed"], 1);
  const std::string html = ReadFileText(out / "report.html");
  EXPECT_NE(html.find("<th>seed</th><td>" + std::to_string(report["seed"].get<std::uint64_t>()) + "</td>"),
            std::string::npos)
      << "report.html is not of report.json's run";
  EXPECT_EQ(nudge::test::ManifestNames(out), nudge::test::ReportFolderFiles(out));
  for (const std::string& name : nudge::test::ReportFolderFiles(out)) {
    if (fs::path(name).extension() == ".png") {
      EXPECT_NE(html.find("<img src=\"" + name + "\""), std::string::npos) << name << " is not on the page";
    }
  }

  // Free again: a third run takes the folder (and removes the first one's pictures).
  const RunResult third = RunNudgeArgs({"plan", BundledScene("fig1-screws"), "-o", out.string(), "--seed", "3",
                                        "--max-iterations", "100000", "--no-pictures"},
                                       dir, 600.0 * TestTimeFactor());
  ASSERT_TRUE(third.exited && third.exit_code == 0) << third.Describe() << third.out << third.err;
  EXPECT_EQ(json::parse(ReadFileText(out / "report.json"))["run_seed"], 3);
  EXPECT_EQ(nudge::test::ReportFolderFiles(out),
            (std::vector<std::string>{"path.csv", "path.glb", "report.json"}));
  fs::remove_all(dir);
}

TEST(OutputFolderLock, ARunKilledWithSigkillLeavesTheFolderFree) {
  const fs::path dir = FreshScratch("lock_sigkill");
  const fs::path out = dir / "out";
  fs::create_directories(dir / "killed");
  {
    NudgeProcess killed(Plan("pins-8", out, 1), dir / "killed");
    ASSERT_FALSE(WaitForHolder(out).empty()) << "no lock file after a minute";
    ASSERT_TRUE(killed.Signal(SIGSTOP));
    ASSERT_TRUE(fs::exists(LockFile(out)));
    ASSERT_TRUE(killed.Signal(SIGKILL));
    const RunResult r = killed.Wait(60.0);
    ASSERT_FALSE(r.exited) << r.Describe();
    EXPECT_EQ(r.signal, SIGKILL);
  }
  ASSERT_TRUE(fs::exists(LockFile(out))) << "the killed run's lock file stays, unlocked";
  const RunResult next = RunNudgeArgs({"plan", BundledScene("fig1-screws"), "-o", out.string(), "--seed", "4",
                                       "--max-iterations", "100000", "--no-pictures"},
                                      dir, 600.0 * TestTimeFactor());
  ASSERT_TRUE(next.exited) << next.Describe();
  EXPECT_EQ(next.exit_code, 0) << next.out << next.err;
  EXPECT_EQ(json::parse(ReadFileText(out / "report.json"))["run_seed"], 4);
  EXPECT_FALSE(fs::exists(LockFile(out)));
  fs::remove_all(dir);
}

/// Runs `args` into `out`, which holds a file nudge did not write: exit 2 before anything
/// is written, the file named, the folder byte for byte as it was.
void ExpectUsersFileRefused(const std::vector<std::string>& args, const std::string& command, const fs::path& out,
                            const std::string& file, const fs::path& scratch) {
  const auto before = FolderSnapshot(out);
  const RunResult r = RunNudgeArgs(args, scratch, 60.0 * TestTimeFactor());
  SCOPED_TRACE(command + " -> " + file + ": " + r.Describe() + "\nstdout:\n" + r.out + "\nstderr:\n" + r.err);
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "nudge " + command + ": --output: " + (out / file).string() +
                       " exists and nudge did not write it (it is not in " + (out / ".nudge-files").string() +
                       "): move it away, or choose another folder\n");
  EXPECT_EQ(FolderSnapshot(out), before);
}

TEST(OutputFolderUsersFiles, AreRefusedBeforeAnythingIsWrittenAndLeftAsTheyWere) {
  const fs::path dir = FreshScratch("users_files");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "report.html") << "<p>my own notes on this assembly</p>\n";
  ExpectUsersFileRefused(Plan("fig1-screws", out, 1), "plan", out, "report.html", dir);
  ExpectUsersFileRefused({"min-play", BundledScene("slot-tab"), "-o", out.string(), "--max-iterations", "100"},
                         "min-play", out, "report.html", dir);

  // Without pictures plan writes no report.html: the user's stays beside the report.
  std::vector<std::string> no_pictures = Plan("fig1-screws", out, 1);
  no_pictures.push_back("--no-pictures");
  const RunResult r = RunNudgeArgs(no_pictures, dir, 600.0 * TestTimeFactor());
  ASSERT_TRUE(r.exited && r.exit_code == 0) << r.Describe() << r.out << r.err;
  EXPECT_EQ(ReadFileText(out / "report.html"), "<p>my own notes on this assembly</p>\n");
  EXPECT_EQ(nudge::test::ManifestNames(out), (std::vector<std::string>{"path.csv", "path.glb", "report.json"}));

  // A picture's name, in a folder nudge has written to before (its files are in the
  // manifest), and a per-part path of min-play.
  fs::rename(out / "report.html", dir / "moved-away.html");
  std::ofstream(out / "closeup-screw-B.png") << "a photo of the real screw";
  ExpectUsersFileRefused(Plan("fig1-screws", out, 1), "plan", out, "closeup-screw-B.png", dir);
  fs::remove(out / "closeup-screw-B.png");
  std::ofstream(out / "path-tab.csv") << "my measurements\n";
  ExpectUsersFileRefused({"min-play", BundledScene("slot-tab"), "-o", out.string(), "--max-iterations", "100"},
                         "min-play", out, "path-tab.csv", dir);
  fs::remove_all(dir);
}

TEST(OutputFolderPath, ADanglingSymbolicLinkIsRefusedInWords) {
  const fs::path dir = FreshScratch("dangling");
  fs::create_symlink(dir / "gone", dir / "out");
  const RunResult r = RunNudgeArgs(Plan("slot-tab", dir / "out", 1), dir, 60.0 * TestTimeFactor());
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "nudge plan: --output: " + (dir / "out").string() + " is a symbolic link to " +
                       (dir / "gone").string() + ", which does not exist: create that folder, or remove the link\n");
  EXPECT_FALSE(fs::exists(dir / "gone"));
  fs::remove_all(dir);
}

}  // namespace
