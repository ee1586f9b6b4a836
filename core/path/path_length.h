#pragma once
// The length of a path as the shortcut step measures it: the sum over segments of
// ConfigSpace::RobotDistance (the robot's share of the metric, eq. 2: translation plus the
// arc its bounding radius travels under the rotation). Active-part offsets do not count:
// shortening the robot's motion is the goal; offsets are minimised separately
// (core/path/displacement_minimiser.h).

#include "core/space/config_space.h"
#include "core/space/plan_result.h"

namespace nudge {

/// Sum of RobotDistance(path[i], path[i + 1]); 0 for fewer than two configurations.
double RobotPathLength(const ConfigSpace& space, const Path& path);

}  // namespace nudge
