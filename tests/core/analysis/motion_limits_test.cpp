// The up-front resolution check (core/analysis/motion_limits.h) on the slab scene: a unit
// cube robot from z = -5 to z = 5 through a passive 60 x 60 x 1 slab across the bounds.
// The longest motion and the finest resolution are computed here by hand; the refusal
// names what set the resolution, with the line the scene file gave it at.

#include "core/analysis/motion_limits.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/util/input_error.h"
#include "core/space/interpolation.h"
#include "core/plan/planner.h"
#include "core/solve/play_level.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_loader.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

/// A closed box [-h, h] as an OBJ file.
void WriteBoxObj(const fs::path& file, const Eigen::Vector3d& h) {
  std::ofstream out(file);
  for (int i = 0; i < 8; ++i)
    out << "v " << ((i & 1) ? h.x() : -h.x()) << " " << ((i & 2) ? h.y() : -h.y()) << " "
        << ((i & 4) ? h.z() : -h.z()) << "\n";
  out << "f 1 3 2\nf 2 3 4\nf 1 2 5\nf 2 6 5\nf 1 5 3\nf 3 5 7\n"
         "f 2 4 6\nf 4 8 6\nf 3 7 4\nf 4 7 8\nf 5 6 7\nf 6 8 7\n";
}

class SlabScene : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nudge_motion_limits_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    WriteBoxObj(dir_ / "cube.obj", {0.5, 0.5, 0.5});
    WriteBoxObj(dir_ / "slab.obj", {30, 30, 0.5});
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The slab scene with `robot_extra` lines after the robot's mesh, `slab_extra` after
  /// the slab's and `planner` as the planner block's lines.
  Scene Load(const std::string& robot_extra = "", const std::string& slab_extra = "",
             const std::string& planner = "") const {
    const std::string yaml = "format: 1\n"            // 1
                             "units: mm\n"            // 2
                             "robot:\n"               // 3
                             "  mesh: cube.obj\n" +   // 4
                             robot_extra +            // 5 when given
                             "  start: {position: [0, 0, -5]}\n"
                             "  goal: {position: [0, 0, 5]}\n"
                             "parts:\n"
                             "  - name: slab\n"
                             "    mesh: slab.obj\n" +
                             slab_extra +
                             "bounds: {min: [-30, -30, -6], max: [30, 30, 6]}\n" +
                             (planner.empty() ? "" : "planner:\n" + planner);
    return ParseSceneYaml(yaml, "slab.yaml", dir_);
  }

  fs::path dir_;
};

const double kRadius = std::sqrt(0.75);
const double kDiagonal = std::sqrt(60.0 * 60.0 + 60.0 * 60.0 + 12.0 * 12.0);

/// The InputError `f` throws (fails the test when it throws none).
template <typename F>
InputError Refusal(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", std::nullopt, "", "");
}

TEST_F(SlabScene, LongestMotionIsTheBoundsDiagonalPlusHalfATurn) {
  const Scene scene = Load("", "    play: 0.25\n");
  const double teleport = kDiagonal + std::numbers::pi * kRadius;
  EXPECT_NEAR(LongestMotion(scene, ObstacleInterpolation::kTeleport), teleport * (1 + 1e-6), 1e-9);
  EXPECT_NEAR(LongestMotion(scene, ObstacleInterpolation::kLinear), (teleport + 0.5) * (1 + 1e-6), 1e-9);
  EXPECT_EQ(FinestCheckFactor(), 10);
  EXPECT_NEAR(FinestResolution(scene, ObstacleInterpolation::kTeleport),
              teleport * (1 + 1e-6) * 10 / static_cast<double>(kMaxMotionPoses), 1e-15);
}

TEST_F(SlabScene, CommandLineResolutionTooFineIsRefusedWithTheFinestOne) {
  const Scene scene = Load();
  const ResolutionOrigin cli{"", std::nullopt, "--resolution", ""};
  for (const double resolution : {1e-9, 1e-12}) {
    const InputError e = Refusal(
        [&] { CheckResolution(scene, ObstacleInterpolation::kTeleport, resolution, cli); });
    EXPECT_EQ(e.key(), "--resolution");
    EXPECT_NE(e.message().find("is too fine for this scene"), std::string::npos) << e.what();
    // 88.4 mm at a tenth of 1e-9: 8.84e11 poses; the finest: 88.4 * 10 / 1e8, rounded up.
    EXPECT_NE(e.message().find("its longest motion, 88.4 mm"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("the finest resolution for this scene is 8.85e-06 mm"), std::string::npos)
        << e.what();
  }
  EXPECT_NE(std::string(Refusal([&] {
                          CheckResolution(scene, ObstacleInterpolation::kTeleport, 1e-9, cli);
                        }).what())
                .find("--resolution: 1e-09 mm is too fine"),
            std::string::npos);
  // The finest resolution as printed is accepted; a little finer is not.
  CheckResolution(scene, ObstacleInterpolation::kTeleport, 8.85e-6, cli);
  EXPECT_THROW(CheckResolution(scene, ObstacleInterpolation::kTeleport, 8.8e-6, cli), InputError);
  // At the finest resolution the longest motion's 10x count is within the limit.
  EXPECT_LE(StepsFor(LongestMotion(scene, ObstacleInterpolation::kTeleport), 8.85e-7), kMaxMotionPoses);
}

TEST_F(SlabScene, ResolutionThatIsNotAPositiveNumberIsRefused) {
  const Scene scene = Load();
  const ResolutionOrigin cli{"", std::nullopt, "--resolution", ""};
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    const InputError e =
        Refusal([&] { CheckResolution(scene, ObstacleInterpolation::kTeleport, bad, cli); });
    EXPECT_NE(e.message().find("a resolution must be a finite number > 0"), std::string::npos) << e.what();
  }
}

TEST_F(SlabScene, SceneKeyIsNamedWithItsLine) {
  // planner: on line 11, resolution on 12.
  const Scene scene = Load("", "", "  resolution: 1e-9\n");
  const InputError e = Refusal([&] { CheckedResolution(scene, scene.planner, false); });
  EXPECT_EQ(e.file(), "slab.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "planner.resolution");
  // The command line wins over the scene: then --resolution is named.
  PlannerOptions given = scene.planner;
  given.resolution = 1e-10;
  EXPECT_EQ(Refusal([&] { CheckedResolution(scene, given, true); }).key(), "--resolution");
}

TEST_F(SlabScene, DefaultFromATinyPlayNamesThePart) {
  // The slab active with play 1e-12 (line 10): the default resolution 1e-13.
  const Scene scene = Load("", "    play: 1e-12\n");
  EXPECT_DOUBLE_EQ(DefaultResolution(scene), 1e-13);
  const InputError e = Refusal([&] { CheckedResolution(scene, scene.planner, false); });
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.key(), "parts[0].play");
  EXPECT_NE(e.message().find("play / 10 of part \"slab\""), std::string::npos) << e.what();
  // Set by --active instead: that is named.
  Scene overridden = Load("", "    play: 0.5\n");
  ApplyActiveOverrides(overridden, {{"slab", 1e-12}});
  const InputError active = Refusal([&] { CheckedResolution(overridden, overridden.planner, false); });
  EXPECT_EQ(active.key(), "--active");
  EXPECT_EQ(active.file(), "");
  // By a study's play level: the option given.
  EXPECT_EQ(Refusal([&] { CheckedResolution(scene, scene.planner, false, "--plays"); }).key(), "--plays");
  // A coarser resolution given explicitly is accepted whatever the play.
  PlannerOptions coarse = scene.planner;
  coarse.resolution = 1e-3;
  EXPECT_EQ(CheckedResolution(scene, coarse, true), 1e-3);
}

TEST_F(SlabScene, DefaultFromATinyRobotNamesItsScaleOrMesh) {
  // scale on line 5 (1e-6, the smallest the reader accepts): the robot's radius 8.66e-7,
  // the default resolution 8.66e-9.
  const Scene scaled = Load("  scale: 1e-6\n");
  const InputError e = Refusal([&] { CheckedResolution(scaled, scaled.planner, false); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "robot.scale");
  EXPECT_NE(e.message().find("bounding radius 8.66e-07 / 100"), std::string::npos) << e.what();
  // No scale key: the mesh (line 4) sets the radius. Here the default is fine.
  const Scene plain = Load();
  const ResolutionOrigin origin = OriginOfResolution(plain, plain.planner, false);
  EXPECT_EQ(origin.key, "robot.mesh");
  EXPECT_EQ(origin.line, 4);
  EXPECT_DOUBLE_EQ(CheckedResolution(plain, plain.planner, false), kRadius / 100);
}

TEST_F(SlabScene, CheckSaysWhatSetTheResolutionAndTheFinest) {
  const Scene scene = Load("", "    play: 0.25\n");
  const std::string line = DescribeResolution(scene, scene.planner, OriginOfResolution(scene, scene.planner, false));
  EXPECT_EQ(line.rfind("0.00866 mm (the default resolution, the robot's bounding radius 0.866 / 100: robot.mesh at line 4)", 0), 0u)
      << line;
  EXPECT_NE(line.find("the finest this scene allows is 8.85e-06 mm"), std::string::npos) << line;
}

TEST_F(SlabScene, PlayLevelRefusesBeforeBuildingAChecker) {
  // A min-play level or a necessity test run with a resolution too fine for it throws
  // (the commands check the scene first, so this is the second line of defence).
  const Scene scene = Load("", "    play: 0.5\n");
  PlannerOptions o = scene.planner;
  o.resolution = 1e-9;
  const CheckerFactory never = [](const Scene&) -> std::unique_ptr<CollisionChecker> {
    ADD_FAILURE() << "a checker was built for a refused level";
    return nullptr;
  };
  EXPECT_THROW(RunPlayLevel(scene, {0.25}, o, never, LevelSettings{}, 0), InputError);
}

}  // namespace
}  // namespace nudge
