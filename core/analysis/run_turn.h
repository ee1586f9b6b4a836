#pragma once
// The run turn: a move of the local optimisation (core/analysis/local_optimiser.h) that turns a
// whole run of configurations about a common axis, for a robot that holds a tilt while it
// passes a part. Translating single poses cannot remove such a tilt: what the part must
// move is set by the robot's extent across the contact, which only a turn narrows.
//
// Given a path and the weights of J (core/analysis/local_optimiser.h: J = max over configurations
// and active parts q of weights[q] |offset|), the move works on the binding pair (part q,
// configuration b) that sets J (the first one found, in path order, then part order):
//   - the escape direction e: the unit direction of q's offset at b (the part escapes
//     along e; the robot slides against it);
//   - the run: the consecutive configurations about b where q's offset is not zero, start
//     and goal excluded, widened by `widen` configurations either side (0, then 1, then 3,
//     a wider run only when the narrower one found no improvement); the window: the run
//     plus one configuration either side (these two keep their robot poses). When J outside
//     what the window may change (q's offsets at the window's configurations after its
//     first) is not below J, there is nothing to gain and the width is skipped;
//   - the pivot: the robot's reference point at b; the travel t: the robot's displacement
//     from the window's first to its last configuration; the turn axes, in this order:
//     t' x e (t' = t made perpendicular to e: the robot's tilt relative to the contact
//     normal along its way), t' (a turn about the travel) and e;
//   - three ways to turn the run by a rotation R about the pivot: laid along the robot's
//     own axis nearest t (every run pose gets b's orientation, its position projected onto
//     the line through the pivot along that axis: the robot extruded along itself, as a
//     prism passes a slot), laid along t (the same with the line along t), or rigidly as it
//     is (positions and orientations turned about the pivot: a path crossing obliquely
//     straightens; only at the narrowest width, the run as it is). The laid-out runs then
//     turn by R as a whole too;
//   - after the turn, the run slides by -lambda e (lambda in scene units, common to the run).
// For a candidate (R, lambda) the run's robot poses change, and q's offset at each window
// configuration after the first becomes (s + margin) e (0 when s = 0), s the largest exact
// clearing length along e (PenetrationDepthAnalyser::ClearingAlong, from a zero offset) over
// the robot poses of the segments that use that offset (with teleportation the segment
// before, its start pose, that of the jump pose, included; with linear interpolation both
// neighbouring segments), margin = resolution / 40. The poses are first those 4
// resolutions apart; when the check below then finds q alone touched on a segment, that
// offset is computed again from the poses at the resolution itself (once per
// configuration). The candidate is feasible when every changed configuration satisfies
// the space (bounds, plays: s must stay below q's play) and every segment of the window
// (and with linear interpolation the one after it) is free at the resolution
// (CheckMotion): robot poses, parts and walls all checked. Its value is J of the changed
// path.
// Search, for each width and way: for a given R, lambda starts where the last kept
// candidate had it (0 at first) and grows in doubling steps of resolution / 20 while
// feasible, or, if the start is not, shrinks (the robot moves towards the part) until
// feasible, with steps up to twice the binding offset's length plus the resolution, then
// bisects between the last feasible and the first infeasible value to resolution / 20:
// the robot slides against e until something stops it. R is found by a pattern search
// from the identity over the three axes, both signs, with the step starting at the angle
// that moves the robot's farthest point by the binding offset's length (|offset| /
// bounding radius, at most 0.5 rad), halving when no turn improves, down to resolution /
// (8 bounding radius), at most `max_evaluations` candidates per way; each improving turn
// is kept and the search goes on from it. The rigid way must improve on J (and on the
// best so far) from its first candidate; the laid-out ways start from their own first
// feasible candidate. The best candidate over all widths and ways is applied when it
// lowers J by more than `tolerance` (scene units) times the binding part's weight. Start
// and goal robot poses never move. Nothing is tuned to a scene: axes, angles and lengths
// come from the path, the contact and the robot's size. Deterministic: no random draws.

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
