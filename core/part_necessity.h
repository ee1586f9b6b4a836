#pragma once
// Whether an active part must move (issue 5, "Which parts must move"): the part's play is
// set to zero (it becomes passive: it may not move at all) while every other part keeps
// its play, and R trials plan that scene (core/play_level.h). No trial finds a verified
// path: `needed`, with the evidence (trials, their time and iterations: an RRT cannot
// prove that no path exists, so this is evidence, not proof); a path: `not_needed` (proof:
// the path exists with the part fixed).

#include <cstddef>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/play_level.h"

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
  /// play L > 0 (core/min_play_search.h): a path with the part fixed is a path at play L.
  double tested_play = 0.0;
  /// Needed by proof, not by failed trials (then trials is 0): the robot penetrates the
  /// part at its start or goal pose (core/min_play_search.h).
  bool proven = false;
};

/// The necessity test of the part with offset index `slot` (see the header comment);
/// `level_out`, when given, receives the level's outcome (its path when not needed).
PartNecessity TestNecessity(const Scene& scene, std::size_t slot, const PlannerOptions& options,
                            const CheckerFactory& make_checker, const LevelSettings& settings,
                            std::uint64_t stream, LevelOutcome* level_out = nullptr);

/// {"verdict": "needed" | "not_needed", trials, successes, time_s, iterations,
/// trial_time_s, trial_iterations, interrupted, tested_play, proven}.
nlohmann::json ToJson(const PartNecessity& n);

}  // namespace nudge
