// The extend step (core/plan/extend.h) on scenes checked by hand, with the Bullet checker:
// the cube [-1, 1]^3 moves along +x towards a box at x in [4, 6]. The cube's +x face
// reaches the box at x = 3, so a motion checked at resolution 0.01 from x = 0 stops with
// the last free pose at x = 2.99 (the pose at 3.00 touches).

#include "core/plan/extend.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/space/interpolation.h"

#include <numbers>
#include "tests/core/planner_test_scenes.h"

namespace nudge {
namespace {

using planner_testing::At;
using planner_testing::BoxPart;
using planner_testing::CubeScene;

constexpr double kResolution = 0.01;
constexpr double kRange = 100.0;

/// The box in the cube's way: active (play 3) or passive.
Scene BlockScene(bool active) {
  std::vector<Part> parts;
  parts.push_back(BoxPart("block", {1.0, 1.5, 1.5}, {5.0, 0.0, 0.0}, active ? 3.0 : 0.0));
  return CubeScene(At(0, 0, 0), At(10, 0, 0), std::move(parts), {-2, -5, -5}, {12, 5, 5});
}

struct Fixture {
  explicit Fixture(const Scene& s, PlannerOptions options = {}) : scene(s),
      space(ConfigSpace::FromScene(s, options)),
      checker(collision::MakeBulletChecker(s)) {}
  Scene scene;
  ConfigSpace space;
  std::unique_ptr<CollisionChecker> checker;
};

Configuration Robot(const ConfigSpace& space, double x, double y = 0, double z = 0) {
  return space.AtRest(At(x, y, z));
}

// The shot: the cube at x = 10 with the block lifted by 3 along z (it then spans z in
// [1.5, 4.5], clear of the cube's z in [-1, 1]).
Configuration Shot(const ConfigSpace& space) {
  Configuration shot = Robot(space, 10);
  shot.offsets[0] = Eigen::Vector3d(0, 0, 3);
  return shot;
}

TEST(ExtendTest, ManhattanAddsTheRobotEdgeUpToContactThenAnObstacleOnlyEdge) {
  Fixture f(BlockScene(true));
  Extender extender(f.space, *f.checker, ExtendKind::kManhattan, kRange, kResolution);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  const Configuration shot = Shot(f.space);

  const ExtendResult r = extender.Extend(tree, 0, shot);
  ASSERT_EQ(r.added, 2);
  ASSERT_EQ(tree.Size(), 3u);
  EXPECT_EQ(r.last, 2u);
  // Edge 1 (Algorithm 1, lines 2-7): the robot alone, up to the contact; offsets unchanged.
  const Configuration& c_pt = tree.At(1);
  EXPECT_EQ(tree.Parent(1), 0u);
  EXPECT_NEAR(c_pt.robot.position.x(), 2.99, 1e-9);
  EXPECT_EQ(c_pt.robot.position.y(), 0.0);
  EXPECT_EQ(c_pt.offsets[0], Eigen::Vector3d::Zero());
  // Edge 2 (lines 8-14): the touched block alone takes the shot's offset; the robot stays.
  const Configuration& c_so = tree.At(2);
  EXPECT_EQ(tree.Parent(2), 1u);
  EXPECT_TRUE(SameRobotPose(c_so, c_pt));
  EXPECT_EQ(c_so.offsets[0], shot.offsets[0]);
  // Two motions; edge 1 (x = 0 to 2.99, pose 299 of the motion's 1000) has 299 steps of its
  // own, the motion's poses 1..299, so it is not checked again.
  EXPECT_EQ(extender.Counters().motion_checks, 2u);
  EXPECT_GE(extender.Counters().collision_checks, extender.Counters().motion_checks);
}

TEST(ExtendTest, AlgorithmTwoMovesTheRobotWithTheTouchedParts) {
  Fixture f(BlockScene(true));
  Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  const Configuration shot = Shot(f.space);

  const ExtendResult r = extender.Extend(tree, 0, shot);
  ASSERT_EQ(r.added, 2);
  EXPECT_NEAR(tree.At(1).robot.position.x(), 2.99, 1e-9);
  EXPECT_EQ(tree.At(1).offsets[0], Eigen::Vector3d::Zero());
  // Line 9 of Algorithm 2: m(node, shot, L_C u PT) is the whole shot here (one part), and
  // with the block teleported out of the way the robot reaches it.
  EXPECT_EQ(tree.Parent(2), 1u);
  EXPECT_TRUE(SameConfiguration(tree.At(2), shot));
}

TEST(ExtendTest, StandardExtendMovesEveryDofAtOnce) {
  Fixture f(BlockScene(true));
  Extender extender(f.space, *f.checker, ExtendKind::kStandard, kRange, kResolution);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  const Configuration shot = Shot(f.space);
  // Teleportation: the block is at the shot's offset for every t > 0, so nothing is hit.
  const ExtendResult r = extender.Extend(tree, 0, shot);
  ASSERT_EQ(r.added, 1);
  EXPECT_TRUE(SameConfiguration(tree.At(1), shot));
  EXPECT_EQ(extender.Counters().motion_checks, 1u);
}

TEST(ExtendTest, StandardExtendWithLinearOffsetsStopsWhereTheSlidingBlockIsHit) {
  PlannerOptions options;
  options.interpolation = ObstacleInterpolation::kLinear;
  Fixture f(BlockScene(true), options);
  Extender extender(f.space, *f.checker, ExtendKind::kStandard, kRange, kResolution);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  // At fraction t the cube is at x = 10 t and the block lifted by 3 t (bottom at
  // -1.5 + 3 t): they meet at t = 0.3 (x = 3), while the block's bottom (-0.6) is still
  // below the cube's top (1). Steps: ceil((10 + 3) / 0.01) = 1300; the last free is
  // k = 389 (t = 0.2992...).
  const ExtendResult r = extender.Extend(tree, 0, Shot(f.space));
  ASSERT_EQ(r.added, 1);
  const Configuration& q = tree.At(1);
  EXPECT_NEAR(q.robot.position.x(), 10.0 * 389 / 1300, 1e-9);
  EXPECT_NEAR(q.offsets[0].z(), 3.0 * 389 / 1300, 1e-9);
  EXPECT_LT(q.robot.position.x(), 3.0);
}

TEST(ExtendTest, PassiveContactEndsTheManhattanExtendAfterTheRobotEdge) {
  for (const ExtendKind kind : {ExtendKind::kManhattan, ExtendKind::kManhattanWithRobot}) {
    Fixture f(BlockScene(false));
    Extender extender(f.space, *f.checker, kind, kRange, kResolution);
    SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
    const ExtendResult r = extender.Extend(tree, 0, Robot(f.space, 10));
    ASSERT_EQ(r.added, 1) << ToString(kind);
    EXPECT_NEAR(tree.At(1).robot.position.x(), 2.99, 1e-9);
  }
}

TEST(ExtendTest, NothingIsAddedWhenTheRobotTouchesAtTheFirstStep) {
  Fixture f(BlockScene(false));
  Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution);
  // The cube at x = 2.995 touches the block 0.01 further on.
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 2.995));
  const ExtendResult r = extender.Extend(tree, 0, Robot(f.space, 10));
  EXPECT_EQ(r.added, 0);
  EXPECT_EQ(r.last, 0u);
  EXPECT_EQ(tree.Size(), 1u);
}

TEST(ExtendTest, MotionsAreCutToTheRange) {
  Fixture f(CubeScene(At(0, 0, 0), At(10, 0, 0), {}, {-2, -5, -5}, {12, 5, 5}));
  for (const ExtendKind kind : {ExtendKind::kStandard, ExtendKind::kManhattan}) {
    Extender extender(f.space, *f.checker, kind, 4.0, kResolution);
    SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
    const ExtendResult r = extender.Extend(tree, 0, Robot(f.space, 10));
    ASSERT_EQ(r.added, 1);
    EXPECT_NEAR(tree.At(1).robot.position.x(), 4.0, 1e-12);
    EXPECT_NEAR(f.space.Distance(tree.At(0), tree.At(1)), 4.0, 1e-12);
    // A shot within range is reached exactly.
    const ExtendResult r2 = extender.Extend(tree, 1, Robot(f.space, 6));
    ASSERT_EQ(r2.added, 1);
    EXPECT_TRUE(SameConfiguration(tree.At(2), Robot(f.space, 6)));
  }
}

TEST(ExtendTest, BackwardEdgesAreCheckedChildToParentThroughTheVia) {
  Fixture f(BlockScene(true));
  Extender extender(f.space, *f.checker, ExtendKind::kStandard, kRange, kResolution);
  // The goal tree's root: the cube at x = 10 (past the block), block at rest. The edge to
  // the child c = (x = 0, block lifted) sweeps the cube with the block lifted: free.
  SearchTree tree(f.space, TreeDirection::kBackward, Robot(f.space, 10));
  Configuration child = Robot(f.space, 0);
  child.offsets[0] = Eigen::Vector3d(0, 0, 3);
  // Traversed naively child -> parent, the block would be at the parent's offset (rest)
  // for t > 0: the cube runs into it.
  EXPECT_FALSE(f.checker->CheckMotion(child, tree.At(0), ObstacleInterpolation::kTeleport, kResolution).free);
  // The path goes child -> via -> parent instead, via = (parent's pose, child's offsets).
  const std::vector<Configuration> segment =
      BackwardSegment(child, tree.At(0), ObstacleInterpolation::kTeleport);
  ASSERT_EQ(segment.size(), 2u);
  EXPECT_TRUE(SameRobotPose(segment[0], tree.At(0)));
  EXPECT_EQ(segment[0].offsets, child.offsets);
  EXPECT_TRUE(SameConfiguration(segment[1], tree.At(0)));
  const auto added = extender.AddEdge(tree, 0, child, /*checked_as_edge=*/false);
  ASSERT_TRUE(added.has_value());
  EXPECT_EQ(tree.Parent(*added), 0u);
  // With linear offsets the segment runs the edge's poses backwards: no via.
  EXPECT_EQ(BackwardSegment(child, tree.At(0), ObstacleInterpolation::kLinear).size(), 1u);
  // Robot still, or offsets unchanged: no via either.
  EXPECT_EQ(BackwardSegment(Robot(f.space, 0), tree.At(0), ObstacleInterpolation::kTeleport).size(), 1u);
}

TEST(ExtendTest, ABackwardEdgeThatIsInvalidInPathOrderIsRefused) {
  Fixture f(BlockScene(true));
  Extender extender(f.space, *f.checker, ExtendKind::kStandard, kRange, kResolution);
  // Parent: the cube at x = 0 with the block lifted; child: x = 10, block at rest. The
  // edge's sweep has the child's offsets (block at rest): in path order child -> via
  // (via = x = 0, block at rest) runs the cube through the block.
  Configuration parent = Robot(f.space, 0);
  parent.offsets[0] = Eigen::Vector3d(0, 0, 3);
  SearchTree tree(f.space, TreeDirection::kBackward, parent);
  EXPECT_FALSE(extender.AddEdge(tree, 0, Robot(f.space, 10), false).has_value());
  EXPECT_EQ(tree.Size(), 1u);
}

TEST(ExtendTest, AForwardEdgeToALastFreeConfigurationIsReCheckedOnItsOwn) {
  Fixture f(BlockScene(false));
  Extender extender(f.space, *f.checker, ExtendKind::kStandard, kRange, kResolution);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  // Claiming the child was checked as the edge adds it unchecked ...
  EXPECT_TRUE(extender.AddEdge(tree, 0, Robot(f.space, 10), /*checked_as_edge=*/true).has_value());
  EXPECT_EQ(extender.Counters().motion_checks, 0u);
  // ... otherwise the edge is checked and cut at its own last free configuration.
  const auto cut = extender.AddEdge(tree, 0, Robot(f.space, 10), /*checked_as_edge=*/false);
  ASSERT_TRUE(cut.has_value());
  EXPECT_NEAR(tree.At(*cut).robot.position.x(), 2.99, 1e-9);
  EXPECT_TRUE(f.checker->CheckMotion(tree.At(0), tree.At(*cut), ObstacleInterpolation::kTeleport, kResolution).free);
}

// An edge ending at the last free pose of a motion reuses the motion's poses: the cube
// moves to x = 10 turning 0.5 rad about x (which keeps its +x face at x + 1) towards the
// passive box. Sweep bound 10 + sqrt(3) * 0.5 = 10.866 at resolution 0.01: 1087 steps; pose
// k is at x = 10 k / 1087, the first in contact k = 327 (x = 3.008), the last free k = 326
// (x = 2.999). The edge to it sweeps 326 / 1087 of the bound, 325.9 resolution steps: 326
// steps of its own, the motion's poses 1..326, so no second check (327 queries, one motion).
TEST(ExtendTest, AnEdgeToTheLastFreePoseOfAMotionIsNotCheckedTwice) {
  Fixture f(BlockScene(false));
  Extender extender(f.space, *f.checker, ExtendKind::kStandard, kRange, kResolution);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  Configuration shot = Robot(f.space, 10);
  shot.robot.rotation = RotationFromAxisAngle(Eigen::Vector3d::UnitX(), 0.5);
  const ExtendResult r = extender.Extend(tree, 0, shot);
  ASSERT_EQ(r.added, 1);
  const Configuration& q = tree.At(1);
  EXPECT_NEAR(q.robot.position.x(), 10.0 * 326 / 1087, 1e-9);
  EXPECT_NEAR(ConfigSpace::RotationAngle(q.robot.rotation, Eigen::Quaterniond::Identity()),
              0.5 * 326 / 1087, 1e-9);
  EXPECT_EQ(extender.Counters().motion_checks, 1u);
  EXPECT_EQ(extender.Counters().collision_checks, 327u);
  // Checked on its own the edge has those 326 poses, all free.
  const MotionCheck again =
      f.checker->CheckMotion(tree.At(0), q, ObstacleInterpolation::kTeleport, kResolution);
  EXPECT_EQ(again.steps, 326);
  EXPECT_TRUE(again.free);
}

/// The passive walls of the blocked-motion tests' channel, at |y| >= 1.2 along x in [-1, 11].
std::vector<Part> ChannelWalls() {
  std::vector<Part> parts;
  parts.push_back(BoxPart("wall+", {12, 1, 2}, {5, 2.2, 0}));
  parts.push_back(BoxPart("wall-", {12, 1, 2}, {5, -2.2, 0}));
  return parts;
}

// SearchTuning::translate_when_blocked: the cube in a channel between passive walls at
// |y| >= 1.2 (its half width is 1), shot at x = 10 turned 45 deg about z. The full motion
// turns it while it moves and stops when a corner reaches a wall (cos a + sin a = 1.2 at
// about a = 11.5 deg); then the translation alone, rotation held, slides it to x = 10.
TEST(ExtendTest, ABlockedRobotMotionIsFollowedByItsTranslationWhenTuned) {
  Fixture f(CubeScene(At(0, 0, 0), At(10, 0, 0), ChannelWalls(), {-2, -0.1, -1}, {12, 0.1, 1}));
  Configuration shot = Robot(f.space, 10);
  shot.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()));
  for (const bool tuned : {false, true}) {
    SCOPED_TRACE(tuned ? "tuned" : "paper");
    Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution, tuned);
    SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
    const ExtendResult r = extender.Extend(tree, 0, shot);
    ASSERT_EQ(r.added, tuned ? 2 : 1);
    const Configuration& turned = tree.At(1);
    const double angle = ConfigSpace::RotationAngle(turned.robot.rotation, Eigen::Quaterniond::Identity());
    EXPECT_GT(angle, 0.15);  // about 0.2 rad: cos a + sin a = 1.2
    EXPECT_LT(angle, 0.25);
    EXPECT_LT(turned.robot.position.x(), 3.0);  // 10 * a / (pi / 4) along the way
    if (!tuned) continue;
    const Configuration& slid = tree.At(2);
    EXPECT_EQ(tree.Parent(2), 1u);
    EXPECT_EQ(slid.robot.position, shot.robot.position);
    EXPECT_EQ(slid.robot.rotation.coeffs(), turned.robot.rotation.coeffs());
  }
}

// SearchTuning::slide_when_blocked: the cube in the channel between passive walls at
// |y| >= 1.2, shot at (10, 1, 0) at its own rotation. The straight motion drifts 1 / 10 in
// y per unit of x and stops when the cube's side reaches the wall, y = 0.2 at x = 2; the
// translation of translate_when_blocked is that same motion (the rotation is the shot's).
// Slid along the robot's axes, largest share first: x to 10 (free, y held), then y (at the
// wall at once).
TEST(ExtendTest, ABlockedMotionSlidesAlongTheRobotsAxesWhenTuned) {
  Fixture f(CubeScene(At(0, 0, 0), At(10, 0, 0), ChannelWalls(), {-2, -1, -1}, {12, 1, 1}));
  const Configuration shot = Robot(f.space, 10, 1);
  for (const bool tuned : {false, true}) {
    SCOPED_TRACE(tuned ? "tuned" : "without the slide");
    Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution,
                      /*translate_when_blocked=*/true, {}, /*slide_when_blocked=*/tuned);
    SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
    const ExtendResult r = extender.Extend(tree, 0, shot);
    const Configuration& stopped = tree.At(1);
    EXPECT_NEAR(stopped.robot.position.x(), 2.0, 0.02);
    EXPECT_NEAR(stopped.robot.position.y(), 0.2, 0.002);
    if (!tuned) {
      EXPECT_EQ(r.added, 1);
      continue;
    }
    ASSERT_GE(r.added, 2);
    const Configuration& slid = tree.At(2);
    EXPECT_EQ(tree.Parent(2), 1u);
    EXPECT_NEAR(slid.robot.position.x(), 10.0, 1e-9);
    EXPECT_EQ(slid.robot.position.y(), stopped.robot.position.y());
    EXPECT_EQ(slid.robot.rotation.coeffs(), stopped.robot.rotation.coeffs());
    EXPECT_FALSE(f.checker->InCollision(tree.At(r.last)));
  }
}

// Extender::SetSlideFrame (the shape-aligned axes, core/plan/shape_alignment.h): the same
// channel and shot, the slide frame turned 45 deg about z. The slides now go along
// (1, 1, 0) / sqrt 2 and (-1, 1, 0) / sqrt 2: the first (the larger share, 6.2) is stopped
// towards the wall the cube nearly touches, the second moves it +x and -y together: every
// node the slides add lies on a diagonal from its parent, none at x = 10 (the bounds are
// wide in y, so that the slide's aim is not clamped off the diagonal).
TEST(ExtendTest, TheAxisSlidesFollowTheSlideFrame) {
  Fixture f(CubeScene(At(0, 0, 0), At(10, 0, 0), ChannelWalls(), {-2, -5, -1}, {12, 5, 1}));
  const Configuration shot = Robot(f.space, 10, 1);
  Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution,
                    /*translate_when_blocked=*/true, {}, /*slide_when_blocked=*/true);
  extender.SetSlideFrame(Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ())));
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  const ExtendResult r = extender.Extend(tree, 0, shot);
  ASSERT_GE(r.added, 2);
  const Eigen::Vector3d stopped = tree.At(1).robot.position;
  EXPECT_NEAR(stopped.y(), 0.2, 0.002);
  for (std::size_t i = 2; i < tree.Size(); ++i) {
    const Eigen::Vector3d d = tree.At(i).robot.position - tree.At(tree.Parent(i)).robot.position;
    EXPECT_NEAR(std::abs(d.x()), std::abs(d.y()), 1e-9) << "node " << i;
    EXPECT_GT(d.norm(), 0.0);
    EXPECT_LT(tree.At(i).robot.position.x(), 9.0);
    EXPECT_FALSE(f.checker->InCollision(tree.At(i)));
  }
}

// SearchTuning::push_away: a pin (the box x in [4.5, 5.5], y in [0.1, 3.1], |z| <= 1.5)
// intrudes 0.9 into the cube's path along +x; the shot leaves it at offset 0, so Algorithm
// 2's step cannot move. Pushed away by its play (1) along +y (from the robot's reference
// point to the pin's centre (5, 1.6, 0), across the motion), it spans y >= 1.1 and the
// robot reaches the shot. With play 0.5 it still intrudes 0.4: the robot then slides along
// -y (offsets held) until a passive wall at y <= -1.5 stops it (y = -0.5 less one
// resolution step), where the pushed pin (y >= 0.6) would clear it, and goes on from
// there, the pin still pushed and the slide's y held, to (10, y_slid, 0): past the pin.
TEST(ExtendTest, PushAwayClearsABindingPartOrSlidesTheRobotPastIt) {
  for (const double play : {1.0, 0.5}) {
    SCOPED_TRACE(play);
    std::vector<Part> parts;
    parts.push_back(BoxPart("pin", {0.5, 1.5, 1.5}, {5.0, 1.6, 0.0}, play));
    parts.push_back(BoxPart("wall", {8.0, 1.0, 2.0}, {5.0, -2.5, 0.0}));
    Fixture f(CubeScene(At(0, 0, 0), At(10, 0, 0), std::move(parts), {-2, -1, -1}, {12, 1, 1}));
    const Configuration shot = Robot(f.space, 10);
    for (const bool push : {false, true}) {
      SCOPED_TRACE(push ? "push" : "paper");
      std::vector<Eigen::Vector3d> centres;
      if (push) centres.push_back(Eigen::Vector3d(5.0, 1.6, 0.0));
      Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution,
                        false, centres);
      SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
      const ExtendResult r = extender.Extend(tree, 0, shot);
      EXPECT_NEAR(tree.At(1).robot.position.x(), 3.49, 1e-9);  // the robot alone, up to the pin
      if (!push) {
        EXPECT_EQ(r.added, 1);
        continue;
      }
      ASSERT_EQ(r.added, play == 1.0 ? 2 : 3);
      const Configuration last = tree.At(r.last);
      EXPECT_FALSE(f.checker->InCollision(last));
      if (play == 1.0) {
        EXPECT_NEAR((last.offsets[0] - Eigen::Vector3d(0, play, 0)).norm(), 0.0, 1e-12);
        EXPECT_EQ(last.robot.position, shot.robot.position);
        continue;
      }
      const Configuration& slid = tree.At(2);
      EXPECT_EQ(tree.Parent(2), 1u);
      EXPECT_EQ(slid.offsets[0], Eigen::Vector3d::Zero());
      EXPECT_NEAR(slid.robot.position.x(), 3.49, 1e-9);
      EXPECT_NEAR(slid.robot.position.y(), -0.49, 0.011);
      EXPECT_LT(slid.robot.position.y(), -0.48);
      Configuration pushed = slid;
      pushed.offsets[0] = Eigen::Vector3d(0, play, 0);
      EXPECT_FALSE(f.checker->InCollision(pushed));
      // Then onward from the slid node, keeping its lateral offset and the pushed pin: to
      // the shot's position shifted by the slide, (10, y_slid, 0), past the pin.
      EXPECT_EQ(r.last, 3u);
      EXPECT_EQ(tree.Parent(3), 2u);
      EXPECT_NEAR((last.offsets[0] - Eigen::Vector3d(0, play, 0)).norm(), 0.0, 1e-12);
      EXPECT_NEAR(last.robot.position.x(), 10.0, 1e-9);
      EXPECT_NEAR(last.robot.position.y(), slid.robot.position.y(), 1e-12);
    }
  }
}

// SearchTuning::push_away in rounds: two pins (boxes x in [4.5, 5.5] and [8.5, 9.5], each
// 3 tall in y, |z| <= 1.5, play 1) intrude 0.9 into the cube's path along +x, the first
// from +y (y in [0.1, 3.1]), the second from -y (y in [-3.1, -0.1]); the shot leaves both
// at offset 0. The robot alone stops at x = 3.49 (the first pin); pushed along +y by its
// play (its centre (5, 1.6, 0) seen from the robot, across the motion) the first clears, and
// the motion goes on to the second pin, stopping at x = 7.49 (pose 400 of the 851 steps
// from 3.49 to 12). The second pin, met there, is pushed too (along -y), and the robot
// reaches the shot within the same extend: three nodes, no slide (which would move the
// robot away from the first pin, that is towards the second).
TEST(ExtendTest, PushAwayPushesEachPartThatStopsTheMotionInTurn) {
  std::vector<Part> parts;
  parts.push_back(BoxPart("pin-a", {0.5, 1.5, 1.5}, {5.0, 1.6, 0.0}, 1.0));
  parts.push_back(BoxPart("pin-b", {0.5, 1.5, 1.5}, {9.0, -1.6, 0.0}, 1.0));
  Fixture f(CubeScene(At(0, 0, 0), At(12, 0, 0), std::move(parts), {-2, -1, -1}, {14, 1, 1}));
  const Configuration shot = Robot(f.space, 12);
  const std::vector<Eigen::Vector3d> centres{{5.0, 1.6, 0.0}, {9.0, -1.6, 0.0}};
  Extender extender(f.space, *f.checker, ExtendKind::kManhattanWithRobot, kRange, kResolution,
                    false, centres);
  SearchTree tree(f.space, TreeDirection::kForward, Robot(f.space, 0));
  const ExtendResult r = extender.Extend(tree, 0, shot);
  ASSERT_EQ(r.added, 3);
  EXPECT_EQ(r.last, 3u);
  EXPECT_NEAR(tree.At(1).robot.position.x(), 3.49, 1e-9);  // the robot alone
  EXPECT_EQ(tree.At(1).offsets[0], Eigen::Vector3d::Zero());
  const Configuration& second = tree.At(2);  // the first pin pushed, up to the second
  EXPECT_EQ(tree.Parent(2), 1u);
  EXPECT_NEAR(second.robot.position.x(), 7.49, 1e-9);
  EXPECT_NEAR(second.robot.position.y(), 0.0, 1e-12);
  EXPECT_NEAR((second.offsets[0] - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(second.offsets[1], Eigen::Vector3d::Zero());
  const Configuration& last = tree.At(3);  // both pushed, at the shot
  EXPECT_EQ(tree.Parent(3), 2u);
  EXPECT_EQ(last.robot.position, shot.robot.position);
  EXPECT_NEAR((last.offsets[0] - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((last.offsets[1] - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(f.checker->InCollision(last));
  // Every edge is free as the path traverses it.
  for (std::size_t i = 1; i < tree.Size(); ++i)
    EXPECT_TRUE(f.checker->CheckMotion(tree.At(tree.Parent(i)), tree.At(i),
                                       ObstacleInterpolation::kTeleport, kResolution).free)
        << "edge to node " << i;
}

}  // namespace
}  // namespace nudge
