#pragma once
// Helpers of the planner tests (extend, rrt_planner, planner): box scenes small enough to
// check by hand, the bundled scenes with their README ground truth, and a path checker
// that re-checks every segment with CheckMotion in path order and has the path judged
// independently by FCL at 10x the resolution (tests/support/fcl_path_judge.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/space/plan_result.h"
#include "core/scene/scene.h"
#include "tests/support/judged_path.h"
#include "tools/bench/expected_outcome.h"

namespace nudge::planner_testing {

/// Axis-aligned box [centre - half, centre + half], 12 outward-wound triangles (closed).
inline TriangleMesh Box(const Eigen::Vector3d& half,
                        const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + Eigen::Vector3d((i & 1) ? half.x() : -half.x(),
                                                  (i & 2) ? half.y() : -half.y(),
                                                  (i & 4) ? half.z() : -half.z()));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {0, 1, 4}, {1, 5, 4}, {0, 4, 2}, {2, 4, 6},
                 {1, 3, 5}, {3, 7, 5}, {2, 6, 3}, {3, 6, 7}, {4, 5, 6}, {5, 7, 6}};
  return m;
}

inline Pose At(double x, double y, double z) {
  Pose p;
  p.position = Eigen::Vector3d(x, y, z);
  return p;
}

/// A part of the scene: a box of half extents `half` centred at `centre` (mesh in world
/// coordinates, part pose identity), active when play > 0.
inline Part BoxPart(const std::string& name, const Eigen::Vector3d& half,
                    const Eigen::Vector3d& centre, double play = 0.0) {
  Part p;
  p.name = name;
  p.mesh = Box(half, centre);
  p.play = play;
  return p;
}

/// The robot: the cube [-1, 1]^3 about its reference point, from `start` to `goal`; the
/// bounds are given.
inline Scene CubeScene(const Pose& start, const Pose& goal, std::vector<Part> parts,
                       const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max) {
  Scene s;
  s.name = "cube-test";
  s.robot.name = "cube";
  s.robot.mesh = Box(Eigen::Vector3d::Ones());
  s.robot.start = start;
  s.robot.goal = goal;
  s.parts = std::move(parts);
  s.bounds.min = bounds_min;
  s.bounds.max = bounds_max;
  s.bounds.from_file = true;
  return s;
}

/// A cube that must cross a gate: a passive wall at z in [-0.5, 0.5] with a square hole
/// [-1.5, 1.5]^2, and an active tab in the hole (x in [0.5, 1.5], the hole's whole y and z)
/// intruding 1 from the +x side: the cube (2 wide, clearance 0.5 per side) needs the tab
/// moved by at least 0.5 (against the -x side of the hole). Start z = -4, goal z = 4,
/// bounds x, y in [-0.4, 0.4] (the cube stays inside the hole's footprint... and cannot
/// go around the wall), z in [-5, 5].
inline Scene GateScene(double tab_play = 1.5) {
  std::vector<Part> parts;
  // The wall as four boxes around the hole.
  parts.push_back(BoxPart("wall-px", {4.25, 6.0, 0.5}, {5.75, 0.0, 0.0}));
  parts.push_back(BoxPart("wall-nx", {4.25, 6.0, 0.5}, {-5.75, 0.0, 0.0}));
  parts.push_back(BoxPart("wall-py", {1.5, 4.25, 0.5}, {0.0, 5.75, 0.0}));
  parts.push_back(BoxPart("wall-ny", {1.5, 4.25, 0.5}, {0.0, -5.75, 0.0}));
  parts.push_back(BoxPart("tab", {0.5, 1.5, 0.5}, {1.0, 0.0, 0.0}, tab_play));
  return CubeScene(At(0, 0, -4), At(0, 0, 4), std::move(parts), {-0.4, -0.4, -5}, {0.4, 0.4, 5});
}

// The ground truth of a bundled scene's README (tools/bench/expected_outcome.h).
using nudge::ExpectedPart;
using nudge::ReadExpectedOutcome;

inline std::filesystem::path ModelsDir() { return std::filesystem::path(NUDGE_SOURCE_DIR) / "models"; }

/// The bundled scene names (folders of models/ with a scene.yaml), sorted.
inline std::vector<std::string> BundledScenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(ModelsDir()))
    if (e.is_directory() && std::filesystem::exists(e.path() / "scene.yaml"))
      out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Checks a path as the planner promises it: start and goal robot poses, every
/// configuration in the space, every segment free when re-checked by CheckMotion in path
/// order, and every pose free for the FCL judge at 10x the resolution. Records gtest
/// failures naming the segment.
inline void ExpectValidPath(const Path& path, const Scene& scene, const ConfigSpace& space,
                            CollisionChecker& checker, double resolution) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front().robot.position, scene.robot.start.position);
  EXPECT_EQ(path.front().robot.rotation.coeffs(), scene.robot.start.rotation.coeffs());
  EXPECT_EQ(path.back().robot.position, scene.robot.goal.position);
  EXPECT_EQ(path.back().robot.rotation.coeffs(), scene.robot.goal.rotation.coeffs());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_TRUE(space.Satisfies(path[i])) << "configuration " << i;
  EXPECT_FALSE(checker.InCollision(path.front()));
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const MotionCheck check =
        checker.CheckMotion(path[i], path[i + 1], space.InterpolationMode(), resolution);
    EXPECT_TRUE(check.free) << "segment " << i << " of " << path.size() - 1
                            << " collides at t = " << check.contact_fraction;
  }
  judge::ExpectJudgedFree(path, scene, space.InterpolationMode(), resolution, checker.ContactTolerance());
}

/// Largest |offset| of active part `offset_index` over the path's configurations.
inline double MaxDisplacement(const Path& path, std::size_t offset_index) {
  double m = 0.0;
  for (const Configuration& q : path) m = std::max(m, q.offsets.at(offset_index).norm());
  return m;
}

}  // namespace nudge::planner_testing
