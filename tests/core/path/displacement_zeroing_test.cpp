// ZeroDisplacements / ZeroPartDisplacement on a box scene with hand-known answers: a part
// the robot has room to pass by ends with every offset 0 (the path valid at the resolution
// and at ten times finer), a part a passive wall leaves no room for keeps its offsets, no
// other part moves further; the budget, the analyser hook, linear interpolation and
// determinism.

#include "core/path/displacement_zeroing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/path/displacement_minimiser.h"
#include "core/path/path_verifier.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::At;
using testing::BoxPart;
using testing::BoxScene;
using V = Eigen::Vector3d;

constexpr double kResolution = 0.05;
constexpr double kFine = kResolution / 10;

// The robot, the cube [-1, 1]^3, travels along z from -10 to 10 at x = y = 0 (bounds of its
// reference point x, y in [-2, 2]).
// - `clip` (active, play 2): x in [0.8, 3], y in [-3, 3], z in [-0.5, 0.5]: it intrudes 0.2
//   into the robot's x range, so on the straight path it must move 0.2 along +x; but the
//   passive `wall` on the other side, x in [-5, -1.6] (z in [-3, 3]), leaves the robot 0.6
//   of room along -x there: moved by more than 0.2 along -x the robot passes the clip at
//   rest, which need not move at all.
// - `pin` (active, play 2): x in [-3, 3], y in [0.7, 3], z in [4, 5]: it intrudes 0.3 into
//   the robot's y range; the passive `floor`, y in [-5, -1.1] (z in [2, 7]), leaves the robot
//   0.1 of room along -y, and along x the pin spans the whole bounds: the pin must move at
//   least 0.2 on any path (0.3 on the straight one).
Scene PassByScene() {
  return BoxScene({1, 1, 1},
                  {BoxPart("clip", {0.8, -3, -0.5}, {3, 3, 0.5}, 2.0),
                   BoxPart("wall", {-5, -3, -3}, {-1.6, 3, 3}),
                   BoxPart("pin", {-3, 0.7, 4}, {3, 3, 5}, 2.0),
                   BoxPart("floor", {-3, -5, 2}, {3, -1.1, 7})},
                  {-2, -2, -12}, {2, 2, 12});
}

/// Valid at kResolution with either interpolation: the clip pushed 0.5 along +x wherever
/// the robot passes it (robot z in (-1.5, 1.5)), the pin 0.5 along +y (z in (3, 6)); the
/// offsets change only on segments that pass neither.
Path RawPath() {
  return {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, -4, {V(0.5, 0, 0), V::Zero()}),
          At(0, 0, 2, {V(0.5, 0, 0), V(0, 0.5, 0)}), At(0, 0, 10, {V::Zero(), V(0, 0.5, 0)})};
}

double MaxOffset(const Path& path, std::size_t slot) {
  double m = 0.0;
  for (const Configuration& c : path) m = std::max(m, c.offsets[slot].norm());
  return m;
}

struct Fixture {
  explicit Fixture(ObstacleInterpolation mode = ObstacleInterpolation::kTeleport)
      : scene(PassByScene()), checker(collision::MakeChecker(scene, collision::Backend::kBullet)),
        space(ConfigSpace::FromScene(scene, Options(mode))) {}
  static PlannerOptions Options(ObstacleInterpolation mode) {
    PlannerOptions o;
    o.interpolation = mode;
    return o;
  }
  /// The raw path, valid, with its offsets minimised (the input the zeroing gets).
  Path Minimised() {
    Path path = RawPath();
    EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
    MinimiseDisplacements(*checker, space, path, kResolution);
    EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
    return path;
  }
  ZeroingOptions Zeroing() const {
    ZeroingOptions z;
    z.fine_resolution = kFine;
    return z;
  }
  Scene scene;
  std::unique_ptr<CollisionChecker> checker;
  ConfigSpace space;
};

void ExpectSamePath(const Path& a, const Path& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].robot.position, b[i].robot.position) << i;
    EXPECT_EQ(a[i].robot.rotation.coeffs(), b[i].robot.rotation.coeffs()) << i;
    EXPECT_EQ(a[i].offsets, b[i].offsets) << i;
  }
}

void ExpectZeroedClipKeptPin(Fixture& f, const Path& before, const Path& path, const Path& ceiling,
                             const ZeroingStats& stats) {
  EXPECT_EQ(stats.parts_tried, 2u);
  EXPECT_EQ(stats.parts_zeroed, 1u);
  EXPECT_FALSE(stats.ended_early);
  EXPECT_GT(stats.pushes, 0u);
  EXPECT_GT(stats.motion_checks, 0u);
  EXPECT_EQ(MaxOffset(path, 0), 0.0) << "the clip need not move";
  EXPECT_LE(MaxOffset(path, 1), MaxOffset(before, 1)) << "the pin moves no further";
  EXPECT_GE(MaxOffset(path, 1), 0.2) << "the pin must move";
  EXPECT_TRUE(VerifyPath(*f.checker, f.space, path, kResolution).valid);
  EXPECT_TRUE(VerifyPath(*f.checker, f.space, path, kFine).valid);
  // Start and goal never move; the robot passes the clip more than 0.2 to its -x side.
  EXPECT_EQ(path.front().robot.position, before.front().robot.position);
  EXPECT_EQ(path.back().robot.position, before.back().robot.position);
  double min_x = 0.0;
  for (const Configuration& c : path) min_x = std::min(min_x, c.robot.position.x());
  EXPECT_LT(min_x, -0.2);
  EXPECT_GT(min_x, -0.6) << "the wall";
  // The ceiling stays parallel: same configurations, same robot poses.
  ASSERT_EQ(ceiling.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(ceiling[i].robot.position, path[i].robot.position) << i;
}

TEST(DisplacementZeroing, TheRobotPassesAPartItHasRoomForAndTheOtherKeepsItsOffsets) {
  Fixture f;
  const Path before = f.Minimised();
  // What the straight path needs: the clip 0.2 along +x, the pin 0.3 along +y.
  EXPECT_NEAR(MaxOffset(before, 0), 0.2, kResolution);
  EXPECT_NEAR(MaxOffset(before, 1), 0.3, kResolution);
  Path path = before;
  Path ceiling = RawPath();
  const ZeroingStats stats = ZeroDisplacements(*f.checker, f.space, path, ceiling, kResolution, f.Zeroing());
  ExpectZeroedClipKeptPin(f, before, path, ceiling, stats);
  // The attempt on the pin was undone: the path is the one the clip's attempt alone gives.
  Path clip_only = before;
  Path clip_only_ceiling = RawPath();
  ZeroingStats clip_stats;
  ASSERT_TRUE(ZeroPartDisplacement(*f.checker, f.space, clip_only, clip_only_ceiling, 0, kResolution, f.Zeroing(),
                                   nullptr, WorkBudget(), clip_stats));
  ExpectSamePath(path, clip_only);
  ExpectSamePath(ceiling, clip_only_ceiling);
}

TEST(DisplacementZeroing, APartThatMustMoveLeavesThePathAsItWas) {
  Fixture f;
  const Path before = f.Minimised();
  Path path = before;
  Path ceiling = RawPath();
  const Path ceiling_before = ceiling;
  ZeroingStats stats;
  EXPECT_FALSE(ZeroPartDisplacement(*f.checker, f.space, path, ceiling, 1, kResolution, f.Zeroing(), nullptr,
                                    WorkBudget(), stats));
  EXPECT_EQ(stats.parts_tried, 1u);
  EXPECT_EQ(stats.parts_zeroed, 0u);
  EXPECT_EQ(stats.pushes, 0u) << "counted for kept attempts only";
  ExpectSamePath(path, before);
  ExpectSamePath(ceiling, ceiling_before);
}

TEST(DisplacementZeroing, LinearInterpolationToo) {
  Fixture f(ObstacleInterpolation::kLinear);
  const Path before = f.Minimised();
  EXPECT_GT(MaxOffset(before, 0), 0.15);
  Path path = before;
  Path ceiling = RawPath();
  const ZeroingStats stats = ZeroDisplacements(*f.checker, f.space, path, ceiling, kResolution, f.Zeroing());
  ExpectZeroedClipKeptPin(f, before, path, ceiling, stats);
}

TEST(DisplacementZeroing, SameInputSameResult) {
  Fixture f;
  const Path before = f.Minimised();
  Path a = before, b = before;
  Path ca = RawPath(), cb = RawPath();
  const ZeroingStats sa = ZeroDisplacements(*f.checker, f.space, a, ca, kResolution, f.Zeroing());
  const ZeroingStats sb = ZeroDisplacements(*f.checker, f.space, b, cb, kResolution, f.Zeroing());
  ExpectSamePath(a, b);
  ExpectSamePath(ca, cb);
  EXPECT_EQ(sa.motion_checks, sb.motion_checks);
  EXPECT_EQ(sa.pose_queries, sb.pose_queries);
  EXPECT_EQ(sa.pushes, sb.pushes);
}

TEST(DisplacementZeroing, AnExhaustedBudgetOrAnInterruptChangesNothing) {
  Fixture f;
  const Path before = f.Minimised();
  // Zeroing with a budget of `checks` motion checks; the path must come back as it came.
  const auto with_budget = [&](std::uint64_t checks) {
    const WorkBudget budget(StopSignal(), checks);
    Path path = before;
    Path ceiling = RawPath();
    const ZeroingStats stats =
        ZeroDisplacements(*f.checker, f.space, path, ceiling, kResolution, f.Zeroing(), {}, budget);
    EXPECT_TRUE(stats.ended_early);
    EXPECT_EQ(stats.parts_zeroed, 0u);
    ExpectSamePath(path, before);
    return stats;
  };
  with_budget(0);
  // A budget that runs out anywhere during the attempt (which needs `full` checks when
  // nothing stops it): undone, the path as it came.
  // The clip's attempt (slot 0, tried first) alone:
  Path unbounded = before;
  Path unbounded_ceiling = RawPath();
  ZeroingStats free_run;
  ASSERT_TRUE(ZeroPartDisplacement(*f.checker, f.space, unbounded, unbounded_ceiling, 0, kResolution, f.Zeroing(),
                                   nullptr, WorkBudget(), free_run));
  const std::uint64_t full = free_run.motion_checks;
  ASSERT_GT(full, 4u);
  for (const std::uint64_t checks : {std::uint64_t{1}, std::uint64_t{2}, full / 3, full / 2, full - 1}) {
    EXPECT_LE(with_budget(checks).motion_checks, checks + 1) << "asked before each check; budget " << checks;
  }
  {
    const std::atomic<bool> interrupt{true};
    Path path = before;
    Path ceiling = RawPath();
    const ZeroingStats stats =
        ZeroDisplacements(*f.checker, f.space, path, ceiling, kResolution, f.Zeroing(), {}, WorkBudget(StopSignal(&interrupt, std::nullopt)));
    EXPECT_TRUE(stats.ended_early);
    EXPECT_EQ(stats.parts_tried, 0u);
    ExpectSamePath(path, before);
  }
}

TEST(DisplacementZeroing, TheAnalyserIsAskedOnceAndOnlyWhenAPartStillMoves) {
  Fixture f;
  const auto analyser = collision::MakePenetrationAnalyser(f.scene, *f.checker);
  int asked = 0;
  const auto provide = [&]() -> PenetrationDepthAnalyser* {
    ++asked;
    return analyser.get();
  };
  const Path before = f.Minimised();
  Path path = before;
  Path ceiling = RawPath();
  const ZeroingStats stats = ZeroDisplacements(*f.checker, f.space, path, ceiling, kResolution, f.Zeroing(), provide);
  EXPECT_EQ(asked, 1);
  ExpectZeroedClipKeptPin(f, before, path, ceiling, stats);

  // Nothing moved: not asked.
  Path still = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, -8, {V::Zero(), V::Zero()})};
  Path still_ceiling = still;
  asked = 0;
  const ZeroingStats none =
      ZeroDisplacements(*f.checker, f.space, still, still_ceiling, kResolution, f.Zeroing(), provide);
  EXPECT_EQ(asked, 0);
  EXPECT_EQ(none.parts_tried, 0u);
}

// The robot comes up a channel along z and turns along +x at a bend whose ceiling holds a
// stud: the channel's legs are 2.5 wide (0.25 of room each side), leg A is x, y in
// [-1.25, 1.25] up to the ceiling z = 6.25, leg B is y in [-1.25, 1.25], z in [3.75, 6.25]
// along +x. `stud` (active, play 2), x, y in [-0.5, 0.5], z in [6.1, 6.25], intrudes 0.15:
// the corner at z = 5.2 touches it at rest, lowered below z = 5.1 it passes (the floor of
// leg B is 1.45 below). The only way off the stud is down, back along the leg the robot
// came up (sideways the stud spans more than the room) and across the leg it leaves by.
Scene BendScene() {
  return BoxScene({1, 1, 1},
                  {BoxPart("stud", {-0.5, -0.5, 6.1}, {0.5, 0.5, 6.25}, 2.0),
                   BoxPart("a-minus-x", {-3, -3, -12}, {-1.25, 3, 8}),
                   BoxPart("b-floor", {1.25, -3, -12}, {14, 3, 3.75}),
                   BoxPart("ceiling", {-3, -3, 6.25}, {14, 3, 8}),
                   BoxPart("minus-y", {-3, -3, -12}, {14, -1.25, 8}),
                   BoxPart("plus-y", {-3, 1.25, -12}, {14, 3, 8})},
                  {-2, -2, -12}, {12, 2, 7});
}

// Zeroes slot 0 of `path` (ceiling: the path itself) at kResolution and kFine, with no depth
// analyser; returns whether the attempt was kept.
bool ZeroFirstPart(CollisionChecker& checker, const ConfigSpace& space, Path& path, ZeroingStats& stats) {
  Path ceiling = path;
  ZeroingOptions options;
  options.fine_resolution = kFine;
  return ZeroPartDisplacement(checker, space, path, ceiling, 0, kResolution, options, nullptr, WorkBudget(), stats);
}

TEST(DisplacementZeroing, ACornerIsPushedBackAlongTheLegItCameUp) {
  const Scene scene = BendScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions());
  const V up(0, 0, 0.3);
  const Path before = {At(0, 0, -10, {V::Zero()}), At(0, 0, 5.2, {up}), At(10, 0, 5.0, {up})};
  ASSERT_TRUE(VerifyPath(*checker, space, before, kResolution).valid);
  Path path = before;
  ZeroingStats stats;
  ASSERT_TRUE(ZeroFirstPart(*checker, space, path, stats));
  EXPECT_EQ(MaxOffset(path, 0), 0.0);
  EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, path, kFine).valid);
  EXPECT_LT(path[1].robot.position.z(), 5.1) << "the corner lowered";
  EXPECT_EQ(stats.second_attempts, 0u);
}

// A channel along z 2.2 wide along x (walls at x = +-1.1, 0.1 of room each side of the
// upright robot), with `stud` (active, play 2), x in [0.95, 1.1], z in [-0.5, 0.5], across
// the whole of y. The path's middle configuration has the robot turned 3 degrees about y:
// its x extent is then cos 3 + sin 3 = 1.051 either side, so it touches the stud at rest
// and no push clears both the stud and the opposite wall; upright, it touches the stud at
// rest too, but pushed 0.05 along -x it passes both. The second attempt must turn such a
// pose upright (it touches the part being zeroed, which the attempt pushes it off).
TEST(DisplacementZeroing, APoseTiltedAgainstThePartIsTurnedUprightThoughItTouchesThePart) {
  const Scene scene = BoxScene({1, 1, 1},
                               {BoxPart("stud", {0.95, -3, -0.5}, {1.1, 3, 0.5}, 2.0),
                                BoxPart("minus-x", {-3, -3, -3}, {-1.1, 3, 3}),
                                BoxPart("plus-x", {1.1, -3, -3}, {3, 3, 3})},
                               {-2, -2, -12}, {2, 2, 12});
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions());
  const V away(0.2, 0, 0);
  Configuration tilted = At(0, 0, 0, {away});
  tilted.robot.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(3.0 * M_PI / 180.0, V::UnitY()));
  const Path before = {At(0, 0, -10, {V::Zero()}), tilted, At(0, 0, 10, {away})};
  ASSERT_TRUE(VerifyPath(*checker, space, before, kResolution).valid);
  Configuration upright = tilted;
  upright.robot.rotation = Eigen::Quaterniond::Identity();
  upright.offsets = {V::Zero()};
  ASSERT_TRUE(checker->TouchesPart(upright, 0)) << "upright at rest it touches the stud";
  Path path = before;
  ZeroingStats stats;
  ASSERT_TRUE(ZeroFirstPart(*checker, space, path, stats));
  EXPECT_EQ(stats.second_attempts, 1u);
  EXPECT_EQ(stats.upright_zeroed, 1u);
  EXPECT_EQ(MaxOffset(path, 0), 0.0);
  EXPECT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, path, kFine).valid);
}

}  // namespace
}  // namespace nudge
