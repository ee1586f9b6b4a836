// The judge of planned paths (tests/support/fcl_path_judge.h) must be able to fail: on
// hand-made paths whose answer is known by construction it finds the contact (through a
// wall, touching, via an active part's offset, at a teleportation jump pose, by solid
// containment, along a rotation) and names the part and where, it passes the free paths
// beside them, and it refuses to judge what it cannot walk instead of passing it.

#include "tests/support/fcl_path_judge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "core/scene/mesh_loader.h"
#include "tests/core/planner_test_scenes.h"

namespace nudge::judge {
namespace {

using planner_testing::At;
using planner_testing::Box;
using planner_testing::BoxPart;
using planner_testing::GateScene;
using Vec = Eigen::Vector3d;

constexpr ObstacleInterpolation kTeleport = ObstacleInterpolation::kTeleport;
constexpr ObstacleInterpolation kLinear = ObstacleInterpolation::kLinear;

Configuration Config(const Pose& robot, std::vector<Vec> offsets = {}) {
  Configuration c;
  c.robot = robot;
  c.offsets = std::move(offsets);
  return c;
}

Pose Turned(double x, double y, double z, double angle_rad) {
  Pose p = At(x, y, z);
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Vec::UnitZ()));
  return p;
}

/// A scene of a robot mesh and parts, in no particular bounds (the judge does not use them).
Scene MakeScene(const TriangleMesh& robot, std::vector<Part> parts, const Pose& start = {}, const Pose& goal = {}) {
  Scene s;
  s.name = "judge-test";
  s.robot.name = "robot";
  s.robot.mesh = robot;
  s.robot.start = start;
  s.robot.goal = goal;
  s.parts = std::move(parts);
  return s;
}

/// Issue 18's slab: a passive 60 x 60 x 1 slab across the whole bounds, a unit cube robot
/// from z = -5 to z = 5. No path exists; a planner whose step count overflowed said
/// "solved" with the two-row path straight through it.
Scene SlabScene() {
  std::vector<Part> parts;
  parts.push_back(BoxPart("slab", {30, 30, 0.5}, Vec::Zero()));
  return MakeScene(Box(Vec::Constant(0.5)), std::move(parts), At(0, 0, -5), At(0, 0, 5));
}

TEST(FclPathJudge, TheTwoRowPathThroughTheSlabFailsWhereTheCubeMeetsIt) {
  const Scene scene = SlabScene();
  const FclPathJudge judge(scene);
  const Path through = {Config(scene.robot.start), Config(scene.robot.goal)};
  for (const ObstacleInterpolation mode : {kTeleport, kLinear}) {
    const PathVerdict v = judge.Judge(through, mode, 0.1);
    EXPECT_FALSE(v.free);
    EXPECT_EQ(v.part, "slab");
    EXPECT_EQ(v.segment, 0u);
    EXPECT_FALSE(v.jump_pose);
    // The cube's top face (z + 0.5) reaches the slab's bottom (-0.5) at z = -1, t = 0.4;
    // poses are 10 / 1000 apart in t... 0.01 / 10 in z.
    EXPECT_NEAR(v.t, 0.4, 1e-3 + 1e-12) << v.failure;
    EXPECT_EQ(v.poses, 1u + 400u) << "path[0], then poses up to t = 0.4: " << v.failure;
    EXPECT_NE(v.failure.find("segment 0 of 1"), std::string::npos) << v.failure;
    EXPECT_NE(v.failure.find("'slab'"), std::string::npos) << v.failure;
  }
}

// The resolutions that overflowed the planner's step count: the judge's own count at a
// tenth of them is far over its cap, and it says so instead of passing the path.
TEST(FclPathJudge, AStepCountOverTheCapFailsLoudlyAndIsNeverClamped) {
  const Scene scene = SlabScene();
  const FclPathJudge judge(scene);
  const Path through = {Config(scene.robot.start), Config(scene.robot.goal)};
  for (const double resolution : {1e-6, 1e-9, 4e-10, 1e-300}) {
    SCOPED_TRACE(resolution);
    const PathVerdict v = judge.Judge(through, kTeleport, resolution);
    EXPECT_FALSE(v.free);
    EXPECT_TRUE(v.part.empty());
    EXPECT_NE(v.failure.find("over the judge's cap"), std::string::npos) << v.failure;
    EXPECT_LE(v.poses, 1u) << "nothing walked but path[0]";
  }
  // Just under the cap is walked (free: below the slab, along x).
  const double room = static_cast<double>(FclPathJudge::kMaxPoses - 1);
  const Path below = {Config(At(0, 0, -5)), Config(At(1, 0, -5))};
  const PathVerdict v = judge.Judge(below, kTeleport, 10.0 * 1.0 / (room - 0.5));
  EXPECT_TRUE(v.free) << v.failure;
  EXPECT_EQ(v.poses, FclPathJudge::kMaxPoses);
  const PathVerdict over = judge.Judge(below, kTeleport, 10.0 * 1.0 / (room + 0.5));
  EXPECT_FALSE(over.free);
  EXPECT_NE(over.failure.find("over the judge's cap"), std::string::npos) << over.failure;

  // A teleportation jump pose is a pose too: with it the same count no longer fits (below
  // the gate's wall, the tab jumping aside).
  const Scene gate = GateScene();
  const FclPathJudge gate_judge(gate);
  const Path jumping = {Config(At(-0.4, 0, -4), {Vec::Zero()}), Config(At(0.6, 0, -4), {Vec(0.3, 0, 0)})};
  const PathVerdict fits = gate_judge.Judge(jumping, kTeleport, 10.0 * 1.0 / (room - 1.5));
  EXPECT_TRUE(fits.free) << fits.failure;
  EXPECT_EQ(fits.poses, FclPathJudge::kMaxPoses);
  EXPECT_NE(gate_judge.Judge(jumping, kTeleport, 10.0 * 1.0 / (room - 0.5)).failure.find("over the judge's cap"),
            std::string::npos);
}

TEST(FclPathJudge, AFreePathIsPassedWithItsPosesCounted) {
  const Scene scene = SlabScene();
  const FclPathJudge judge(scene);
  // Below the slab: x from 0 to 10 at z = -5, then back up to z = -1.5 (1 clear of it).
  const Path below = {Config(At(0, 0, -5)), Config(At(10, 0, -5)), Config(At(10, 0, -1.5))};
  for (const ObstacleInterpolation mode : {kTeleport, kLinear}) {
    const PathVerdict v = judge.Judge(below, mode, 0.5);
    EXPECT_TRUE(v.free) << v.failure;
    EXPECT_EQ(v.failure, "");
    EXPECT_EQ(v.poses, 1u + 200u + 70u) << "10 / 0.05 and 3.5 / 0.05 steps";
  }
}

// Touching counts: the cube resting on the slab's underside (distance 0) is in contact,
// a micrometre below it is not (the tolerance is 1e-9 of the scene's size, about 1e-7).
TEST(FclPathJudge, TouchingCountsAsContact) {
  const Scene scene = SlabScene();
  const FclPathJudge judge(scene);
  EXPECT_NEAR(judge.ContactTolerance(), 1e-9 * Vec(60, 60, 11).norm(), 1e-15);
  const PathVerdict resting = judge.Judge({Config(At(0, 0, -5)), Config(At(0, 0, -1))}, kTeleport, 0.1);
  EXPECT_FALSE(resting.free);
  EXPECT_EQ(resting.part, "slab");
  EXPECT_EQ(resting.t, 1.0);
  const PathVerdict clear = judge.Judge({Config(At(0, 0, -5)), Config(At(0, 0, -1 - 1e-6))}, kTeleport, 0.1);
  EXPECT_TRUE(clear.free) << clear.failure;
  // With the planner's tolerance given, that one is used.
  const FclPathJudge coarse(scene, 1e-5);
  EXPECT_FALSE(coarse.Judge({Config(At(0, 0, -5)), Config(At(0, 0, -1 - 1e-6))}, kTeleport, 0.1).free);
}

// The gate (tests/core/planner_test_scenes.h): the cube passes the hole at x = -0.4 when the
// tab is moved +x by more than 0.1. The judge displaces the tab by the path's offset: by
// 0.3 the path is free, by 0.05 or the other way it hits the tab.
TEST(FclPathJudge, ActivePartsAreDisplacedByTheirOffsets) {
  const Scene scene = GateScene();
  const FclPathJudge judge(scene);
  ASSERT_EQ(judge.ActivePartNames(), std::vector<std::string>{"tab"});
  auto through = [&](const Vec& offset) {
    return Path{Config(At(0, 0, -4), {Vec::Zero()}), Config(At(-0.4, 0, -4), {offset}),
                Config(At(-0.4, 0, 4), {offset}), Config(At(0, 0, 4), {Vec::Zero()})};
  };
  for (const ObstacleInterpolation mode : {kTeleport, kLinear}) {
    SCOPED_TRACE(ToString(mode));
    const PathVerdict moved = judge.Judge(through(Vec(0.3, 0, 0)), mode, 0.1);
    EXPECT_TRUE(moved.free) << moved.failure;
    for (const Vec& offset : {Vec(0.05, 0, 0), Vec(-0.3, 0, 0), Vec(0, 0.3, 0)}) {
      const PathVerdict v = judge.Judge(through(offset), mode, 0.1);
      EXPECT_FALSE(v.free) << offset.transpose();
      EXPECT_EQ(v.part, "tab") << v.failure;
      EXPECT_EQ(v.segment, 1u) << v.failure;
    }
  }
  const PathVerdict wrong = judge.Judge({Config(At(0, 0, -4)), Config(At(0, 0, 4))}, kTeleport, 0.1);
  EXPECT_FALSE(wrong.free);
  EXPECT_NE(wrong.failure.find("0 offsets for 1 parts"), std::string::npos) << wrong.failure;
}

// With teleportation the offsets are the target's for every t > 0, so the pose "robot
// still at the start, offsets already the end's" belongs to the motion: here only that
// pose touches (the block jumps against the cube, which then moves away), and only the
// teleporting judge finds it. Moving linearly the block follows and never touches.
TEST(FclPathJudge, TheJumpPoseIsCheckedUnderTeleportation) {
  std::vector<Part> parts;
  parts.push_back(BoxPart("block", {0.5, 0.5, 0.5}, {3, 0, 0}, 1.5));
  const Scene scene = MakeScene(Box(Vec::Ones()), std::move(parts));
  const FclPathJudge judge(scene);
  const Path away = {Config(At(0, 0, 0), {Vec::Zero()}), Config(At(-5, 0, 0), {Vec(-1.5, 0, 0)})};
  const PathVerdict v = judge.Judge(away, kTeleport, 1.0);
  EXPECT_FALSE(v.free);
  EXPECT_TRUE(v.jump_pose) << v.failure;
  EXPECT_EQ(v.t, 0.0);
  EXPECT_EQ(v.part, "block");
  EXPECT_NE(v.failure.find("jump pose"), std::string::npos) << v.failure;
  const PathVerdict linear = judge.Judge(away, kLinear, 1.0);
  EXPECT_TRUE(linear.free) << linear.failure;
}

// Solid semantics: a cube wholly inside a closed box touches it although no triangles
// cross; inside the same box without its top (an open mesh) it is free; a part wholly
// inside the closed robot touches it too.
TEST(FclPathJudge, ABodyWhollyInsideAClosedOneIsInContact) {
  TriangleMesh open = Box(Vec::Constant(5));
  open.triangles.resize(10);  // Box() lists the +z face last
  for (const bool closed : {true, false}) {
    SCOPED_TRACE(closed ? "closed" : "open");
    Part shell;
    shell.name = "shell";
    shell.mesh = closed ? Box(Vec::Constant(5)) : open;
    const Scene scene = MakeScene(Box(Vec::Constant(0.5)), {shell});
    const PathVerdict v = FclPathJudge(scene).Judge({Config(At(-2, 0, 0)), Config(At(2, 0, 0))}, kTeleport, 0.5);
    EXPECT_EQ(v.free, !closed) << v.failure;
    if (closed) {
      EXPECT_EQ(v.part, "shell");
      EXPECT_NE(v.failure.find("inside the closed part"), std::string::npos) << v.failure;
    }
  }
  std::vector<Part> parts;
  parts.push_back(BoxPart("pin", {0.5, 0.5, 0.5}, Vec::Zero()));
  const Scene swallow = MakeScene(Box(Vec::Constant(5)), std::move(parts));
  const PathVerdict v = FclPathJudge(swallow).Judge({Config(At(-1, 0, 0)), Config(At(1, 0, 0))}, kLinear, 0.5);
  EXPECT_FALSE(v.free);
  EXPECT_EQ(v.part, "pin");
  EXPECT_NE(v.failure.find("inside the closed robot"), std::string::npos) << v.failure;
}

// A part of three closed unit boxes touching along faces, as the loader gives it (each
// shared face once among the triangles, its other winding among the reversed copies): the
// robot wholly inside the second box is inside the part, beside the boxes it is free.
TEST(FclPathJudge, ABodyInsideOneOfTouchingClosedBoxesIsInContact) {
  Part wall;
  wall.name = "wall";
  wall.mesh = LoadMeshFile(std::filesystem::path(NUDGE_TEST_DATA_DIR) / "meshes" / "touching_boxes.stl").mesh;
  ASSERT_FALSE(wall.mesh.reversed_copies.empty());
  const Scene scene = MakeScene(Box(Vec::Constant(0.1)), {wall});
  const PathVerdict inside = FclPathJudge(scene).Judge({Config(At(1.5, 0.5, 0.4)), Config(At(1.5, 0.5, 0.6))}, kTeleport, 0.05);
  EXPECT_FALSE(inside.free);
  EXPECT_NE(inside.failure.find("inside the closed part"), std::string::npos) << inside.failure;
  // In the first box the ray crosses the face it shares with the second: both of its
  // copies count, then the second box's far wall.
  const PathVerdict first = FclPathJudge(scene).Judge({Config(At(0.5, 0.5, 0.4)), Config(At(0.5, 0.5, 0.6))}, kTeleport, 0.05);
  EXPECT_FALSE(first.free);
  EXPECT_NE(first.failure.find("inside the closed part"), std::string::npos) << first.failure;
  const PathVerdict beside = FclPathJudge(scene).Judge({Config(At(1.5, 1.5, 0.4)), Config(At(1.5, 1.5, 0.6))}, kTeleport, 0.05);
  EXPECT_TRUE(beside.free) << beside.failure;
}

// A part placed by its pose: the same slab stood up by a 90 deg turn about x and moved to
// y = 10 blocks a path along y, not one along z.
TEST(FclPathJudge, PartsArePlacedByTheirPoses) {
  Part wall;
  wall.name = "wall";
  wall.mesh = Box({30, 30, 0.5});
  wall.pose.position = Vec(0, 10, 0);
  wall.pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vec::UnitX()));
  const FclPathJudge judge(MakeScene(Box(Vec::Constant(0.5)), {wall}));
  const PathVerdict along_y = judge.Judge({Config(At(0, 0, 0)), Config(At(0, 20, 0))}, kTeleport, 0.1);
  EXPECT_FALSE(along_y.free);
  EXPECT_NEAR(along_y.t, 9.0 / 20.0, 0.01 / 20.0 + 1e-12) << along_y.failure;
  EXPECT_TRUE(judge.Judge({Config(At(0, 0, -5)), Config(At(0, 0, 5))}, kTeleport, 0.1).free);
}

// The robot turns along the shorter arc: a bar (10 long) turned 90 deg about z in place
// sweeps the quadrant x, y > 0 and hits a post at (3, 3); turned -90 deg it sweeps the
// other quadrants and misses it; the goal given as the opposite quaternion of +90 deg is
// the same rotation and turns the same short way. Only the rotation moves the robot, so
// the judge's step count must come from the robot's radius times the angle.
TEST(FclPathJudge, TheRobotTurnsAlongTheShorterArc) {
  std::vector<Part> parts;
  parts.push_back(BoxPart("post", {0.3, 0.3, 0.3}, {3, 3, 0}));
  const FclPathJudge judge(MakeScene(Box({5, 0.1, 0.1}), std::move(parts)));
  const Path left = {Config(Turned(0, 0, 0, 0)), Config(Turned(0, 0, 0, std::numbers::pi / 2))};
  const PathVerdict v = judge.Judge(left, kTeleport, 0.1);
  EXPECT_FALSE(v.free);
  EXPECT_EQ(v.part, "post");
  EXPECT_GT(v.t, 0.35) << v.failure;  // the post spans about 39 to 51 deg as seen from the axis
  EXPECT_LT(v.t, 0.5) << v.failure;
  Path negated = left;
  negated[1].robot.rotation.coeffs() *= -1.0;
  const PathVerdict same = judge.Judge(negated, kTeleport, 0.1);
  EXPECT_FALSE(same.free);
  EXPECT_EQ(same.t, v.t);
  const Path right = {Config(Turned(0, 0, 0, 0)), Config(Turned(0, 0, 0, -std::numbers::pi / 2))};
  EXPECT_TRUE(judge.Judge(right, kTeleport, 0.1).free);
  // The count: radius sqrt(25.02) times pi / 2, in steps of 0.01.
  const PathVerdict counted = judge.Judge(right, kLinear, 0.1);
  EXPECT_EQ(counted.poses, 1u + static_cast<std::uint64_t>(std::ceil(std::sqrt(25.02) * std::numbers::pi / 2 / 0.01)));
}

TEST(FclPathJudge, WhatCannotBeJudgedFails) {
  const Scene scene = SlabScene();
  const FclPathJudge judge(scene);
  const Path below = {Config(At(0, 0, -5)), Config(At(1, 0, -5))};
  EXPECT_NE(judge.Judge({}, kTeleport, 0.1).failure.find("empty"), std::string::npos);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const double r : {0.0, -1.0, kNaN, std::numeric_limits<double>::infinity()}) {
    const PathVerdict v = judge.Judge(below, kTeleport, r);
    EXPECT_FALSE(v.free) << r;
    EXPECT_NE(v.failure.find("resolution"), std::string::npos) << v.failure;
  }
  Path skewed = below;
  skewed[1].robot.rotation.coeffs() *= 1.01;
  EXPECT_NE(judge.Judge(skewed, kTeleport, 0.1).failure.find("unit quaternion"), std::string::npos);
  Path infinite = below;
  infinite[1].robot.position.x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(judge.Judge(infinite, kTeleport, 0.1).failure.find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace nudge::judge
