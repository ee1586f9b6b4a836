#pragma once
// Local optimisation of a path towards a smaller play (the complement of the RRT near the
// minimal play, where the free passage narrows to play - minimal play and the search slows
// down sharply; used by core/solve/min_play_search.h). Starting from a verified path found at a
// larger play, it lowers the objective
//   J(path) = max over configurations j and active parts q of weight_q |offset_jq|
// (weight 1 for one part: its displacement; weight 1 / play_q for all parts: the common
// play scale the path needs) while keeping the path valid.
//
// Contract: the path is densified and its offsets minimised; then descents that clamp the
// binding offset and move the robot off the parts (pushes, with a penetration-depth
// analyser; rigid moves of runs of poses) and up to 4 run turns (core/analysis/run_turn.h)
// each accept a change only when every segment it changes is free at the resolution. The
// result is the accepted path with the smallest J that passes verification at resolution /
// verification_factor (after a push off the touches, or a repair, when needed), down to the
// input itself (which the caller verified). Stops after max_rounds per descent or on
// the stop. Start and goal poses never move. Deterministic: no random draws. The steps,
// the candidate directions and the order of the descents: docs/algorithms.md, "Local
// optimisation towards a smaller play".

#include <cstdint>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"
#include "core/util/stop_signal.h"

namespace nudge {

struct LocalOptimiserOptions {
  int max_rounds = 200;
  /// Smallest length saved per round, scene units; <= 0: resolution / 100.
  double tolerance = 0.0;
  int verification_factor = 10;
  /// Ends the descents and turns at their next check (every round, run and move), then
  /// at most two accepted paths get the finer verification: the result is the best
  /// verified path so far. By default none. The minimal-play search passes its interrupt
  /// and a deadline of its own, the optimisation's share of the time limit; the checker's
  /// own stop (the run's deadline) ends the motion checks.
  StopSignal stop;
};

struct LocalOptimiserResult {
  Path path;                    ///< verified at the finer resolution (see the header comment)
  double objective_before = 0.0;  ///< J of the input path
  double objective_after = 0.0;   ///< J of `path`
  int rounds = 0;
  int rounds_accepted = 0;
  int robot_moves = 0;          ///< accepted rigid moves of runs of robot poses
  int escape_moves = 0;         ///< of which along the penetration-depth escape direction
  int push_rounds = 0;          ///< rounds accepted by pushing robot poses off the contacts
  int pushes = 0;               ///< robot poses pushed (inserted or moved) by them
  int run_turns = 0;            ///< accepted run turns (core/analysis/run_turn.h)
  std::uint64_t motion_checks = 0;
  bool densified = false;
  bool verified = false;        ///< `path` passed the finer verification
  double time_s = 0.0;
};

/// J of a path (see the header comment); `weights` has one entry per active part.
double PlayObjective(const Path& path, const std::vector<double>& weights);

/// Optimises `path` (valid and verified at resolution / verification_factor for the result
/// to be meaningful). `checker` and `space` must come from the scene the path belongs to;
/// `analyser` (may be null) from a scene with the same active parts in the same order.
LocalOptimiserResult OptimisePlayLocally(CollisionChecker& checker, const ConfigSpace& space,
                                         const Path& path, double resolution,
                                         const std::vector<double>& weights,
                                         PenetrationDepthAnalyser* analyser,
                                         const LocalOptimiserOptions& options = {});

}  // namespace nudge
