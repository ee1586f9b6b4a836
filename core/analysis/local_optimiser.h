#pragma once
// Local optimisation of a path towards a smaller play (the complement of the RRT near the
// minimal play, where the free passage narrows to play - minimal play and the search slows
// down sharply; used by core/solve/min_play_search.h). Starting from a verified path found at a
// larger play, it lowers the objective
//   J(path) = max over configurations j and active parts q of weight_q |offset_jq|
// (weight 1 for one part: its displacement; weight 1 / play_q for all parts: the common
// play scale the path needs) while keeping the path valid:
//   1. the path is densified (segments longer than a quarter of the robot's bounding
//      radius, and at least 20 resolutions, are split; kept only if it still verifies)
//      so that robot moves stay local, then its offsets are minimised
//      (core/path/displacement_minimiser.h);
//   2. a round takes the (part q, configuration) pair that sets J and clamps every offset
//      of q longer than (1 - eta) times that to that length. Then, with a penetration-depth
//      analyser (core/analysis/penetration_analysis.h), robot poses are pushed off the parts along
//      the contact normal: first every configuration in contact by itself is pushed in
//      place (as below, no insertion), so that the walk meets only the contacts between
//      configurations; then the path is checked segment by segment at the fine resolution
//      (resolution / verification_factor); a segment whose end configuration is in
//      contact by itself gets that configuration pushed in place first; at the first pose in contact with active parts
//      only (a passive part or a moved start or goal ends the push: the round fails), a
//      configuration is inserted there (the path is re-densified where it moved; at t = 1
//      the configuration itself, at the jump pose path[i] is moved) and its robot position
//      moved by -(s + resolution / (4 verification_factor)) u, s the exact length the parts
//      touched must move along the unit direction u to clear the robot there
//      (PenetrationDepthAnalyser::ClearingAlong), for the u with the smallest s whose pose
//      is free and inside the bounds among: the binding offset's direction and the depth's
//      escape direction at the binding configuration; per part touched its offset's
//      direction there and on the neighbouring configurations, and the depth's escape
//      direction; the six axis directions. Directions within 60 degrees of the robot's
//      travel there (over the configurations about the segment spanning a quarter of its
//      bounding radius), or of the segment's own direction when that segment is at least
//      that long, are skipped (pushing the robot back along its way only moves the contact a
//      little further on, a push per fine step). With one part touched, its offset at the inserted configuration
//      may also turn to u, same length, the push adding to it. A jump pose that no push
//      clears carries the touched parts' offsets of path[i] on into path[i + 1] (no offset
//      longer than one the path has; the robot at path[i] is clear with them). The segment before the
//      moved pose is checked again, and so on to the end; at most 4 n + 256 configurations
//      (n: after densification). When the push fails, or without an analyser, the older
//      rigid moves: for each run of clamped
//      configurations (alone, then with 1 and 3 neighbours each side, then every interior
//      configuration), the robot's poses there move rigidly:
//      first against the penetration-depth escape direction of
//      q at the binding configuration (the part would escape along u, so the robot moves
//      along -u), then against the offset's own direction,
//      then along +-x, +-y, +-z and by rotations about the world axes through the robot's
//      reference point, each by 1, 2 and 0.5 times the length saved. A move is accepted
//      when every segment it changes is free at the planner's resolution (CheckMotion);
//      the round is accepted when every run found one. Accepted rounds are followed by a
//      new minimisation and let eta grow (x1.5, at most 0.5); a failed round halves eta.
//      It stops when eta times the binding offset is below the tolerance, after
//      max_rounds, or at the stop. Step 2 runs twice from the minimised path of step 1:
//      with the pushes (when there is an analyser), then with the rigid moves alone (each
//      descent reaches local minima the other does not: pushes move single poses against
//      the walls, rigid moves keep runs of poses together); max_rounds is per descent;
//   3. with an analyser, up to 4 run turns (core/analysis/run_turn.h: the run of configurations
//      about the binding one turned about a common pivot and slid against the escape
//      direction, which removes a tilt the robot holds while it passes the part; neither
//      descent can, as both move single poses or rotate runs by tiny angles): each starts
//      from the accepted path with the smallest J so far; when it lowers J by more than
//      the tolerance (times the binding weight), the turned path is minimised, kept, and
//      both descents of step 2 run again from it (their accepted paths kept too); the
//      turns stop at the first that finds no improvement;
//   4. all accepted paths are ranked by J, best first, and the best is re-verified at
//      resolution / verification_factor; if it fails there (a touch between the poses
//      checked at the resolution), the robot is pushed off the
//      touches as in 2 (no clamp); if that fails too, its offsets are grown back
//      where it touches (core/path/path_repair.h, the path itself as the ceiling); if that
//      fails too, the next best accepted path is tried, down to the input itself (which
//      the caller verified).
// Start and goal poses never move. Deterministic: no random draws.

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
  /// Ends the optimisation at its next check, with the best verified path so far; by
  /// default none. (The minimal-play search passes its interrupt without the deadline:
  /// the checker's own stop ends the motion checks there.)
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
