// path.glb read back with tinygltf: the nodes, their roles and colours, and the animation's
// robot pose and part offsets at key times and between them against the path and nudge's
// own interpolation.

#include "render/gltf_export.h"

#include <atomic>
#include <numbers>

#include <gtest/gtest.h>

#include "core/path/path_timing.h"
#include "core/space/interpolation.h"
#include "render/colour.h"
#include "tests/support/gltf_reading.h"
#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

using nudge::test::ChannelOf;
using nudge::test::LoadGlb;
using nudge::test::NodeNamed;
using nudge::test::SampleChannel;

/// The three-boxes robot turning and rising past the active part, which moves aside.
Path TurningPath() {
  Path path(4);
  const double zs[] = {0, 10, 20, 30};
  const double angle[] = {0, 0.5, 2.0, 3.0};  // radians about z; the last two beyond pi / 2
  const double dx[] = {0, 1.5, -2.0, 0};
  for (int i = 0; i < 4; ++i) {
    path[i].robot.position = Eigen::Vector3d(-25, 0, zs[i]);
    path[i].robot.rotation = RotationFromAxisAngle(Eigen::Vector3d(0.3, 0.1, 1), angle[i]);
    path[i].offsets = {Eigen::Vector3d(dx[i], 0.5 * dx[i], 0)};
  }
  return path;
}

void ExpectRobotAt(const tinygltf::Model& model, int robot, double t, const Pose& expected) {
  const tinygltf::Animation& animation = model.animations.at(0);
  const std::vector<double> p = SampleChannel(model, animation, *ChannelOf(animation, robot, "translation"), t);
  const std::vector<double> q = SampleChannel(model, animation, *ChannelOf(animation, robot, "rotation"), t);
  EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - expected.position).norm(), 0.0, 1e-4) << "t = " << t;
  const Eigen::Quaterniond r(q[3], q[0], q[1], q[2]);
  EXPECT_NEAR(r.angularDistance(expected.rotation), 0.0, 1e-5) << "t = " << t;
}

TEST(GltfExport, NodesRolesAndColours) {
  const Scene scene = test::ThreeBoxes();
  GltfExportStats stats;
  const tinygltf::Model model =
      LoadGlb(PathGlb(scene, TurningPath(), ObstacleInterpolation::kTeleport, {}, &stats));
  ASSERT_EQ(model.nodes.size(), 4u);  // the root, the robot, two parts
  ASSERT_EQ(model.scenes.size(), 1u);
  EXPECT_EQ(model.scenes[0].nodes, std::vector<int>{0});
  EXPECT_EQ(model.nodes[0].children, (std::vector<int>{1, 2, 3}));
  // z up turned to y up: the root maps +z to +y.
  const auto& r = model.nodes[0].rotation;
  const Eigen::Quaterniond root(r[3], r[0], r[1], r[2]);
  EXPECT_NEAR((root * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  const char* names[] = {"robot", "active", "passive"};
  const char* roles[] = {"robot", "active", "passive"};
  const Colour colours[] = {Palette::kRobot, Palette::kActive, Palette::kPassive};
  for (int b = 0; b < 3; ++b) {
    const int node = NodeNamed(model, names[b]);
    ASSERT_EQ(node, b + 1);
    EXPECT_EQ(model.nodes[node].extras.Get("nudge_role").Get<std::string>(), roles[b]);
    const tinygltf::Mesh& mesh = model.meshes.at(model.nodes[node].mesh);
    ASSERT_EQ(mesh.primitives.size(), 1u);
    EXPECT_EQ(model.accessors.at(mesh.primitives[0].indices).count, 36u);  // 12 triangles
    const auto& c = model.materials.at(mesh.primitives[0].material).pbrMetallicRoughness.baseColorFactor;
    EXPECT_EQ(c, (std::vector<double>{colours[b].r, colours[b].g, colours[b].b, colours[b].a})) << names[b];
  }
  EXPECT_EQ(model.nodes[3].extras.Get("play").GetNumberAsDouble(), 0.0);
  EXPECT_EQ(model.nodes[2].extras.Get("play").GetNumberAsDouble(), 3.0);
  EXPECT_EQ(model.nodes[3].translation, (std::vector<double>{25, 0, 0}));  // the passive part's pose
  EXPECT_EQ(stats.triangles_in, 36u);
  EXPECT_EQ(stats.triangles_out, 36u);
  EXPECT_TRUE(stats.simplified.empty());
}

TEST(GltfExport, APassivePartWithItsOwnColourIsDrawnInItAndAnActiveOneInItsRole) {
  Scene scene = test::ThreeBoxes();
  for (Part& p : scene.parts) p.color = Eigen::Vector3d(0.2, 0.5, 0.32);
  const tinygltf::Model model = LoadGlb(PathGlb(scene, TurningPath(), ObstacleInterpolation::kTeleport, {}, nullptr));
  const auto colour_of = [&](const char* name) {
    const tinygltf::Mesh& mesh = model.meshes.at(model.nodes.at(NodeNamed(model, name)).mesh);
    return model.materials.at(mesh.primitives[0].material).pbrMetallicRoughness.baseColorFactor;
  };
  EXPECT_EQ(colour_of("passive"), (std::vector<double>{0.2, 0.5, 0.32, Palette::kPassive.a}));
  const Colour active = Palette::kActive;
  EXPECT_EQ(colour_of("active"), (std::vector<double>{active.r, active.g, active.b, active.a}));
}

TEST(GltfExport, TheAnimationPlaysThePath) {
  const Scene scene = test::ThreeBoxes();
  const Path path = TurningPath();
  for (const ObstacleInterpolation mode : {ObstacleInterpolation::kTeleport, ObstacleInterpolation::kLinear}) {
    SCOPED_TRACE(ToString(mode));
    const tinygltf::Model model = LoadGlb(PathGlb(scene, path, mode));
    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::Animation& animation = model.animations[0];
    ASSERT_EQ(animation.channels.size(), 3u);  // robot translation and rotation, one part
    const int robot = NodeNamed(model, "robot"), active = NodeNamed(model, "active");
    const auto* part = ChannelOf(animation, active, "translation");
    ASSERT_NE(part, nullptr);
    const auto& part_sampler = animation.samplers.at(part->sampler);
    EXPECT_EQ(part_sampler.interpolation, mode == ObstacleInterpolation::kTeleport ? "STEP" : "LINEAR");
    EXPECT_EQ(model.accessors.at(part_sampler.input).count, path.size() + (mode == ObstacleInterpolation::kTeleport));
    const auto* robot_translation = ChannelOf(animation, robot, "translation");
    EXPECT_EQ(model.accessors.at(animation.samplers.at(robot_translation->sampler).input).count, path.size());

    const std::vector<double> times = PathTimes(path, scene.robot.BoundingRadius(), mode);
    for (std::size_t i = 0; i < path.size(); ++i) {
      ExpectRobotAt(model, robot, times[i], path[i].robot);
      const std::vector<double> p = SampleChannel(model, animation, *part, times[i]);
      EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - path[i].offsets[0]).norm(), 0.0, 1e-5) << i;
    }
    // Between keys: nudge's interpolation at the segment's middle (constant speed within
    // a segment, so the middle in time is t = 0.5).
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Configuration mid = Interpolate(path[i], path[i + 1], 0.5, mode);
      const double t = 0.5 * (times[i] + times[i + 1]);
      ExpectRobotAt(model, robot, t, mid.robot);
      const std::vector<double> p = SampleChannel(model, animation, *part, t);
      EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - mid.offsets[0]).norm(), 0.0, 1e-5) << i;
    }
  }
}

TEST(GltfExport, NoPathIsTheSceneAtStartWithoutAnimation) {
  const Scene scene = test::ThreeBoxes();
  const tinygltf::Model model = LoadGlb(PathGlb(scene, {}, ObstacleInterpolation::kTeleport));
  EXPECT_EQ(model.nodes.size(), 4u);
  EXPECT_TRUE(model.animations.empty());
  EXPECT_EQ(model.nodes[1].translation, (std::vector<double>{-25, 0, 0}));
}

TEST(GltfExport, ABodyAboveItsShareOfTheBudgetIsSimplified) {
  Scene scene = test::ThreeBoxes();
  // The passive part as a fine grid of 2 x 60 x 60 triangles on a 10 x 10 square.
  scene.parts[1].mesh = test::Sheet(60, 10.0);
  GltfExportOptions options;
  options.triangle_budget = 2000;
  GltfExportStats stats;
  const tinygltf::Model model = LoadGlb(PathGlb(scene, {}, ObstacleInterpolation::kTeleport, options, &stats));
  EXPECT_EQ(stats.simplified, std::vector<std::string>{"passive"});
  EXPECT_EQ(stats.triangles_in, 12u * 2 + 7200u);
  const int passive = NodeNamed(model, "passive");
  const tinygltf::Mesh& mesh = model.meshes.at(model.nodes[passive].mesh);
  const std::size_t kept = model.accessors.at(mesh.primitives[0].indices).count / 3;
  const std::size_t share = 2000 * 7200 / 7224;  // the budget times its part of the scene
  EXPECT_LE(kept, share);
  EXPECT_GT(kept, share / 4);  // about the finest grid that fits: not far below
  EXPECT_EQ(stats.triangles_out, 24u + kept);
  EXPECT_EQ(model.nodes[passive].extras.Get("simplified_from").GetNumberAsInt(), 7200);
  // The square keeps its extent (the cells' means lie inside it, the corners' cells hold
  // only the corners when the grid divides it finely enough).
  const tinygltf::Accessor& positions = model.accessors.at(mesh.primitives[0].attributes.at("POSITION"));
  EXPECT_NEAR(positions.minValues[0], -5.0, 0.5);
  EXPECT_NEAR(positions.maxValues[1], 5.0, 0.5);
}

// The export asks the stop (issue 22: `nudge plan` builds path.glb after its search, and a
// million-triangle part takes seconds): once it is reached, nothing is returned.
TEST(GltfExport, AReachedStopEndsTheExportWithoutAFile) {
  Scene scene = test::ThreeBoxes();
  scene.parts[1].mesh = test::Sheet(200, 10.0);  // 80,000 triangles: simplified, polled inside
  std::atomic<bool> interrupt{true};
  GltfExportOptions options;
  options.triangle_budget = 2000;
  options.stop = StopSignal(&interrupt, std::nullopt);
  try {
    (void)PathGlb(scene, TurningPath(), ObstacleInterpolation::kTeleport, options);
    ADD_FAILURE() << "PathGlb returned although its stop was reached";
  } catch (const StopRequested& e) {
    EXPECT_EQ(e.Status(), PlanStatus::kInterrupted);
  }
  options.stop = StopSignal(nullptr, StopSignal::Clock::now());  // the deadline passed
  try {
    (void)PathGlb(scene, {}, ObstacleInterpolation::kTeleport, options);
    ADD_FAILURE() << "PathGlb returned past its deadline";
  } catch (const StopRequested& e) {
    EXPECT_EQ(e.Status(), PlanStatus::kTimeout);
  }
  // Not reached: the same file as without a stop.
  interrupt = false;
  options.stop = StopSignal(&interrupt, std::nullopt);
  GltfExportOptions unstopped;
  unstopped.triangle_budget = 2000;
  EXPECT_EQ(PathGlb(scene, TurningPath(), ObstacleInterpolation::kTeleport, options),
            PathGlb(scene, TurningPath(), ObstacleInterpolation::kTeleport, unstopped));
}

}  // namespace
}  // namespace nudge::render
