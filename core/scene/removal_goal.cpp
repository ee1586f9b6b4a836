#include "core/scene/removal_goal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/scene/scene.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

/// Most uniform draws of one Sample.
constexpr int kSampleDraws = 16;

/// min over the box of d.x
double LowestAlong(const Aabb& box, const Eigen::Vector3d& d) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) s += d[i] * (d[i] > 0.0 ? box.min[i] : box.max[i]);
  return s;
}

/// max over the box of d.x
double HighestAlong(const Aabb& box, const Eigen::Vector3d& d) { return -LowestAlong(box, -d); }

std::vector<Aabb> PartBoxes(const Scene& scene) {
  std::vector<Aabb> boxes;
  for (const Part& part : scene.parts) boxes.push_back(part.WorldBounds());
  return boxes;
}

}  // namespace

double RemovalRegion::DefaultMargin(const Aabb& robot_local_box) {
  return 0.1 * robot_local_box.Size().norm();
}

RemovalRegion RemovalRegion::FromScene(const Scene& scene) {
  NUDGE_DEMAND(scene.removal.has_value(), "RemovalRegion::FromScene: the scene has no removal goal");
  return RemovalRegion(*scene.removal, scene.robot.mesh.Bounds(), PartBoxes(scene), scene.bounds.min,
                       scene.bounds.max);
}

RemovalRegion::RemovalRegion(const RemovalGoal& goal, const Aabb& robot_local_box, std::vector<Aabb> part_boxes,
                             const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max)
    : direction_(goal.direction),
      margin_(goal.margin.value_or(DefaultMargin(robot_local_box))),
      robot_local_box_(robot_local_box),
      part_boxes_(std::move(part_boxes)),
      bounds_min_(bounds_min),
      bounds_max_(bounds_max) {
  NUDGE_DEMAND(!robot_local_box_.Empty(), "RemovalRegion: the robot has no triangles");
  if (direction_) {
    NUDGE_DEMAND(std::abs(direction_->norm() - 1.0) < 1e-9, "RemovalRegion: the direction must be a unit vector");
  }
  part_boxes_.erase(std::remove_if(part_boxes_.begin(), part_boxes_.end(), [](const Aabb& b) { return b.Empty(); }),
                    part_boxes_.end());
  for (const Aabb& b : part_boxes_) assembly_box_.Extend(b);
  assembly_extent_ = -std::numeric_limits<double>::infinity();
  if (direction_)
    for (const Aabb& b : part_boxes_) assembly_extent_ = std::max(assembly_extent_, HighestAlong(b, *direction_));
  if (!(margin_ > 0.0)) margin_ = std::numeric_limits<double>::min();
  slack_ = 1e-6 * margin_;
}

Aabb RemovalRegion::RobotBox(const Pose& X_WR) const {
  Aabb box;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local((corner & 1) ? robot_local_box_.max.x() : robot_local_box_.min.x(),
                                (corner & 2) ? robot_local_box_.max.y() : robot_local_box_.min.y(),
                                (corner & 4) ? robot_local_box_.max.z() : robot_local_box_.min.z());
    box.Extend(X_WR * local);
  }
  return box;
}

bool RemovalRegion::InBounds(const Eigen::Vector3d& p) const {
  return (p.array() >= bounds_min_.array()).all() && (p.array() <= bounds_max_.array()).all();
}

bool RemovalRegion::Clear(const Aabb& robot) const {
  if (direction_) return part_boxes_.empty() || LowestAlong(robot, *direction_) >= assembly_extent_ + margin_;
  for (const Aabb& part : part_boxes_) {
    bool apart = false;
    for (int i = 0; i < 3 && !apart; ++i)
      apart = robot.min[i] >= part.max[i] + margin_ || robot.max[i] <= part.min[i] - margin_;
    if (!apart) return false;
  }
  return true;
}

bool RemovalRegion::Contains(const Pose& X_WR) const {
  return InBounds(X_WR.position) && Clear(RobotBox(X_WR));
}

std::optional<Pose> RemovalRegion::Towards(const Pose& X_WR) const {
  if (Contains(X_WR)) return X_WR;
  const Aabb robot = RobotBox(X_WR);
  std::optional<Pose> best;
  double best_travel = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Vector3d& d, double travel) {
    Pose moved = X_WR;
    moved.position += (std::max(travel, 0.0) + slack_) * d;
    if (travel < best_travel && Contains(moved)) {
      best = moved;
      best_travel = travel;
    }
  };
  if (direction_) {
    consider(*direction_, assembly_extent_ + margin_ - LowestAlong(robot, *direction_));
    return best;
  }
  // Past the whole assembly's box along one axis: clear of every part's box.
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    consider(e, assembly_box_.max[i] + margin_ - robot.min[i]);
    consider(-e, robot.max[i] - (assembly_box_.min[i] - margin_));
  }
  return best;
}

std::optional<Pose> RemovalRegion::Sample(Rng& rng, const Eigen::Quaterniond& rotation) const {
  for (int draw = 0; draw < kSampleDraws; ++draw) {
    Pose pose;
    pose.rotation = rotation;
    for (int i = 0; i < 3; ++i) pose.position[i] = rng.Uniform(bounds_min_[i], bounds_max_[i]);
    if (const std::optional<Pose> in = Towards(pose)) return in;
  }
  return std::nullopt;
}

std::optional<Pose> RemovalGoalPose(const Scene& scene, const Eigen::Vector3d& bounds_min,
                                    const Eigen::Vector3d& bounds_max) {
  const RemovalRegion region(*scene.removal, scene.robot.mesh.Bounds(), PartBoxes(scene), bounds_min, bounds_max);
  return region.Towards(scene.robot.start);
}

}  // namespace nudge
