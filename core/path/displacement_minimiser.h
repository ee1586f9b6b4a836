#pragma once
// Displacement minimisation (after shortcutting, core/path/path_postprocess.h): shrinks each
// active part's offset at each configuration of a valid path as far as the path stays
// valid, so that the displacement reported is what this path needs, not what the sampler
// happened to pick. A part whose offsets all shrink to zero was not needed by the path.
//
// Contract: each offset is tried at zero, then shrunk per axis and as a whole by bisection
// (and, in the first pass, from other valid starting points); bisection stops when the
// bracket is below `tolerance` in scene units and the valid end is kept, so every accepted
// change keeps the path valid at `resolution` (as core/path/path_verifier.h checks it,
// re-checked only where the change can matter). Passes over the whole path repeat until
// one changes no offset by more than the tolerance, or `max_passes` ran. The result is a
// local minimum of these moves: exact (to the tolerance) when what limits a part is one
// constraint along an axis or along the offset's own direction, an upper bound on what the
// path needs otherwise. Deterministic: no random draws. The moves in order and which
// segments a change re-checks: docs/algorithms.md, "Displacement minimisation".

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/plan_result.h"
#include "core/util/work_budget.h"

namespace nudge {

struct MinimiserOptions {
  int max_passes = 4;       ///< >= 1
  bool seeds = true;        ///< step 4
  /// Bisection bracket, scene units; <= 0: resolution / 20.
  double tolerance = 0.0;
};

struct MinimiserStats {
  int passes = 0;
  std::uint64_t evaluations = 0;     ///< candidate offsets checked
  std::uint64_t motion_checks = 0;   ///< segment re-checks (CheckMotion or per-part)
  std::uint64_t poses_checked = 0;   ///< collision queries made by them
  std::size_t offsets_zeroed = 0;    ///< (configuration, part) offsets set to exactly 0
  std::size_t offsets_shrunk = 0;    ///< offsets made shorter but not 0 (counted once per pass)
  double tolerance = 0.0;            ///< the tolerance used
};

/// Minimises the offsets of `path` in place (see the header comment). `path` must be
/// valid at `resolution` (core/path/path_verifier.h) for the result to be; only offsets change,
/// never the robot's poses or the number of configurations. Stops early, leaving a valid
/// path, when `budget` is exhausted, its stop interrupted included (asked before each
/// (configuration, part), with this call's motion checks); offsets not reached by then keep
/// their values, so the displacements are then upper bounds of what the path needs.
MinimiserStats MinimiseDisplacements(CollisionChecker& checker, const ConfigSpace& space,
                                     Path& path, double resolution,
                                     const MinimiserOptions& options = {},
                                     const WorkBudget& budget = WorkBudget());

}  // namespace nudge
