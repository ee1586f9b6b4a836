#pragma once
// A path to a removal goal ends where it first enters the goal region: the raw path of the
// search may wander on inside it (the goal connection aims at a pose of the region, and
// the last node may be further in than needed). TrimAtGoalRegion cuts the path at its first
// configuration k >= 1 whose robot pose lies in the region (core/scene/removal_goal.h), and
// then sets the parts back to the last configuration's offsets there (one more
// configuration, the robot held, when they differ), so the path still ends with the
// offsets the search ended with. The cut is kept only when that last segment is free at
// `resolution` (the rest of the path is unchanged, so a path valid before stays valid).
// Deterministic: no random draws.

#include <cstdint>

#include "core/scene/removal_goal.h"
#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/plan_result.h"

namespace nudge {

struct RegionTrimStats {
  bool trimmed = false;
  std::size_t configurations_removed = 0;
  std::uint64_t motion_checks = 0;
};

/// Cuts `path` at its first configuration in `region` (see the header comment).
RegionTrimStats TrimAtGoalRegion(CollisionChecker& checker, const ConfigSpace& space, const RemovalRegion& region,
                                 Path& path, double resolution);

}  // namespace nudge
