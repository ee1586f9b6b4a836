#pragma once
// How a planning run, or a step of a command, ended: the status every stage reports
// (core/space/plan_result.h carries it with the path; core/util/stop_signal.h stops with it).

#include <optional>
#include <string>

namespace nudge {

enum class PlanStatus {
  kSolved,
  kTimeout,        ///< the time limit or the iteration limit ran out
  kInvalidStart,   ///< the start touches a passive part, or an active part beyond its play
  kInvalidGoal,
  kInterrupted,    ///< stopped from outside (Ctrl-C, SIGTERM)
  kNodeLimit,      ///< the tree reached the node limit
  /// The search found a path but it did not pass the final verification at the finer
  /// resolution (core/path/path_postprocess.h), or was not post-processed: not solved. The
  /// search itself never returns it; post-processing does (FinalStatus()).
  kUnverified,
};

/// The report's spelling: "solved", "timeout", "invalid_start", "invalid_goal",
/// "interrupted", "node_limit", "unverified". The one place a status becomes text (JSON,
/// HTML, the command's summary); code compares the enum.
std::string ToString(PlanStatus status);
/// The status spelled `text` by ToString, or nullopt for any other text (reading a
/// status back from a file written by ToString).
std::optional<PlanStatus> PlanStatusFromString(const std::string& text);

}  // namespace nudge
