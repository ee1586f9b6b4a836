#pragma once
// The verdict of a part's necessity test (core/solve/part_necessity.h runs the test): whether
// the part must move, with the evidence. Apart from the test so that the plan report
// (core/analysis/plan_report.h), which carries the verdicts, does not depend on the play levels
// that run the test (they run the solve that makes the report).

#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

namespace nudge {

struct PartNecessity {
  bool needed = false;
  int trials = 0;             ///< trials run (all R when needed)
  int successes = 0;
  double time_s = 0.0;        ///< of all trials
  std::uint64_t iterations = 0;
  double trial_time_s = 0.0;  ///< the search budget per trial (0: none)
  std::optional<std::uint64_t> trial_iterations;
  bool interrupted = false;   ///< stopped before the verdict was complete (then not trusted)
  /// The run's deadline ended the trials before the verdict was complete (not trusted
  /// either: Complete() is false).
  bool out_of_time = false;
  bool Complete() const { return !interrupted && !out_of_time; }
  /// The part's play in the trials that are the evidence: 0 for the test proper; a
  /// min-play search may instead give the failed level of its bisection with the largest
  /// play L > 0 (core/solve/min_play_search.h): a path with the part fixed is a path at play L.
  double tested_play = 0.0;
  /// Needed by proof, not by failed trials (then trials is 0): the robot penetrates the
  /// part at its start or goal pose (core/solve/min_play_search.h).
  bool proven = false;
  /// Not needed by a path found before the test (then trials is 0): one along which the
  /// part never moved, verified again with the part fixed (core/solve/min_play_search.h).
  bool from_earlier_path = false;
};

/// {"verdict": "needed" | "not_needed", trials, successes, time_s, iterations,
/// trial_time_s, trial_iterations, interrupted, out_of_time, tested_play, proven,
/// from_earlier_path}.
nlohmann::json ToJson(const PartNecessity& n);

}  // namespace nudge
