#pragma once
// The run turn: a move of the local optimisation (core/analysis/local_optimiser.h) that turns a
// whole run of configurations about a common axis, for a robot that holds a tilt while it
// passes a part. Translating single poses cannot remove such a tilt: what the part must
// move is set by the robot's extent across the contact, which only a turn narrows.
//
// Contract: on the binding pair (part q, configuration b) that sets J (J as in
// core/analysis/local_optimiser.h: max over configurations and active parts q of
// weights[q] |offset|), it turns the run of configurations about b where q moves, about the
// robot's reference point at b, and slides it against q's escape direction; q's offsets in
// the window become exact clearing lengths (PenetrationDepthAnalyser::ClearingAlong) plus a
// margin. A candidate counts only when every changed configuration satisfies the space
// (bounds, plays) and every segment of the window is free at the resolution (CheckMotion);
// the best is applied only when it lowers J by more than `tolerance` (scene units) times
// the binding part's weight. Start and goal robot poses never move. Nothing is tuned to a
// scene: axes, angles and lengths come from the path, the contact and the robot's size.
// Deterministic: no random draws. The run and its window, the turn axes, the three ways to
// turn and the search over (R, lambda): docs/algorithms.md, "The run turn".

#include <cstdint>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"
#include "core/util/stop_signal.h"

namespace nudge {

struct RunTurnResult {
  bool improved = false;       ///< `path` changed and its J dropped by more than the tolerance
  /// J before and after (both 0 when no width could be set up: no binding run found).
  double objective_before = 0.0;
  double objective_after = 0.0;
  double angle_rad = 0.0;      ///< of the turn kept (0 when none)
  double slide = 0.0;          ///< lambda kept
  int way = 0;                 ///< of the turn kept: 0 rigid, 1 along the robot's axis, 2 along the travel
  int widen = 0;               ///< configurations added to the run either side, of the turn kept
  int evaluations = 0;         ///< candidates (R, lambda) evaluated
  std::uint64_t motion_checks = 0;
  std::uint64_t clearing_queries = 0;
};

/// Applies the best run turn to `path` when it lowers J by more than `tolerance` (scene
/// units) times the binding part's weight (see the header comment); otherwise `path` is
/// unchanged.
/// `path` must be valid at `resolution` for the result to be. `analyser` comes from a scene
/// with the same active parts in the same order as `space`. `max_evaluations` bounds the
/// candidates evaluated per way of turning. When `stop` is reached, it stops
/// at the next candidate (the slide of the candidate in hand runs to its end: a few dozen
/// window checks) and leaves `path` unchanged.
RunTurnResult TurnBindingRun(CollisionChecker& checker, const ConfigSpace& space,
                             PenetrationDepthAnalyser& analyser, Path& path, double resolution,
                             const std::vector<double>& weights, double tolerance,
                             int max_evaluations = 400, const StopSignal& stop = {});

}  // namespace nudge
