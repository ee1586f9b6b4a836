#pragma once
// A removal goal (`goal: {remove: ...}` in a scene): instead of one goal pose, the robot
// is to be taken out of the assembly, to any pose of a goal region.
//
//   remove: {}                      the robot's box is clear of every part's box: on some
//                                   axis the gap between the two boxes is at least the margin
//   remove: {direction: [0, 0, 1]}  the robot's box lies beyond the whole assembly along the
//                                   direction d: min over the robot's box of d.x is at least
//                                   the max over every part's box of d.x plus the margin
//
// The boxes: each part's world box at rest (its pose, no offset: a configuration in the
// region with every offset zero touches no part), and a box holding the robot at a pose:
// the world box of its local box's eight corners (so a pose found inside the region truly
// is: the true robot lies inside that box). The margin defaults to a tenth of the diagonal
// of the robot's local box. The region is limited to the scene's bounds (the robot's
// reference point must lie inside them).
//
// RemovalRegion answers the planner's three questions (core/plan/rrt_planner.h): is a pose
// in the region (Contains), which pose of the region is near this one (Towards: the pose
// moved by the shortest translation along the direction, or for `remove: {}` along one of
// the six axis directions, that takes it into the region, inside the bounds), and a pose
// drawn from the region (Sample). Nothing here is tuned to a scene; everything is a
// function of the boxes, the bounds and the margin.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"
#include "core/util/rng.h"

namespace nudge {

struct Scene;

/// `goal: {remove: ...}` as the scene gave it.
struct RemovalGoal {
  std::optional<Eigen::Vector3d> direction;  ///< unit length; none: `remove: {}`
  std::optional<double> margin;              ///< > 0, scene units; none: the default
  std::optional<int> line;                   ///< the `remove` key's line in the scene file
};

class RemovalRegion {
 public:
  /// The region of scene.removal (which must be set) within scene.bounds.
  static RemovalRegion FromScene(const Scene& scene);
  /// The region of `goal` for a robot of this local box among parts with these world boxes,
  /// within the bounds [bounds_min, bounds_max] of the reference point.
  RemovalRegion(const RemovalGoal& goal, const Aabb& robot_local_box, std::vector<Aabb> part_boxes,
                const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max);

  /// The margin's default: a tenth of the diagonal of the robot's local box.
  static double DefaultMargin(const Aabb& robot_local_box);

  /// The robot's reference point within the bounds and its box clear as the header says.
  bool Contains(const Pose& X_WR) const;
  /// A pose of the region reached from X_WR by the shortest translation along the
  /// direction (or one of the six axis directions), rotation held; X_WR itself when it is in
  /// the region; none when every such translation leaves the bounds.
  std::optional<Pose> Towards(const Pose& X_WR) const;
  /// A pose of the region with this rotation: a position uniform in the bounds, taken
  /// Towards the region when outside it (up to 16 draws); none when no draw reached it.
  std::optional<Pose> Sample(Rng& rng, const Eigen::Quaterniond& rotation) const;

  double Margin() const { return margin_; }
  /// The union of the parts' boxes at rest (what the region is clear of).
  const Aabb& AssemblyBox() const { return assembly_box_; }
  /// With a direction d: the least d.x of the robot's box in the region (the parts' highest
  /// d.x plus the margin), the plane the pictures draw as the region's boundary.
  double BoundaryAlong() const { return assembly_extent_ + margin_; }
  const std::optional<Eigen::Vector3d>& Direction() const { return direction_; }

 private:
  /// The box holding the robot at X_WR (the world box of its local box's corners).
  Aabb RobotBox(const Pose& X_WR) const;
  bool InBounds(const Eigen::Vector3d& p) const;
  bool Clear(const Aabb& robot) const;

  std::optional<Eigen::Vector3d> direction_;
  double margin_ = 0.0;
  Aabb robot_local_box_;
  std::vector<Aabb> part_boxes_;
  Aabb assembly_box_;   ///< the union of part_boxes_
  double assembly_extent_ = 0.0;  ///< with a direction d: max of d.x over the part boxes
  double slack_ = 0.0;  ///< added to every translation so that it lands inside, not on, the edge
  Eigen::Vector3d bounds_min_, bounds_max_;
};

/// The pose of the region nearest the start (RemovalRegion::Towards of the start) for a
/// scene whose bounds are not fixed yet: the scene reader's `robot.goal` for a removal goal
/// (then the default bounds hold it). None when the start cannot be moved into the region.
std::optional<Pose> RemovalGoalPose(const Scene& scene, const Eigen::Vector3d& bounds_min,
                                    const Eigen::Vector3d& bounds_max);

}  // namespace nudge
