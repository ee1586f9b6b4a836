#pragma once
// A time for each configuration of a path, for an animation of it (path.glb, the report
// page's viewer): the robot moves at constant speed, measured as the distance its farthest
// point travels (MotionSweepBound: translation plus its bounding radius times the rotation
// angle; with linear obstacle interpolation the parts' motion relative to it counts too),
// and the whole path plays in kPathPlayTime seconds.
//
// A segment in which nothing moves that the measure sees (the robot standing while the parts
// jump, with teleportation) would take no time and hide the jump: each such segment is a
// pause of kStandingPause seconds (less when there are many, so that they take at most a
// quarter of the play time) and the moving segments share the rest. With no motion at all
// every segment lasts the same.

#include <vector>

#include "core/scene/planner_options.h"
#include "core/space/plan_result.h"

namespace nudge {

inline constexpr double kPathPlayTime = 10.0;   ///< seconds for the whole path
inline constexpr double kStandingPause = 0.25;  ///< seconds for a segment without robot motion

/// Seconds from the start at which the path reaches each configuration: 0 for the first,
/// kPathPlayTime for the last, strictly increasing. Empty for an empty path, {0} for one
/// configuration. robot_radius: the robot's bounding radius about its reference point.
std::vector<double> PathTimes(const Path& path, double robot_radius, ObstacleInterpolation mode);

}  // namespace nudge
