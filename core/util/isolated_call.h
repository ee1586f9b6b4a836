#pragma once
// Runs a piece of work in a forked child process, so that a crash or an endless loop inside
// a third-party parser becomes an answer the caller can turn into an InputError naming the
// file, instead of killing or hanging nudge. assimp 5.2 crashes on some damaged mesh files
// and yaml-cpp 0.7 loops forever on some malformed YAML (both found by the fuzz targets in
// tests/fuzz/); nudge reads every mesh and checks every scene's YAML this way
// (core/scene/mesh_loader.cpp, core/scene/scene_file.cpp).
//
// Contract of RunIsolated:
// - `work` runs in a child created by fork(); what it returns comes back through a pipe
//   (any size: the parent reads while the child writes). The child ends with _exit, so no
//   atexit handler, stdio buffer or leak check of the parent's runs twice.
// - An InputError thrown by `work` is rethrown in the parent with the same file, line, key
//   and message; any other exception becomes std::runtime_error with its what().
// - A child killed by a signal, or exiting without an answer, gives kCrashed with the
//   signal (0 when it exited); a child still running after time_limit_s (times the scale,
//   below) is killed with SIGKILL and gives kTimedOut.
// - Call it from one thread at a time per process while no other thread holds locks the
//   work needs (nudge loads its inputs before it starts threads).
//
// Isolation is process-wide and on by default. The fuzz targets turn it off: they fuzz the
// parsers in their own process, where the fuzzer sees coverage, crashes and hangs.

#include <functional>
#include <string>

#include "core/util/stop_signal.h"

namespace nudge {

struct IsolatedOutcome {
  enum class Status { kFinished, kCrashed, kTimedOut };
  Status status = Status::kFinished;
  std::string result;  ///< what `work` returned (kFinished only)
  int signal = 0;      ///< the signal that ended the child (kCrashed; 0 if it exited)
  int exit_code = 0;   ///< the child's exit code when it exited without an answer
  double time_limit_s = 0.0;  ///< the limit applied, after the scale
};

/// Runs `work` in a child process with a wall-clock limit (see the contract above).
IsolatedOutcome RunIsolated(const std::function<std::string()>& work, double time_limit_s);

/// "Segmentation fault (signal 11)", "exit code 1 without an answer", "no answer within
/// 10 s": how the outcome ended, for error messages (not for kFinished).
std::string DescribeFailure(const IsolatedOutcome& outcome);

/// Whether readers of third-party formats isolate their parsers (default true).
bool ParserIsolationEnabled();
void SetParserIsolation(bool enabled);

/// Multiplies every time limit given to RunIsolated (default 1; tests shorten the limits).
void SetIsolationTimeScale(double scale);

/// While one lives (on the thread that calls RunIsolated), RunIsolated polls `stop` before
/// it forks and at least every 100 ms while it waits for its child; once reached, it kills
/// the child and throws StopRequested. Loading a scene parses every mesh in a child (one
/// fork each: a scene of thousands of parts takes seconds), so this is what makes the
/// loading stop at the command's deadline or on a signal (core/scene/scene_loader.h).
class IsolationStop {
 public:
  explicit IsolationStop(const StopSignal& stop);
  ~IsolationStop();
  IsolationStop(const IsolationStop&) = delete;
  IsolationStop& operator=(const IsolationStop&) = delete;

  /// The stop of the innermost one living on this thread (none: a signal that never stops),
  /// for a reader that works in this process instead of a child (core/scene/binary_stl.h).
  static const StopSignal& Current();

 private:
  StopSignal previous_;
};

}  // namespace nudge
