// Displacement minimisation on synthetic box scenes whose answers are known by hand
// (tests/core/box_scenes.h), with both collision backends.

#include "core/path/displacement_minimiser.h"

#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/analysis/part_displacement.h"
#include "core/path/path_verifier.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using testing::At;
using testing::TabScene;
using Backend = collision::Backend;
using V = Eigen::Vector3d;

class MinimiserTest : public ::testing::TestWithParam<Backend> {
 protected:
  PlannerOptions Options(ObstacleInterpolation mode) const {
    PlannerOptions o;
    o.interpolation = mode;
    return o;
  }
};

constexpr double kResolution = 0.05;

TEST_P(MinimiserTest, TabShrinksToWhatItMustMoveAndTheBystanderToZero) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, GetParam());
  const ConfigSpace space = ConfigSpace::FromScene(scene, Options(ObstacleInterpolation::kTeleport));
  // Offsets as a sampler might leave them: the tab pushed along +x but also along y and z,
  // the bystander displaced although nothing needs it, even at the start.
  Path path = {At(0, 0, -10, {V::Zero(), V(0.3, 0, 0)}),
               At(0, 0, 0, {V(0.8, -2.0, 2.0), V(0.5, 1.0, -1.2)}),
               At(0, 0, 10, {V(1.5, 0.5, 0.5), V(-1, 0, 0)}),
               At(0, 0, 10, {V::Zero(), V::Zero()})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  const Path before = path;

  const MinimiserStats stats = MinimiseDisplacements(*checker, space, path, kResolution);
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  ASSERT_EQ(path.size(), before.size());
  for (std::size_t j = 0; j < path.size(); ++j)
    EXPECT_EQ(path[j].robot.position, before[j].robot.position) << "robot poses never change";

  // The robot's +x face is at x = 1, the tab's -x face at 0.5: the tab must move 0.5 + tol
  // along +x on both segments through it, and that is all.
  const auto parts = SummariseDisplacements(scene, path, kResolution);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "tab");
  EXPECT_GE(parts[0].max_displacement, 0.5);
  EXPECT_LE(parts[0].max_displacement, 0.5 + stats.tolerance + 1e-9);
  EXPECT_TRUE(parts[0].moved);
  EXPECT_EQ(DescribeDirection(parts[0].displacement_at_max), "+x");
  for (std::size_t j : {1u, 2u}) {
    EXPECT_NEAR(path[j].offsets[0].x(), 0.5, stats.tolerance + 1e-9) << j;
    EXPECT_EQ(path[j].offsets[0].y(), 0.0) << j;
    EXPECT_EQ(path[j].offsets[0].z(), 0.0) << j;
  }
  EXPECT_EQ(parts[1].name, "bystander");
  EXPECT_EQ(parts[1].max_displacement, 0.0);
  EXPECT_FALSE(parts[1].moved);
  EXPECT_GE(stats.offsets_zeroed, 3u) << "the bystander at configurations 0, 1, 2";
  EXPECT_GE(stats.passes, 1);
  EXPECT_LE(stats.passes, MinimiserOptions{}.max_passes);
}

TEST_P(MinimiserTest, LinearInterpolationNeedsTheOffsetWhereTheRobotMeetsTheTab) {
  // With linear interpolation from offset 0 at z = -10 to o at z = 10, the tab is at t o
  // when the robot is at z = -10 + 20 t; the robot's z range [z - 1, z + 1] meets the tab's
  // [-0.5, 0.5] from t = 0.425 on, where 0.5 + 0.425 o_x must clear x = 1:
  // o_x = 0.5 / 0.425 = 1.17647 (less a sampling error of about 1 / n of the segment).
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, GetParam());
  const ConfigSpace space = ConfigSpace::FromScene(scene, Options(ObstacleInterpolation::kLinear));
  Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 10, {V(2.5, 0, 0), V::Zero()}),
               At(0, 0, 10, {V::Zero(), V::Zero()})};
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  MinimiseDisplacements(*checker, space, path, kResolution);
  ASSERT_TRUE(VerifyPath(*checker, space, path, kResolution).valid);
  EXPECT_NEAR(path[1].offsets[0].x(), 0.5 / 0.425, 0.02);
  EXPECT_EQ(path[1].offsets[0].y(), 0.0);
  EXPECT_EQ(path[1].offsets[1], V::Zero());
}

TEST_P(MinimiserTest, SeedsLeaveTheLocalMinimumOfAnOffsetPointingTheWrongWay) {
  // The robot stops at z = 0 (its top at z = 1): the tab clears it either by rising
  // above z = 1 (dz = 1.5) or by moving 0.5 along +x. Shrinking the sampled (0, 0, 2)
  // along its own axis ends at dz = 1.5; restarting along +x finds 0.5.
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, GetParam());
  const ConfigSpace space = ConfigSpace::FromScene(scene, Options(ObstacleInterpolation::kTeleport));
  const Path raw = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 0, {V(0, 0, 2.0), V::Zero()})};
  ASSERT_TRUE(VerifyPath(*checker, space, raw, kResolution).valid);

  MinimiserOptions no_seeds;
  no_seeds.seeds = false;
  Path local = raw;
  const MinimiserStats s1 = MinimiseDisplacements(*checker, space, local, kResolution, no_seeds);
  EXPECT_NEAR(local[1].offsets[0].z(), 1.5, s1.tolerance + 1e-9);
  EXPECT_EQ(local[1].offsets[0].x(), 0.0);

  Path seeded = raw;
  const MinimiserStats s2 = MinimiseDisplacements(*checker, space, seeded, kResolution);
  ASSERT_TRUE(VerifyPath(*checker, space, seeded, kResolution).valid);
  EXPECT_NEAR(seeded[1].offsets[0].x(), 0.5, s2.tolerance + 1e-9);
  EXPECT_GE(seeded[1].offsets[0].x(), 0.5);
  EXPECT_EQ(seeded[1].offsets[0].z(), 0.0);
}

TEST_P(MinimiserTest, InterruptLeavesTheOffsetsAlone) {
  const Scene scene = TabScene();
  const auto checker = collision::MakeChecker(scene, GetParam());
  const ConfigSpace space = ConfigSpace::FromScene(scene, Options(ObstacleInterpolation::kTeleport));
  Path path = {At(0, 0, -10, {V::Zero(), V::Zero()}), At(0, 0, 10, {V(2, 0, 0), V(1, 0, 0)})};
  const Path before = path;
  const std::atomic<bool> interrupt{true};
  const MinimiserStats stats = MinimiseDisplacements(*checker, space, path, kResolution, {}, WorkBudget(StopSignal(&interrupt, std::nullopt)));
  EXPECT_EQ(stats.evaluations, 0u);
  EXPECT_EQ(path[1].offsets, before[1].offsets);
}

INSTANTIATE_TEST_SUITE_P(Backends, MinimiserTest, ::testing::Values(Backend::kBullet, Backend::kFcl),
                         [](const auto& info) { return collision::ToString(info.param); });

}  // namespace
}  // namespace nudge

// The bundled scenes' witness paths (models/*/README.md, "Witness path"): the robot keeps
// 0.1 mm from the walls where it binds and every part sits at its witness offset, 0.1 mm
// more than it needs. Minimisation must bring each part that binds to what it needs there
// ("needed there", along its escape direction) and every other part to zero.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/path/path_postprocess.h"
#include "core/plan/planner.h"
#include "core/geometry/pose.h"
#include "core/scene/scene_loader.h"
#include "tools/bench/expected_outcome.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> Table(const std::string& text, const std::string& first_header) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("| " + first_header + " |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    if (line.rfind("| ---", 0) == 0) continue;
    if (line.rfind("|", 0) != 0) break;
    rows.push_back(MarkdownRowCells(line));
  }
  return rows;
}

Eigen::Vector3d Triple(const std::string& text) {
  Eigen::Vector3d v;
  char comma;
  std::istringstream in(text);
  in >> v.x() >> comma >> v.y() >> comma >> v.z();
  return v;
}

class WitnessTest : public ::testing::TestWithParam<std::string> {};

TEST_P(WitnessTest, MinimisedWitnessPathNeedsWhatTheReadmeSays) {
  const fs::path dir = fs::path(NUDGE_SOURCE_DIR) / "models" / GetParam();
  std::ifstream in(dir / "README.md");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string readme = buffer.str();
  const Scene scene = LoadScene(dir / "scene.yaml");
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  const ConfigSpace space = ConfigSpace::FromScene(scene, PlannerOptions{});
  const double resolution = DefaultResolution(scene);

  std::vector<Eigen::Vector3d> witness(space.PartCount(), Eigen::Vector3d::Zero());
  const auto active = scene.ActivePartIndices();
  for (const auto& row : Table(readme, "part | witness offset (mm)")) {
    const int part = scene.FindPart(row.at(0));
    ASSERT_GE(part, 0) << row.at(0);
    witness[*space.OffsetIndexOfPart(static_cast<std::size_t>(part))] = Triple(row.at(1));
  }
  Path path;
  for (const auto& row : Table(readme, "step")) {
    Configuration c;
    c.robot.position = Triple(row.at(1));
    const Eigen::Vector3d rpy = Triple(row.at(2));
    c.robot.rotation = RotationFromRpyDeg(rpy.x(), rpy.y(), rpy.z());
    c.offsets = witness;
    path.push_back(c);
  }
  ASSERT_GE(path.size(), 2u);
  ASSERT_TRUE(VerifyPath(*checker, space, path, resolution).valid) << "the witness path is valid";

  const MinimiserStats stats = MinimiseDisplacements(*checker, space, path, resolution);
  ASSERT_TRUE(VerifyPath(*checker, space, path, resolution).valid);
  const auto parts = SummariseDisplacements(scene, path, resolution);

  std::map<std::string, std::pair<Eigen::Vector3d, double>> binding;  // escape direction, needed
  for (const auto& row : Table(readme, "part | binding robot position (mm)"))
    binding[row.at(0)] = {Triple(row.at(3)), std::stod(row.at(4))};
  ASSERT_FALSE(binding.empty()) << "every bundled scene has a part that must move";
  std::size_t checked = 0;
  for (const PartDisplacement& d : parts) {
    if (!binding.count(d.name)) {
      EXPECT_EQ(d.max_displacement, 0.0) << d.name << " need not move on the witness path";
      EXPECT_FALSE(d.moved) << d.name;
      continue;
    }
    const auto& [escape, needed] = binding.at(d.name);
    EXPECT_GE(d.max_displacement, needed - 1e-6) << d.name;
    EXPECT_LE(d.max_displacement, needed + stats.tolerance + 1e-6) << d.name;
    EXPECT_GT(d.displacement_at_max.normalized().dot(escape), 0.999) << d.name << " along "
                                                                     << escape.transpose();
    EXPECT_TRUE(d.moved) << d.name;
    ++checked;
  }
  EXPECT_EQ(checked, binding.size());

  // The whole post-processing without the shortcut (which would straighten the path and
  // change what it needs): verified at 10x, and what each part needs stays within the
  // resolution of the README's value.
  PostProcessOptions options;
  options.shortcut = false;
  Path raw;
  for (const auto& c : path) {
    raw.push_back(c);
    raw.back().offsets = witness;
  }
  const PostProcessResult post = PostProcessPath(*checker, space, scene, raw, resolution, 1, options);
  ASSERT_TRUE(post.Verified()) << post.failure;
  for (const PartDisplacement& d : SummariseDisplacements(scene, post.path, resolution)) {
    if (!binding.count(d.name)) {
      EXPECT_EQ(d.max_displacement, 0.0) << d.name;
      continue;
    }
    EXPECT_GE(d.max_displacement, binding.at(d.name).second - 1e-6) << d.name;
    EXPECT_LE(d.max_displacement, binding.at(d.name).second + resolution) << d.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, WitnessTest,
                         ::testing::Values("fig1-screws", "slot-tab", "pins-1", "pins-2", "pins-4",
                                           "pins-8", "rotate-slot", "channel-bends", "key-turn",
                                           "decoys-16", "bugtrap-flap"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace nudge
