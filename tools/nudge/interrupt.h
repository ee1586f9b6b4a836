#pragma once
// Ctrl-C (SIGINT) and SIGTERM as a request to stop: while an InterruptHandlers object
// lives, the first such signal sets a flag that the planner's StopCondition (and the
// post-processing) read, so the run ends with status "interrupted" and its report is still
// written. A second signal while the flag is set gets the default action (the process
// dies at once), so a stuck run can always be killed. The command then exits 130
// (kExitInterrupted) for SIGINT and SIGTERM alike (tools/nudge/exit_codes.h says why);
// Signal() tells which one arrived, for a message.
//
// The handler only stores to a lock-free std::atomic<bool> and an
// std::sig_atomic_t, and (for the second signal) calls signal() and raise(), all
// async-signal-safe. One InterruptHandlers at a time; the previous dispositions are
// restored by its destructor.

#include <atomic>
#include <csignal>

namespace nudge::cli {

class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

  /// Set once SIGINT or SIGTERM arrived.
  const std::atomic<bool>& Flag() const;
  bool Interrupted() const { return Flag().load(); }
  /// The signal that set the flag, 0 if none.
  int Signal() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace nudge::cli
