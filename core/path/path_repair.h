#pragma once
// Repair of a path that fails verification at a finer resolution (core/path/path_verifier.h),
// the last step before a path is reported (core/path/path_postprocess.h).
//
// A path valid at the planner's resolution r can still touch a part between two checked
// poses; at r / 10 such a segment fails. Each failing segment is repaired by the first of
// three moves that works: a delayed jump of the parts (teleportation, active parts only),
// offsets re-grown towards `ceiling` (the offsets before minimisation, up to the play), or
// a detour of the robot around the contact (the steps: docs/algorithms.md, "Path repair").
//
// Contract: rounds (verify the whole path, repair each failing segment from the last to the
// first) repeat up to `max_rounds`; the path is repaired when a final verification finds no
// defect. No offset grows beyond its play, and a detour stays inside the bounds.
// Deterministic.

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
