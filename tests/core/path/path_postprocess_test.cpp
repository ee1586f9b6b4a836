// PostProcessPath end to end on synthetic scenes with hand-known answers: shortcut,
// minimisation and re-verification at 10x together; determinism; refusal; interrupt. Every
// verified path is also judged by FCL at 10x (tests/support/fcl_path_judge.h).

#include "core/path/path_postprocess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/analysis/part_displacement.h"
#include "core/path/path_length.h"
#include "tests/core/box_scenes.h"
#include "tests/support/judged_path.h"

namespace nudge {
namespace {

using testing::At;
using testing::BoxPart;
using testing::BoxScene;
using testing::TabScene;
using V = Eigen::Vector3d;

constexpr double kResolution = 0.05;

/// A raw path as a planner might return it: the robot along the z axis in uneven steps,
/// the tab and the bystander at sampled offsets.
Path RawTabPath() {
  return {At(0, 0, -10, {V::Zero(), V::Zero()}),   At(0, 0, -7, {V(1.2, 2.0, -0.4), V(1, 1, 0)}),
          At(0, 0, -1, {V(2.9, -0.2, 0.1), V(0, -1.5, 1)}), At(0, 0, 3, {V(0.7, 0.1, 2.8), V(0.2, 0, 0)}),
          At(0, 0, 10, {V(2.0, 2.0, 0.0), V(-1, 0, 1)}), At(0, 0, 10, {V::Zero(), V::Zero()})};
}

// Without the zeroing the robot keeps to the raw path's line x = y = 0, along which the tab
// must move 0.5 along +x.
TEST(PathPostprocess, TabPathEndsWithExactlyWhatTheTabMustMove) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const Path raw = RawTabPath();
  PostProcessOptions options;
  options.zero_displacements = false;
  const PostProcessResult r = PostProcessPath(*checker, space, scene, raw, kResolution, 42, options);
  EXPECT_TRUE(r.raw_valid);
  ASSERT_TRUE(r.Verified()) << r.failure;
  judge::ExpectJudgedFree(r.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
  EXPECT_TRUE(r.failure.empty());
  EXPECT_NE(r.status, PlanStatus::kInterrupted);
  EXPECT_EQ(r.raw_waypoints, raw.size());
  EXPECT_DOUBLE_EQ(r.verification_resolution, kResolution / 10);
  EXPECT_LE(RobotPathLength(space, r.path), RobotPathLength(space, raw) + 1e-12);
  EXPECT_LT(r.path.size(), raw.size()) << "collinear waypoints go";
  EXPECT_TRUE(VerifyPath(*checker, space, r.path, kResolution / 10).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, r.path, kResolution).valid);

  const auto parts = SummariseDisplacements(scene, r.path, kResolution);
  EXPECT_GE(parts[0].max_displacement, 0.5);
  EXPECT_LE(parts[0].max_displacement, 0.5 + kResolution);
  EXPECT_TRUE(parts[0].moved);
  EXPECT_EQ(DescribeDirection(parts[0].displacement_at_max), "+x");
  EXPECT_EQ(parts[1].max_displacement, 0.0);
  EXPECT_FALSE(parts[1].moved);
  EXPECT_GT(r.minimiser.evaluations, 0u);
  EXPECT_GT(r.time_s, 0.0);
}

// With the zeroing (the default): the bounds (x in [-2, 2]) leave the robot room to pass
// the tab at x < -0.5, where it touches nothing, so the tab need not move at all; the path
// is still verified at both resolutions and the robot's start and goal stay.
TEST(PathPostprocess, TheZeroingPassesTheTabWhereTheBoundsLeaveRoom) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const Path raw = RawTabPath();
  const PostProcessResult r = PostProcessPath(*checker, space, scene, raw, kResolution, 42);
  ASSERT_TRUE(r.Verified()) << r.failure;
  judge::ExpectJudgedFree(r.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
  EXPECT_EQ(r.zeroing.parts_tried, 1u) << "the bystander is minimised to 0 first";
  EXPECT_EQ(r.zeroing.parts_zeroed, 1u);
  EXPECT_GT(r.zeroing.motion_checks, 0u);
  EXPECT_GT(r.zeroing_time_s, 0.0);
  EXPECT_TRUE(VerifyPath(*checker, space, r.path, kResolution).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, r.path, kResolution / 10).valid);
  const auto parts = SummariseDisplacements(scene, r.path, kResolution);
  EXPECT_EQ(parts[0].max_displacement, 0.0);
  EXPECT_EQ(parts[1].max_displacement, 0.0);
  double min_x = 0.0;
  for (const Configuration& c : r.path) min_x = std::min(min_x, c.robot.position.x());
  EXPECT_LT(min_x, -0.5);
  EXPECT_EQ(r.path.front().robot.position, raw.front().robot.position);
  EXPECT_EQ(r.path.back().robot.position, raw.back().robot.position);
}

TEST(PathPostprocess, SameSeedSameResult) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const Path raw = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(-0.3, 0.5, -6, {V(2.5, 0, 0), V(1, 0, 0)}),
                    At(0.3, -0.5, -2, {V(2.5, 1, 0), V::Zero()}), At(-0.3, 0.5, 2, {V(2.5, 0, 1), V::Zero()}),
                    At(0, 0, 10, {V(2.5, 0, 0), V::Zero()})};
  const PostProcessResult a = PostProcessPath(*checker, space, scene, raw, kResolution, 5);
  const PostProcessResult b = PostProcessPath(*checker, space, scene, raw, kResolution, 5);
  ASSERT_TRUE(a.Verified()) << a.failure;
  judge::ExpectJudgedFree(a.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].robot.position, b.path[i].robot.position);
    EXPECT_EQ(a.path[i].offsets, b.path[i].offsets);
  }
  EXPECT_EQ(a.shortcut.attempts, b.shortcut.attempts);
  EXPECT_EQ(a.minimiser.evaluations, b.minimiser.evaluations);
}

TEST(PathPostprocess, UnrepairablePathIsNotVerifiedAndTheFailureNamesThePart) {
  // The thin wall of path_verifier_test.cpp with no room to go around it.
  const Scene scene = BoxScene({0.1, 0.1, 0.1}, {BoxPart("wall", {4.4, -1, -1}, {4.6, 1, 1})},
                               {-1, 0, 0}, {11, 0, 0});
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const PostProcessResult r =
      PostProcessPath(*checker, space, scene, {At(0, 0, 0, {}), At(10, 0, 0, {})}, 1.0, 1);
  EXPECT_TRUE(r.raw_valid);
  EXPECT_FALSE(r.Verified());
  EXPECT_FALSE(r.first_fine_verification.valid);
  EXPECT_NE(r.failure.find("10x finer resolution"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("touches wall"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("could not be repaired"), std::string::npos) << r.failure;
}

TEST(PathPostprocess, InvalidRawPathSkipsShortcutAndMinimisation) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  // The tab is not moved: the robot's travel hits it.
  const Path raw = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, -5, {V::Zero(), V(1, 0, 0)}),
                    At(0, 0, 10, {V::Zero(), V::Zero()})};
  const PostProcessResult r = PostProcessPath(*checker, space, scene, raw, kResolution, 1);
  EXPECT_FALSE(r.raw_valid);
  EXPECT_EQ(r.shortcut.attempts, 0);
  EXPECT_EQ(r.minimiser.evaluations, 0u);
  EXPECT_FALSE(r.Verified()) << "no offset to re-grow, no detour around a tab across the travel";
  EXPECT_EQ(r.status, PlanStatus::kUnverified);
}

TEST(PathPostprocess, InterruptStopsAndIsNotVerified) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const std::atomic<bool> interrupt{true};
  PostProcessOptions options;
  options.stop = StopSignal(&interrupt, std::nullopt);
  const PostProcessResult r = PostProcessPath(*checker, space, scene, RawTabPath(), kResolution, 1, options);
  EXPECT_EQ(r.status, PlanStatus::kInterrupted);
  EXPECT_FALSE(r.Verified());
  EXPECT_EQ(r.minimiser.evaluations, 0u);
  EXPECT_EQ(r.status, PlanStatus::kInterrupted);
}

// The budget (core/util/work_budget.h) cuts shortcutting and minimisation short, never the
// verification: with no motion checks to spend neither runs and the raw path is verified
// as it is; with a small budget they stop once it is spent (the path stays valid, and is
// verified); a budget never reached changes nothing. Deterministic: checks, not time.
TEST(PathPostprocess, ACheckBudgetCutsImprovementsButNeverVerification) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const Path raw = RawTabPath();
  const PostProcessResult full = PostProcessPath(*checker, space, scene, raw, kResolution, 7);
  ASSERT_TRUE(full.Verified()) << full.failure;
  judge::ExpectJudgedFree(full.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
  EXPECT_FALSE(full.ended_early);
  EXPECT_EQ(full.status, PlanStatus::kSolved);
  const std::uint64_t spent =
      full.shortcut.motion_checks + full.minimiser.motion_checks + full.zeroing.motion_checks;
  ASSERT_GT(spent, 20u);

  PostProcessOptions none;
  none.max_motion_checks = 0;
  const PostProcessResult zero = PostProcessPath(*checker, space, scene, raw, kResolution, 7, none);
  EXPECT_TRUE(zero.ended_early);
  EXPECT_EQ(zero.shortcut.attempts, 0);
  EXPECT_EQ(zero.minimiser.evaluations, 0u);
  ASSERT_TRUE(zero.Verified()) << zero.failure;
  judge::ExpectJudgedFree(zero.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
  EXPECT_EQ(zero.status, PlanStatus::kSolved);
  EXPECT_GT(zero.first_fine_verification.motion_checks, 0u) << "verification still ran";
  EXPECT_TRUE(VerifyPath(*checker, space, zero.path, kResolution / 10).valid);

  PostProcessOptions some;
  some.max_motion_checks = spent / 4;
  const PostProcessResult cut = PostProcessPath(*checker, space, scene, raw, kResolution, 7, some);
  EXPECT_TRUE(cut.ended_early);
  ASSERT_TRUE(cut.Verified()) << cut.failure;
  judge::ExpectJudgedFree(cut.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
  EXPECT_TRUE(VerifyPath(*checker, space, cut.path, kResolution).valid);
  EXPECT_TRUE(VerifyPath(*checker, space, cut.path, kResolution / 10).valid);
  // Each step asks before each attempt, so the budget is overrun by one attempt at most.
  EXPECT_LT(cut.shortcut.motion_checks + cut.minimiser.motion_checks + cut.zeroing.motion_checks, spent);
  EXPECT_LE(RobotPathLength(space, cut.path), RobotPathLength(space, raw) + 1e-12);

  PostProcessOptions plenty;
  plenty.max_motion_checks = spent * 10;
  const PostProcessResult same = PostProcessPath(*checker, space, scene, raw, kResolution, 7, plenty);
  EXPECT_FALSE(same.ended_early);
  ASSERT_EQ(same.path.size(), full.path.size());
  for (std::size_t i = 0; i < same.path.size(); ++i) {
    EXPECT_EQ(same.path[i].robot.position, full.path[i].robot.position) << i;
    EXPECT_EQ(same.path[i].offsets, full.path[i].offsets) << i;
  }
}

// A deadline already past: the same as an exhausted check budget (shortcutting and
// minimisation skipped, verification run). No clock is waited on.
TEST(PathPostprocess, APastDeadlineStillVerifies) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  PostProcessOptions options;
  options.stop = StopSignal(nullptr, StopSignal::Clock::now() - std::chrono::seconds(1));
  const PostProcessResult r = PostProcessPath(*checker, space, scene, RawTabPath(), kResolution, 7, options);
  EXPECT_TRUE(r.ended_early);
  EXPECT_EQ(r.shortcut.attempts, 0);
  EXPECT_EQ(r.minimiser.evaluations, 0u);
  EXPECT_TRUE(r.Verified()) << r.failure;
  EXPECT_EQ(r.status, PlanStatus::kSolved);
  judge::ExpectJudgedFree(r.path, scene, space.InterpolationMode(), kResolution, checker->ContactTolerance());
}

// The checker's stop reached (the command's deadline, CollisionChecker::SetStop): every
// motion check is cut short, never free, so no verification passes and the run's status
// says the time limit, never solved. The same path verifies once the stop is lifted.
TEST(PathPostprocess, ACutShortVerificationIsATimeoutNeverSolved) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  checker->SetStop(StopSignal(nullptr, StopSignal::Clock::now() - std::chrono::seconds(1)));
  const Path raw = RawTabPath();
  const MotionCheck m = checker->CheckMotion(raw[0], raw[1], space.InterpolationMode(), kResolution);
  EXPECT_TRUE(m.cut_short);
  EXPECT_FALSE(m.free);
  EXPECT_TRUE(m.contacts.Empty());
  const PathVerification v = VerifyPath(*checker, space, raw, kResolution);
  EXPECT_TRUE(v.cut_short);
  EXPECT_FALSE(v.valid);
  EXPECT_TRUE(v.defects.empty()) << "a cut check is no defect";

  const PostProcessResult r = PostProcessPath(*checker, space, scene, raw, kResolution, 7, {});
  EXPECT_FALSE(r.Verified());
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(FinalStatus(PlanStatus::kSolved, &r), PlanStatus::kTimeout);

  std::atomic<bool> interrupt{true};
  checker->SetStop(StopSignal(&interrupt, std::nullopt));
  EXPECT_EQ(PostProcessPath(*checker, space, scene, raw, kResolution, 7, {}).status, PlanStatus::kInterrupted);

  checker->SetStop(StopSignal());
  EXPECT_EQ(PostProcessPath(*checker, space, scene, raw, kResolution, 7, {}).status, PlanStatus::kSolved);
}

TEST(PathPostprocess, FinalStatusCombinesSearchAndPostProcessing) {
  PostProcessResult post;
  post.status = PlanStatus::kSolved;
  EXPECT_EQ(FinalStatus(PlanStatus::kTimeout, &post), PlanStatus::kTimeout);
  EXPECT_EQ(FinalStatus(PlanStatus::kNodeLimit, nullptr), PlanStatus::kNodeLimit);
  EXPECT_EQ(FinalStatus(PlanStatus::kSolved, nullptr), PlanStatus::kUnverified);
  EXPECT_EQ(FinalStatus(PlanStatus::kSolved, &post), PlanStatus::kSolved);
  post.status = PlanStatus::kUnverified;
  EXPECT_EQ(ToString(FinalStatus(PlanStatus::kSolved, &post)), "unverified");
  post.status = PlanStatus::kInterrupted;
  EXPECT_EQ(ToString(FinalStatus(PlanStatus::kSolved, &post)), "interrupted");
}

TEST(PathPostprocess, DescribeDefectNamesPartsAndPlaces) {
  const Scene scene = TabScene();
  PathDefect d;
  d.kind = PathDefect::Kind::kSegmentInCollision;
  d.index = 3;
  d.fraction = 0.42;
  d.contacts.active = {0, 1};
  EXPECT_EQ(DescribeDefect(d, scene), "segment 3 (configurations 3 to 4) touches tab, bystander at t = 0.42");
  d.kind = PathDefect::Kind::kStartInCollision;
  EXPECT_EQ(DescribeDefect(d, scene), "the first configuration touches tab, bystander");
}

}  // namespace
}  // namespace nudge
