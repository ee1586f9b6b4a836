#pragma once
// `nudge plan`'s quick least displacement (issue 22): per active part, the smallest cap on
// its offsets with which the found path's robot motion still passes, found by bisection
// and re-verified. An upper bound on the least play (another robot path may need less;
// `nudge min-play` searches for that), never called a minimum.
//
// For part q and a cap c, the capped path is the path with every offset of q longer than c
// shortened to length c along its own direction (the other parts and the robot keep
// theirs). The path's own largest displacement d works (c = d is the path itself); a cap
// is accepted when VerifyPath passes at the given resolution. Bisection on c in [0, d]
// keeps the smallest accepted cap and stops when the interval is below the resolution or
// `stop` says so; the answer is then re-verified at the finer resolution, and raised to
// the path's own displacement when it fails there.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/plan_result.h"
#include "core/util/stop_signal.h"

namespace nudge {

struct LeastDisplacement {
  /// The smallest cap found for each offset index; nullopt where the stop came before the
  /// part's bisection ended (the path's own displacement then stands).
  std::vector<std::optional<double>> caps;
  std::uint64_t verifications = 0;  ///< VerifyPath calls
  bool cut_short = false;           ///< `stop` ended it before every part was done
};

/// `path` with every offset of `offset_index` longer than `cap` shortened to `cap`.
Path CapOffsets(const Path& path, std::size_t offset_index, double cap);

/// The caps of the header comment for every active part of `space`, each part on the
/// path as given (the others uncapped). `path` must be valid at `resolution` and at
/// `fine_resolution`; `checker` built from the scene of `space`.
LeastDisplacement FindLeastDisplacements(CollisionChecker& checker, const ConfigSpace& space, const Path& path,
                                         double resolution, double fine_resolution, const StopSignal& stop);

}  // namespace nudge
