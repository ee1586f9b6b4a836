#pragma once
// The exit codes of `nudge`, documented in the README.

namespace nudge::cli {

enum ExitCode : int {
  kExitOk = 0,             ///< valid scene / solved
  kExitNotSolved = 1,      ///< no path within the limits (later subcommands)
  kExitBadInput = 2,       ///< bad scene, mesh or command line
  kExitInvalidStartGoal = 3,  ///< start or goal touches a passive part, or an active one beyond its play
  kExitInternal = 4,       ///< the installation is broken (e.g. mismatched Bullet build)
  kExitInterrupted = 130,  ///< stopped by SIGINT
};

}  // namespace nudge::cli
