#pragma once
// Runs the `nudge` executable of this build (NUDGE_BINARY_DIR/tools/nudge) as a child
// process for the tests in tests/tools: arguments as a vector (no shell), stdout and stderr captured to files,
// a timeout after which the child is killed and the run marked as a hang, and the
// difference between exiting (an exit code) and dying (a signal) kept apart, so a crash can
// never pass for an error exit. Header-only (inline) because all tests/tools/*_test.cpp
// link into one executable.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/test_time.h"
#include "core/report/report_folder.h"
#include "tests/core/file_text.h"

extern char** environ;

namespace nudge::test {

namespace fs = std::filesystem;

inline std::string NudgeBinary() { return std::string(NUDGE_BINARY_DIR) + "/tools/nudge"; }

inline fs::path ModelsDir() { return fs::path(NUDGE_SOURCE_DIR) / "models"; }

/// The scene file of bundled model `name` (models/NAME/scene.yaml).
inline std::string BundledScene(const std::string& name) {
  return (ModelsDir() / name / "scene.yaml").string();
}

/// The names of the files in a report folder but its manifest, sorted.
inline std::vector<std::string> ReportFolderFiles(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != ReportFolder::kManifest) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The names a report folder's manifest lists, sorted.
inline std::vector<std::string> ManifestNames(const fs::path& dir) {
  std::vector<std::string> names = ReportFolder::ReadManifest(dir);
  std::sort(names.begin(), names.end());
  return names;
}

/// A fresh, empty folder under the system temp folder, unique to this process and tag.
inline fs::path FreshScratch(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("nudge_tools_test_" + std::to_string(getpid())) / tag;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct RunResult {
  bool started = false;
  bool exited = false;  ///< ended by exit(); exit_code is valid
  int exit_code = -1;
  int signal = 0;          ///< the signal that killed it, when !exited
  bool timed_out = false;  ///< still running at the timeout (then killed with SIGKILL)
  double seconds = 0.0;    ///< wall-clock from start to end (or to the kill)
  long max_rss_kb = 0;     ///< the child's peak resident memory (wait4's ru_maxrss)
  double cpu_seconds = 0.0;  ///< the child's user + system time, its waited-for children's included
  std::string out, err;

  /// "exit 2", "killed by signal 11", "hung (killed after the timeout)".
  std::string Describe() const {
    if (!started) return "could not be started";
    if (timed_out) return "hung (killed after the timeout)";
    if (!exited)
      return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    return "exit " + std::to_string(exit_code);
  }
};

/// A running `nudge`; the destructor kills it if it is still running.
class NudgeProcess {
 public:
  /// Starts nudge with `args` (not including the program name); stdout and stderr go to
  /// files in `scratch`.
  NudgeProcess(const std::vector<std::string>& args, const fs::path& scratch)
      : out_file_(scratch / "stdout.txt"), err_file_(scratch / "stderr.txt") {
    std::vector<std::string> all = {NudgeBinary()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    began_ = std::chrono::steady_clock::now();
    result_.started =
        posix_spawn(&pid_, all[0].c_str(), &actions, nullptr, argv.data(), environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
    if (!result_.started) pid_ = -1;
  }
  ~NudgeProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  NudgeProcess(const NudgeProcess&) = delete;
  NudgeProcess& operator=(const NudgeProcess&) = delete;

  bool Running() const { return pid_ > 0; }
  bool Signal(int signal_number) const { return pid_ > 0 && kill(pid_, signal_number) == 0; }
  /// The process id (-1 when it did not start).
  pid_t Pid() const { return pid_; }

  /// Waits up to timeout_s for the process to end (killing it after that) and returns what
  /// happened. Polls every 5 ms, so `seconds` is good to about that.
  RunResult Wait(double timeout_s) {
    if (pid_ > 0) {
      const auto deadline =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
      int status = 0;
      pid_t done = 0;
      struct rusage usage {};
      while ((done = wait4(pid_, &status, WNOHANG, &usage)) == 0 &&
             std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (done == 0) {
        result_.timed_out = true;
        kill(pid_, SIGKILL);
        wait4(pid_, &status, 0, &usage);
      }
      result_.max_rss_kb = usage.ru_maxrss;
      const auto secs = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
      result_.cpu_seconds = secs(usage.ru_utime) + secs(usage.ru_stime);
      result_.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
      result_.exited = WIFEXITED(status) && !result_.timed_out;
      if (result_.exited) result_.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) result_.signal = WTERMSIG(status);
      pid_ = -1;
    }
    result_.out = ReadFileText(out_file_);
    result_.err = ReadFileText(err_file_);
    return result_;
  }

  /// Seconds since the start.
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
  }

 private:
  fs::path out_file_, err_file_;
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point began_;
  RunResult result_;
};

/// Runs nudge to the end (or the timeout) with outputs captured in `scratch`.
inline RunResult RunNudgeArgs(const std::vector<std::string>& args, const fs::path& scratch,
                              double timeout_s = 120.0) {
  NudgeProcess process(args, scratch);
  return process.Wait(timeout_s);
}

/// Runs nudge with `words` split at spaces (test arguments, paths included, hold none).
inline RunResult RunNudge(const std::string& words, const fs::path& scratch,
                          double timeout_s = 600.0) {
  std::vector<std::string> args;
  std::istringstream in(words);
  for (std::string word; in >> word;) args.push_back(word);
  return RunNudgeArgs(args, scratch, timeout_s);
}

/// Every regular file under `dir` (relative path -> bytes): a folder's exact contents.
inline std::map<std::string, std::string> FolderSnapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(entry.path(), dir).string();
    files[rel] = entry.is_regular_file() ? ReadFileText(entry.path()) : std::string("<folder>");
  }
  return files;
}

/// True when this build of nudge has the subcommand: `nudge SUBCOMMAND --help` exits 0 and
/// prints that command's own usage ("nudge SUBCOMMAND ..."). The exit code alone is not
/// enough: for an unknown word, CLI11 shows the top-level help and exits 0 too.
inline bool NudgeHasCommand(const std::string& subcommand) {
  const fs::path scratch = FreshScratch("has_" + subcommand);
  const RunResult r = RunNudgeArgs({subcommand, "--help"}, scratch, 60.0);
  fs::remove_all(scratch);
  return r.exited && r.exit_code == 0 && (r.out + r.err).find("nudge " + subcommand) != std::string::npos;
}

}  // namespace nudge::test
