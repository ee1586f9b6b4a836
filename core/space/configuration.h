#pragma once
// A point of the planner's configuration space: the robot's pose plus one translation
// offset per active part (in the order of Scene::ActivePartIndices()), each inside the
// ball of radius play about the part's original pose.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace nudge {

struct Configuration {
  Pose robot;                                ///< X_WR
  std::vector<Eigen::Vector3d> offsets;      ///< world-frame displacement of each active part
};

}  // namespace nudge
