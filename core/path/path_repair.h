#pragma once
// Repair of a path that fails verification at a finer resolution (core/path/path_verifier.h),
// the last step before a path is reported (core/path/path_postprocess.h).
//
// A path valid at the planner's resolution r can still touch a part between two checked
// poses; at r / 10 such a segment fails. Each failing segment i, first contact at fraction
// t with parts C, is repaired by the first of these that works (r_f: the fine resolution):
//   1. with teleportation, when C holds active parts only, a delayed jump. The parts
//      take path[i + 1]'s offsets from t -> 0+ on (CheckMotion checks that jump pose,
//      core/space/interpolation.h), so they can touch the robot at the segment's first poses,
//      before it has left them (seen at a finer resolution only). A waypoint is inserted at
//      fraction s (2, 4, 8, ... times t, at least two fine steps, below 1) with the parts
//      of C still at path[i]'s offsets: they jump further on, where the robot has left.
//      It moves no part further, so it is tried first;
//   2. re-growing offsets, when C holds active parts only: the offsets of those parts on
//      the configurations whose offsets segment i uses (teleportation: path[i + 1];
//      linear: path[i] and path[i + 1]) grow back towards `ceiling`, the offsets the path
//      had before minimisation (and beyond it along its direction, up to the play) by
//      g = r_f, 2 r_f, 4 r_f, ...; the smallest g after which those parts are no longer
//      touched first is kept. With teleportation the parts keeping path[i]'s offsets over
//      the segment (no jump) is the other candidate; of the two that clear the parts, the
//      one with the shorter offsets is kept. Then the segment is checked again;
//   3. a detour, when C holds a passive part or nothing above freed the segment: a
//      waypoint is inserted at the contact, Interpolate(path[i], path[i + 1], t) with the
//      robot's position moved by m along +-x, +-y, +-z for m = r_f, 2 r_f, ..., 64 r_f
//      (inside the bounds), the first for which both new segments are free at r_f.
// Rounds (verify the whole path, repair each failing segment from the last to the first)
// repeat up to `max_rounds`; the path is repaired when a final verification finds no
// defect. Deterministic.

#include <cstddef>
#include <cstdint>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/path/path_verifier.h"
#include "core/space/plan_result.h"
#include "core/util/stop_signal.h"

namespace nudge {

struct RepairOptions {
  int max_rounds = 4;             ///< >= 1
  int max_steps_per_segment = 16; ///< re-grow/detour steps on one segment in one round
  int growth_doublings = 12;      ///< g up to 2^growth_doublings r_f
  int detour_doublings = 6;       ///< m up to 2^detour_doublings r_f
};

struct RepairStats {
  int rounds = 0;
  std::size_t segments_failed = 0;    ///< failing segments (and start) met, over all rounds
  std::size_t segments_repaired = 0;  ///< of them, made free
  std::size_t offsets_regrown = 0;    ///< (configuration, part) offsets grown back
  std::size_t jumps_delayed = 0;      ///< waypoints inserted to delay a jump
  std::size_t waypoints_inserted = 0; ///< detours
  std::uint64_t motion_checks = 0;
  std::uint64_t poses_checked = 0;
  bool repaired = false;              ///< the final verification passed
  PathVerification final_verification;
};

/// Repairs `path` in place at `fine_resolution` (see the header comment). `ceiling` must
/// have as many configurations as `path`, with the same robot poses (the path before
/// minimisation); it is kept parallel to `path` (detours insert into both). Stops early
/// when `stop` is interrupted (then `repaired` reports the last verification); its deadline
/// is not polled here: the repair always runs, and the checker's own stop ends its motion
/// checks at the deadline (a verification so cut short ends the repair).
RepairStats RepairPath(CollisionChecker& checker, const ConfigSpace& space, Path& path,
                       Path& ceiling, double fine_resolution, const RepairOptions& options = {},
                       const StopSignal& stop = {});

}  // namespace nudge
