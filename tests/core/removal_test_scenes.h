#pragma once
// A scene for the removal-goal tests (core/scene/removal_goal.h), small enough to check by
// hand: the robot, the cube [-1, 1]^3, sits at the origin in a cup (one passive part: a
// floor and four walls, outside [-2.5, 2.5]^2 x [-2.5, 1.5], the hole [-1.5, 1.5]^2 open at
// the top above z = -1.5). An active lid, x in [0, 2.5], y in [-2.5, 2.5], z in [1.5, 2],
// covers half the opening: the free part of the opening, x in [-1.5, 0], is 1.5 wide, so the
// cube (2 wide) comes out only with the lid moved by at least 0.5 (along +x). Optional far
// parts: boxes [-0.5, 0.5]^3 about (40, 10 k - 20, 0), far from every path out of the cup.

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/removal_goal.h"
#include "core/scene/scene.h"
#include "tests/core/planner_test_scenes.h"

namespace nudge::removal_testing {

inline TriangleMesh CupMesh() {
  using planner_testing::Box;
  TriangleMesh cup = Box({2.5, 2.5, 0.5}, {0, 0, -2});  // floor, z in [-2.5, -1.5]
  cup.Append(Box({0.5, 2.5, 1.5}, {2, 0, 0}));          // walls, z in [-1.5, 1.5]
  cup.Append(Box({0.5, 2.5, 1.5}, {-2, 0, 0}));
  cup.Append(Box({1.5, 0.5, 1.5}, {0, 2, 0}));
  cup.Append(Box({1.5, 0.5, 1.5}, {0, -2, 0}));
  return cup;
}

/// The cup scene with a removal goal along `direction` (none: `remove: {}`), the lid's play
/// `lid_play`, `far_parts` far boxes with play `far_play`; bounds [-8, 8]^2 x [-6, 8] (the far
/// parts' column at x = 40 widens them to x 42).
inline Scene CupScene(std::optional<Eigen::Vector3d> direction, double lid_play = 1.5, int far_parts = 0,
                      double far_play = 1.0) {
  std::vector<Part> parts;
  Part cup;
  cup.name = "cup";
  cup.mesh = CupMesh();
  parts.push_back(std::move(cup));
  parts.push_back(planner_testing::BoxPart("lid", {1.25, 2.5, 0.25}, {1.25, 0, 1.75}, lid_play));
  for (int k = 0; k < far_parts; ++k)
    parts.push_back(planner_testing::BoxPart("far-" + std::to_string(k), {0.5, 0.5, 0.5},
                                             {40, 10.0 * k - 20, 0}, far_play));
  Scene scene = planner_testing::CubeScene(planner_testing::At(0, 0, 0), planner_testing::At(0, 0, 0),
                                           std::move(parts), {-8, -8, -6}, {far_parts > 0 ? 42.0 : 8.0, 8.0, 8.0});
  if (far_parts > 0) {
    scene.bounds.min.y() = -21;
    scene.bounds.max.y() = std::max(8.0, 10.0 * far_parts - 19);
  }
  RemovalGoal goal;
  goal.direction = direction;
  scene.removal = goal;
  scene.robot.goal = *RemovalGoalPose(scene, scene.bounds.min, scene.bounds.max);
  return scene;
}

}  // namespace nudge::removal_testing
