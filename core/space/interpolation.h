#pragma once
// Interpolation between two configurations, and how finely a motion must be sampled.
//
// The robot moves linearly in position and spherically (slerp) in rotation. Active-part
// offsets either jump to the target at the first step (teleportation, the paper's eq. 4:
// h(c0, c1, 0) = c0, h(c0, c1, x) = c1 for x > 0) or move linearly (eq. 3).
//
// The jump pose. With teleportation the offsets are b's for every t > 0, so the poses of a
// motion a -> b include, as t -> 0+, the robot still at a's pose with b's offsets
// (JumpPose). It is no pose t = k / n of the discretisation, so whoever checks a motion
// discretely must check it on its own (CollisionChecker::CheckMotion does, first, when
// HasJumpPose says it differs from a and from the pose t = 1 of a standing robot).

#include <cstdint>

#include "core/space/configuration.h"
#include "core/scene/planner_options.h"

namespace nudge {

/// The most poses one motion is ever checked at (MotionSteps above it is "too many").
/// A pose query costs about 1 to 10 us, so a motion of 1e8 poses takes minutes to hours,
/// and a search makes thousands of motions: no run at a finer resolution can finish,
/// while the bundled scenes' longest motions need about 1e4 poses at the default
/// resolution and 1e5 at the 10x finer re-verification. Far below 2^31, so that a count
/// fits an int where older code keeps one, and below 2^53, so that t = k / n is exact.
/// core/analysis/motion_limits.h refuses, up front, a resolution at which some motion of the
/// scene would need more; CollisionChecker::CheckMotion never calls such a motion free.
inline constexpr std::int64_t kMaxMotionPoses = 100'000'000;

/// The configuration a fraction t in [0, 1] along the motion from a to b.
/// a and b must have the same number of offsets.
Configuration Interpolate(const Configuration& a, const Configuration& b, double t,
                          ObstacleInterpolation mode);

/// The limit of Interpolate(a, b, t, kTeleport) as t -> 0+: a's robot pose with b's offsets.
Configuration JumpPose(const Configuration& a, const Configuration& b);

/// Whether the motion a -> b under `mode` has a jump pose that no pose t = k / n, k >= 1,
/// equals: teleportation, the offsets differ and the robot pose differs (value for value).
bool HasJumpPose(const Configuration& a, const Configuration& b, ObstacleInterpolation mode);

/// The largest distance any point of the robot travels from a to b, bounded by
/// |translation| + robot_radius * rotation angle (robot_radius: the robot's bounding radius
/// about its reference point). With linear obstacle interpolation the relative motion of
/// each active part counts as well (the largest offset change is added), since what matters
/// for a missed contact is how far robot and part move relative to each other.
double MotionSweepBound(const Configuration& a, const Configuration& b, double robot_radius,
                        ObstacleInterpolation mode);

/// ceil(sweep / resolution), at least 1, computed in double: a count above kMaxMotionPoses
/// (an infinite or NaN ratio included) is kMaxMotionPoses + 1, so that it never wraps
/// (a cast of 1e10 to int is undefined, in practice INT_MIN, once taken as one step) and
/// always compares as over the limit.
std::int64_t StepsFor(double sweep, double resolution);

/// Number of equal steps from a to b so that between two checked configurations no point of
/// the robot moves (relative to any part) more than `resolution`; at least 1. Above
/// kMaxMotionPoses: kMaxMotionPoses + 1 (StepsFor), which no caller may sample.
std::int64_t MotionSteps(const Configuration& a, const Configuration& b, double robot_radius,
                         double resolution, ObstacleInterpolation mode);

}  // namespace nudge
