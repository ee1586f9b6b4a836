#pragma once
// The exit codes of `nudge`, documented in the README.
//
// Interruption: SIGINT (Ctrl-C) and SIGTERM are both a request to stop
// (tools/nudge/interrupt.h); the command stops within a second, still writes its report
// with status "interrupted", and exits kExitInterrupted = 130 for either signal. The code
// says "interrupted, report written", not which signal: nudge did not die of the signal,
// so the shell convention 128 + signal (143 for SIGTERM) describing a process killed by it
// does not apply. A second signal while stopping kills the process at once with the default
// action (the shell then reports 128 + signal; the report may be missing, but never half-written:
// report files are written to a temporary name and renamed into place).

namespace nudge::cli {

enum ExitCode : int {
  kExitOk = 0,             ///< valid scene / solved
  kExitNotSolved = 1,      ///< no path within the limits (later subcommands)
  kExitBadInput = 2,       ///< bad scene, mesh or command line
  kExitInvalidStartGoal = 3,  ///< start or goal touches a passive part, or an active one beyond its play
  kExitInternal = 4,       ///< the installation is broken (e.g. mismatched Bullet build)
  kExitInterrupted = 130,  ///< stopped by SIGINT or SIGTERM; the report says "interrupted"
};

}  // namespace nudge::cli
