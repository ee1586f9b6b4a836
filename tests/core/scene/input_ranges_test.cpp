// Tests of core/scene/input_ranges.h: the table's ranges as the readers apply them (the YAML
// scene, the OMPL.app .cfg, --active), each edge accepted and the next number refused with
// its key and line; and the reason for the limits: at their extremes the planner's
// arithmetic and the collision checker stay finite (a huge but finite number used to reach
// CollisionChecker::CheckConfiguration as a non-finite pose and abort).

#include "core/scene/input_ranges.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "collision/make_checker.h"
#include "core/space/config_space.h"
#include "core/util/input_error.h"
#include "core/util/isolated_call.h"
#include "core/scene/ompl_cfg.h"
#include "core/plan/planner.h"
#include "core/scene/scene_file.h"
#include "core/scene/scene_loader.h"
#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

/// The closed cube [-h, h]^3 as OBJ text: its radius about the origin is h * sqrt(3).
std::string CubeObj(double h) {
  std::string text;
  for (int i = 0; i < 8; ++i)
    text += "v " + ranges::FormatNumber((i & 1) ? h : -h) + " " + ranges::FormatNumber((i & 2) ? h : -h) +
            " " + ranges::FormatNumber((i & 4) ? h : -h) + "\n";
  // testing::Box's triangles, 1-based.
  for (const auto& t : testing::Box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()).triangles)
    text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
            std::to_string(t[2] + 1) + "\n";
  return text;
}

/// A scene of two unit cubes [-1, 1]^3 (so its size S is sqrt(3)): `@START@`, `@PLAY@`,
/// `@SCALE@` (the part's) and `@PLANNER@` are replaced by the test.
const std::string kScene = R"(format: 1
units: mm
robot:
  mesh: cube.obj
  start: {position: [@START@, 0, -5]}
  goal: {position: [0, 0, 5]}
parts:
  - name: tab
    mesh: cube.obj
    scale: @SCALE@
    play: @PLAY@
bounds: {min: [-20, -20, -20], max: [20, 20, 20]}
planner: {@PLANNER@}
)";

const double kLimit = ranges::kSceneSizeFactor * std::sqrt(3.0);  // of kScene

std::string Text(double value) { return ranges::FormatNumber(value); }
double Above(double value) { return std::nextafter(value, std::numeric_limits<double>::infinity()); }

class InputRanges : public ::testing::Test {
 protected:
  InputRanges() : dir_(fs::temp_directory_path() / ("nudge-input-ranges-" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    Write("cube.obj", CubeObj(1.0));
    // Well-formed YAML only here: the parser's child-process guard would only cost time.
    SetParserIsolation(false);
  }
  ~InputRanges() override {
    SetParserIsolation(true);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }

  Scene Parse(const std::string& start = "0", const std::string& play = "0.5",
              const std::string& planner = "", const std::string& scale = "1") const {
    std::string text = kScene;
    for (const auto& [key, value] :
         {std::pair<std::string, std::string>{"@START@", start}, {"@PLAY@", play},
          {"@PLANNER@", planner}, {"@SCALE@", scale}})
      text.replace(text.find(key), key.size(), value);
    return ParseSceneYaml(text, "scene.yaml", dir_);
  }

  /// The error `f` throws; a failure when it throws none.
  static InputError ErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", std::nullopt, "", "");
  }

  fs::path dir_;
};

TEST(Underflows, TellsTinyNonZeroTextFromZeroText) {
  EXPECT_TRUE(ranges::Underflows("1e-400", 0.0));
  EXPECT_TRUE(ranges::Underflows("-1e-400", -0.0));
  EXPECT_TRUE(ranges::Underflows("1e-310", 1e-310));  // a denormal
  EXPECT_FALSE(ranges::Underflows("2.3e-308", 2.3e-308));
  EXPECT_FALSE(ranges::Underflows("0", 0.0));
  EXPECT_FALSE(ranges::Underflows("-0.0", -0.0));
  EXPECT_FALSE(ranges::Underflows("0e-400", 0.0));
  EXPECT_FALSE(ranges::Underflows("5", 5.0));
}

TEST(SceneSizeOf, IsTheLargestDistanceOfAMeshVertexFromItsBodysOrigin) {
  Scene scene = testing::BoxScene(Eigen::Vector3d::Ones(), {testing::BoxPart("p", {0, 0, 0}, {3, 4, 12})},
                                  Eigen::Vector3d::Constant(-20), Eigen::Vector3d::Constant(20));
  EXPECT_DOUBLE_EQ(ranges::SceneSizeOf(scene), 13.0);  // |(3, 4, 12)|
  scene.parts[0].pose.position = {100, 0, 0};         // poses do not count: the meshes do
  EXPECT_DOUBLE_EQ(ranges::MaxSceneLength(scene), 13e9);
}

TEST_F(InputRanges, PositionsAndPlaysMayReachTheirLimitAndNoFurther) {
  EXPECT_EQ(Parse(Text(kLimit)).robot.start.position.x(), kLimit);
  EXPECT_EQ(Parse(Text(-kLimit)).robot.start.position.x(), -kLimit);
  EXPECT_EQ(Parse("0", Text(kLimit)).parts[0].play, kLimit);

  const InputError start = ErrorOf([&] { Parse(Text(Above(kLimit))); });
  EXPECT_EQ(start.line(), 5);
  EXPECT_EQ(start.key(), "robot.start.position[0]");
  EXPECT_EQ(start.message(),
            "must be at most 1.732e+09 mm in magnitude (1e+09 times the scene's size, 1.732 mm: the "
            "largest distance of a mesh vertex from its body's origin), got \"" + Text(Above(kLimit)) + "\"");
  const InputError play = ErrorOf([&] { Parse("0", "1e300"); });
  EXPECT_EQ(play.line(), 11);
  EXPECT_EQ(play.key(), "parts[0].play");
}

TEST_F(InputRanges, TheLimitFollowsTheScaledMeshes) {
  // The part scaled by 10: S = 10 sqrt(3), read after the meshes.
  EXPECT_EQ(Parse(Text(10 * kLimit), "0.5", "", "10").robot.start.position.x(), 10 * kLimit);
  EXPECT_EQ(ErrorOf([&] { Parse(Text(Above(10 * kLimit)), "0.5", "", "10"); }).key(),
            "robot.start.position[0]");
}

TEST_F(InputRanges, APlayThatUnderflowsIsRefusedNotPassive) {
  EXPECT_FALSE(Parse("0", "0").parts[0].Active());
  const InputError e = ErrorOf([&] { Parse("0", "1e-400"); });
  EXPECT_EQ(e.key(), "parts[0].play");
  EXPECT_EQ(e.message(),
            "must be 0 or at least 2.2e-308 in magnitude (a smaller non-zero number underflows), got "
            "\"1e-400\"");
}

TEST_F(InputRanges, ScaleAdmitsUnitConversionsAndNoMore) {
  for (const char* scale : {"1e-6", "0.001", "25.4", "-1000", "1e6", "[1e-6, 1, -1e6]"})
    EXPECT_NO_THROW(Parse("0", "0.5", "", scale)) << scale;
  for (const char* scale : {"9.99e-7", "1.000001e6", "1e300", "[1, 1e-9, 1]"}) {
    const InputError e = ErrorOf([&] { Parse("0", "0.5", "", scale); });
    EXPECT_EQ(e.line(), 10) << scale;
    EXPECT_NE(e.message().find("from 1e-06 to 1e+06 in magnitude"), std::string::npos) << e.message();
  }
}

TEST_F(InputRanges, MeshCoordinatesAfterScaleStayWithin1e15) {
  Write("cube.obj", CubeObj(1e10));  // 1e10 and 1e15 are exact in the float assimp reads
  EXPECT_NO_THROW(Parse("0", "0.5", "", "1e5"));  // 1e15: the limit itself
  const InputError e = ErrorOf([&] { Parse("0", "0.5", "", "2e5"); });
  EXPECT_EQ(e.key(), "parts[0].scale");
  EXPECT_NE(e.message().find("has a coordinate of 2e+15: mesh coordinates must be at most 1e+15"),
            std::string::npos)
      << e.message();
  Write("cube.obj", CubeObj(2e15));  // too large without any scale: the mesh is blamed
  EXPECT_EQ(ErrorOf([&] { Parse(); }).key(), "robot.mesh");
}

TEST_F(InputRanges, PlannerSettingsHaveTheirRanges) {
  struct Edge {
    std::string key, largest, beyond, smallest, below;
  };
  const Edge edges[] = {
      {"threads", "256", "257", "1", "0"},
      {"obstacle_weight", "1e12", "1.0000001e12", "1e-12", "9.9999e-13"},
      {"time_limit_s", "1e9", "1.0000001e9", "1e-300", "0"},
      {"resolution", "1e30", "1.0000001e30", "1e-300", "1e-400"},
      {"range", "1e30", "1.0000001e30", "1e-300", "-1"},
      {"goal_bias", "1", "1.0000001", "0", "-1e-300"},
      {"seed", "18446744073709551615", "18446744073709551616", "0", "-1"},
      {"max_iterations", "18446744073709551615", "18446744073709551616", "1", "0"},
      {"max_nodes", "18446744073709551615", "18446744073709551616", "1", "0"},
  };
  for (const Edge& e : edges) {
    for (const std::string& ok : {e.largest, e.smallest})
      EXPECT_NO_THROW(Parse("0", "0.5", e.key + ": " + ok)) << e.key << ": " << ok;
    for (const std::string& bad : {e.beyond, e.below}) {
      const InputError error = ErrorOf([&] { Parse("0", "0.5", e.key + ": " + bad); });
      EXPECT_EQ(error.key(), "planner." + e.key) << bad;
      EXPECT_EQ(error.line(), 13) << bad;
    }
  }
  EXPECT_EQ(Parse("0", "0.5", "threads: 256").planner.threads, 256);
  EXPECT_EQ(ErrorOf([&] { Parse("0", "0.5", "threads: 2000000000"); }).message(),
            "must be an integer >= 1, at most 256, got \"2000000000\"");
}

TEST_F(InputRanges, AnglesStayWithinAMillionDegrees) {
  const auto with_rotation = [&](const std::string& rotation) {
    std::string text = kScene;
    text.replace(text.find("goal: {position: [0, 0, 5]}"), 27, "goal: {rotation: " + rotation + "}");
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"@START@", "0"}, {"@PLAY@", "0"},
                                     {"@PLANNER@", ""}, {"@SCALE@", "1"}})
      text.replace(text.find(key), key.size(), value);
    return ParseSceneYaml(text, "scene.yaml", dir_);
  };
  EXPECT_NO_THROW(with_rotation("{rpy_deg: [1e6, 0, -1e6]}"));
  EXPECT_NO_THROW(with_rotation("{axis_angle: {axis: [0, 0, 1], angle_deg: 1e6}}"));
  EXPECT_EQ(ErrorOf([&] { with_rotation("{rpy_deg: [0, 1.0000001e6, 0]}"); }).key(),
            "robot.goal.rotation.rpy_deg[1]");
  EXPECT_EQ(ErrorOf([&] { with_rotation("{axis_angle: {axis: [0, 0, 1], angle_deg: -1e300}}"); }).key(),
            "robot.goal.rotation.axis_angle.angle_deg");
}

TEST_F(InputRanges, CfgCoordinatesAndAnglesHaveTheirRanges) {
  const std::string cube = (dir_ / "cube.obj").string();
  const auto cfg = [&](const std::string& start_z, const std::string& theta, const std::string& axis_z,
                       const std::string& line_end = "\n") {
    std::string text = "[problem]\nrobot = " + cube + "\nworld = " + cube +
                       "\nstart.x = 0\nstart.y = 0\nstart.z = " + start_z + "\nstart.theta = " + theta +
                       "\nstart.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = " + axis_z +
                       "\ngoal.x = 0\ngoal.y = 0\ngoal.z = 5\ngoal.theta = 0\ngoal.axis.x = 0\n"
                       "goal.axis.y = 0\ngoal.axis.z = 1\nvolume.min.x = -10\nvolume.min.y = -10\n"
                       "volume.min.z = -10\nvolume.max.x = 10\nvolume.max.y = 10\nvolume.max.z = 10\n";
    for (std::size_t at = 0; (at = text.find('\n', at)) != std::string::npos; at += line_end.size())
      text.replace(at, 1, line_end);
    Write("problem.cfg", text);
    return LoadOmplCfg(dir_ / "problem.cfg");
  };
  EXPECT_EQ(cfg(Text(-kLimit), "0", "1").robot.start.position.z(), -kLimit);
  const InputError z = ErrorOf([&] { cfg("-5e300", "0", "1"); });
  EXPECT_EQ(z.key(), "start.z");
  EXPECT_EQ(z.line(), 6);
  EXPECT_NO_THROW(cfg("0", "2e4", "1"));
  EXPECT_EQ(ErrorOf([&] { cfg("0", "2.0000001e4", "1"); }).key(), "start.theta");
  EXPECT_EQ(ErrorOf([&] { cfg("0", "1e-400", "1"); }).key(), "start.theta");
  // An axis of huge components is still the z axis (its norm would overflow).
  const Scene turned = cfg("0", "1.5707963267948966", "1e200");
  EXPECT_TRUE(turned.robot.start.rotation.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())), 1e-12));
  // CR-only and CRLF line ends read as line feeds do, lines counted alike.
  for (const std::string line_end : {"\r", "\r\n"}) {
    EXPECT_EQ(cfg("-3", "0", "1", line_end).robot.start.position.z(), -3.0);
    EXPECT_EQ(ErrorOf([&] { cfg("-5e300", "0", "1", line_end); }).line(), 6);
  }
}

TEST_F(InputRanges, ActivePlaysHaveTheSceneFilesRange) {
  Scene scene = Parse();
  EXPECT_NO_THROW(ApplyActiveOverrides(scene, {{"tab", kLimit}}));
  EXPECT_EQ(scene.parts[0].play, kLimit);
  const InputError e = ErrorOf([&] { ApplyActiveOverrides(scene, {{"tab", 1e300}}); });
  EXPECT_EQ(e.key(), "--active");
  EXPECT_NE(e.message().find("play of \"tab\" must be at most 1.732e+09 mm"), std::string::npos) << e.message();
  EXPECT_EQ(ErrorOf([&] { ParseActiveOverride("tab:1e-400"); }).message(),
            "play of \"tab\" must be 0 or at least 2.2e-308 in magnitude (a smaller non-zero number "
            "underflows), got \"1e-400\"");
  EXPECT_EQ(ParseActiveOverride("tab:0").play, 0.0);
}

// Why the limits are what they are: a scene at every extreme at once (meshes of 1e15, a
// robot going from -1e9 S to +1e9 S on every axis, plays of 1e9 S, the heaviest obstacle
// weight) keeps the planner's sums of squares and the collision checker's transforms finite.
TEST(InputRangesExtremes, KeepThePlannersArithmeticAndTheCheckerFinite) {
  const double h = ranges::kMaxMeshCoordinate;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(h);
  Scene scene = testing::BoxScene(half, {testing::BoxPart("a", -half, half), testing::BoxPart("b", -half, half)},
                                  Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double limit = ranges::MaxSceneLength(scene);
  ASSERT_DOUBLE_EQ(limit, ranges::kSceneSizeFactor * std::sqrt(3.0) * h);
  for (Part& part : scene.parts) part.play = limit;
  scene.parts[0].pose.position = Eigen::Vector3d::Constant(-limit);
  scene.parts[1].pose.position = Eigen::Vector3d::Constant(limit);
  scene.robot.start.position = Eigen::Vector3d::Constant(-limit);
  scene.robot.goal.position = Eigen::Vector3d::Constant(limit);
  scene.bounds = DefaultBounds(scene);
  EXPECT_TRUE(scene.bounds.min.allFinite() && scene.bounds.max.allFinite());

  PlannerOptions options;
  options.obstacle_weight = ranges::kMaxObstacleWeight;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  Configuration a = space.AtRest(scene.robot.start), b = space.AtRest(scene.robot.goal);
  a.offsets = {Eigen::Vector3d::Constant(-limit / std::sqrt(3.0)), Eigen::Vector3d::Constant(-limit / std::sqrt(3.0))};
  b.offsets = {Eigen::Vector3d::Constant(limit / std::sqrt(3.0)), Eigen::Vector3d::Constant(limit / std::sqrt(3.0))};
  b.robot.rotation = Eigen::Quaterniond(0, 1, 0, 0);
  const double distance = space.Distance(a, b);
  EXPECT_TRUE(std::isfinite(distance) && distance > 0.0) << distance;
  EXPECT_TRUE(space.Satisfies(a) && space.Satisfies(b));
  const Configuration middle = space.Interpolate(a, b, 0.5);
  EXPECT_TRUE(middle.robot.position.allFinite());
  for (const double length : {SceneSize(scene), DefaultRange(scene), DefaultResolution(scene)})
    EXPECT_TRUE(std::isfinite(length) && length > 0.0) << length;

  // The checker takes both ends without aborting, and answers as geometry says: at the start
  // the robot sits on part a (both at -limit).
  const auto checker = collision::MakeBulletChecker(scene);
  EXPECT_TRUE(checker->InCollision(space.AtRest(scene.robot.start)));
  EXPECT_FALSE(checker->InCollision(space.AtRest(Pose{})));  // at the origin, far from both
}

TEST(ParseNumberText, ClassifiesTheTextOfEveryReader) {
  using ranges::NumberText;
  double v = -1.0;
  EXPECT_EQ(ranges::ParseNumberText("2.5e3", v), NumberText::kNumber);
  EXPECT_EQ(v, 2500.0);
  EXPECT_EQ(ranges::ParseNumberText("-0", v), NumberText::kNumber);
  EXPECT_EQ(v, 0.0);
  for (const char* text : {"", "+1", "1 ", " 1", "0x10", "1e", "abc", "--1"}) {
    v = -1.0;
    EXPECT_EQ(ranges::ParseNumberText(text, v), NumberText::kNotANumber) << text;
    EXPECT_EQ(v, -1.0) << text;  // untouched
  }
  for (const char* text : {"inf", "-inf", "nan", "1e400", "-1e400"})
    EXPECT_EQ(ranges::ParseNumberText(text, v), NumberText::kNotFinite) << text;
  EXPECT_EQ(ranges::ParseNumberText("1e-400", v), NumberText::kUnderflow);
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(ranges::ParseNumberText("0e-400", v), NumberText::kNumber);  // zero text is 0
}

TEST(FindCoordinateBeyondLimit, FirstVertexOverTheLimitOnceScaled) {
  const std::vector<Eigen::Vector3d> vertices = {{1, 2, 3}, {0, -2e14, 0}, {3e15, 0, 0}};
  const auto unscaled = ranges::FindCoordinateBeyondLimit(vertices, Eigen::Vector3d::Ones());
  ASSERT_TRUE(unscaled.has_value());
  EXPECT_EQ(unscaled->vertex, 2u);
  EXPECT_EQ(unscaled->largest, 3e15);
  const auto scaled = ranges::FindCoordinateBeyondLimit(vertices, Eigen::Vector3d(0.1, 10, 1));
  ASSERT_TRUE(scaled.has_value());
  EXPECT_EQ(scaled->vertex, 1u);
  EXPECT_EQ(scaled->largest, 2e15);
  EXPECT_FALSE(ranges::FindCoordinateBeyondLimit(vertices, Eigen::Vector3d(0.1, 1, 1)).has_value());
  EXPECT_EQ(ranges::CoordinateBeyondLimitText("a.stl", 2e15, " (scaled by [1, 10, 1])"),
            "a.stl has a coordinate of 2e+15 (scaled by [1, 10, 1]): mesh coordinates must be at most "
            "1e+15 in magnitude");
}

}  // namespace
}  // namespace nudge
