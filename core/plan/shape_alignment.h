#pragma once
// Rotations aligned with the robot's shape (PlannerOptions::shape_aligned_rotations, beyond
// the paper). The assembly-aligned rotations (core/plan/rotation_sampler.h) turn the robot's
// start and goal rotations by quarter turns: they line the robot's *frame* up with the
// world axes. A part whose mesh lies skewed in its own frame (OMPL.app's bugtrap rod lies
// 21 degrees off its frame's x axis, so no quarter turn of it stands the rod upright in the
// trap's exit tube) is lined up with a hole or slot by none of them: the passage admits
// the rod only within a few degrees of the tube's axis, which a uniform rotation hits
// almost never. ShapeAlignment gives the rotation S of the robot's frame that turns its
// mesh's principal axes onto the frame's axes; the planner then adds R S (R the start's
// and the goal's rotation) to the aligned sampler's references, so that the quarter
// turns of the shape's axes are drawn as often as those of the frame's.
//
// The principal axes: the eigenvectors of the covariance of the mesh's surface (each
// triangle's area-weighted second moment, exact for a triangle), about its area centroid.
// An axis is defined where its eigenvalue differs from both others by more than
// kDistinct of the largest eigenvalue:
// - all three defined: S is the rotation among those mapping each principal axis onto a
//   signed frame axis that turns least;
// - one defined (a rod, a disc): S is the least rotation that turns it onto the nearest
//   signed frame axis;
// - none (a sphere, a cube): no S.
// No S either when S turns by less than kAligned (the shape is aligned with its frame
// already, as CAD parts usually are): then the option changes nothing.

#include <optional>

#include <Eigen/Geometry>

#include "core/geometry/triangle_mesh.h"

namespace nudge {

inline constexpr double kShapeAxisDistinct = 0.05;  ///< kDistinct: share of the largest eigenvalue
inline constexpr double kShapeAligned = 0.0175;     ///< kAligned: radians (1 degree)

/// S as above (a unit quaternion, robot frame to robot frame: the robot posed at R S has
/// its shape's axes where R puts the frame's), or nullopt.
std::optional<Eigen::Quaterniond> ShapeAlignment(const TriangleMesh& mesh);

}  // namespace nudge
