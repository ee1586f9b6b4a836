// path.glb of a `nudge plan` run against its path.csv, and `nudge export` in each format
// from that run's report: the built executable, run as a user runs it.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/path/ompl_path.h"
#include "core/path/path_csv.h"
#include "core/path/path_timing.h"
#include "core/scene/scene_file.h"
#include "tests/support/gltf_reading.h"
#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::BundledScene;
using nudge::test::FreshScratch;
using nudge::test::ReadFileText;
using nudge::test::RunNudge;

/// One solved slot-tab run (--no-pictures: path.glb is written with report.json), shared by
/// the tests below.
class ExportFromPlan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(FreshScratch("export"));
    const auto run = RunNudge("plan " + BundledScene("slot-tab") + " -o " + (*dir_ / "out").string() +
                                  " --seed 1 --max-iterations 100000 --time-limit 0 --no-pictures --threads 2",
                              *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path Out() { return *dir_ / "out"; }
  static fs::path* dir_;
};
fs::path* ExportFromPlan::dir_ = nullptr;

nudge::PathTable ReadCsv(const fs::path& file) {
  std::ifstream in(file);
  return nudge::ReadPathCsv(in, file.string());
}

TEST_F(ExportFromPlan, PathGlbPlaysPathCsv) {
  const nudge::PathTable table = ReadCsv(Out() / "path.csv");
  ASSERT_GE(table.path.size(), 2u);
  const tinygltf::Model model = nudge::test::LoadGlb(ReadFileText(Out() / "path.glb"));
  const nudge::Scene scene = nudge::LoadSceneFile(BundledScene("slot-tab"));
  EXPECT_EQ(model.nodes.size(), 2 + scene.parts.size());  // the root, the robot, every part
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::Animation& animation = model.animations[0];
  const int robot = nudge::test::NodeNamed(model, scene.robot.name);
  ASSERT_GE(robot, 0);
  const auto* translation = nudge::test::ChannelOf(animation, robot, "translation");
  const auto* rotation = nudge::test::ChannelOf(animation, robot, "rotation");
  ASSERT_TRUE(translation != nullptr && rotation != nullptr);
  EXPECT_EQ(model.accessors.at(animation.samplers.at(translation->sampler).input).count, table.path.size());
  const auto report = nlohmann::json::parse(ReadFileText(Out() / "report.json"));
  const auto mode = nudge::ParseObstacleInterpolation(report["planner"]["interpolation"].get<std::string>());
  ASSERT_TRUE(mode.has_value());
  const std::vector<double> times = nudge::PathTimes(table.path, scene.robot.BoundingRadius(), *mode);
  for (std::size_t i = 0; i < table.path.size(); ++i) {
    const auto p = nudge::test::SampleChannel(model, animation, *translation, times[i]);
    const auto q = nudge::test::SampleChannel(model, animation, *rotation, times[i]);
    const nudge::Pose& expected = table.path[i].robot;
    EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - expected.position).norm(), 0.0, 1e-4) << i;
    EXPECT_NEAR(Eigen::Quaterniond(q[3], q[0], q[1], q[2]).angularDistance(expected.rotation), 0.0, 1e-5) << i;
  }
  // Each active part: its pose's position plus its offset at every configuration.
  for (std::size_t k = 0; k < table.part_names.size(); ++k) {
    const int node = nudge::test::NodeNamed(model, table.part_names[k]);
    ASSERT_GE(node, 0) << table.part_names[k];
    const auto* part = nudge::test::ChannelOf(animation, node, "translation");
    ASSERT_NE(part, nullptr);
    const Eigen::Vector3d origin = scene.parts[scene.FindPart(table.part_names[k])].pose.position;
    for (std::size_t i = 0; i < table.path.size(); ++i) {
      const auto p = nudge::test::SampleChannel(model, animation, *part, times[i]);
      EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - origin - table.path[i].offsets[k]).norm(), 0.0, 1e-4) << i;
    }
  }
}

TEST_F(ExportFromPlan, EachFormatFromTheFolderOrItsReport) {
  const fs::path dir = FreshScratch("export_formats");
  const nudge::PathTable table = ReadCsv(Out() / "path.csv");
  auto run = RunNudge("export " + Out().string() + " --format csv -o " + (dir / "p.csv").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ReadFileText(dir / "p.csv"), ReadFileText(Out() / "path.csv"));

  run = RunNudge("export " + (Out() / "report.json").string() + " --format ompl-path -o " + (dir / "p.path").string(),
                 dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("offsets are in --format csv"), std::string::npos) << run.err;  // the tab moves
  std::ifstream in(dir / "p.path");
  const std::vector<nudge::Pose> poses = nudge::ReadOmplPath(in, "p.path");
  ASSERT_EQ(poses.size(), table.path.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].position, table.path[i].robot.position) << i;
    EXPECT_EQ(poses[i].rotation.coeffs(), table.path[i].robot.rotation.coeffs()) << i;
  }

  run = RunNudge("export " + Out().string() + " --format glb -o " + (dir / "p.glb").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ReadFileText(dir / "p.glb"), ReadFileText(Out() / "path.glb"));  // the same scene, path and plays
}

TEST(ExportCommand, BadInputAndNoPath) {
  const fs::path dir = FreshScratch("export_bad");
  auto run = RunNudge("export " + (dir / "missing").string() + " --format csv -o " + (dir / "x").string(), dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("export_bad/missing: cannot open the file"), std::string::npos) << run.err;
  run = RunNudge("export " + dir.string() + " --format gltf -o " + (dir / "x").string(), dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--format"), std::string::npos) << run.err;
  // A report without a path: nothing to write as a path; a glb would need the scene.
  std::ofstream(dir / "report.json") << R"({"status": "timeout", "path": [], "parts": [],
      "planner": {"interpolation": "teleport"}, "scene": {"file": "nowhere.yaml"}})";
  run = RunNudge("export " + dir.string() + " --format ompl-path -o " + (dir / "x").string(), dir);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("has no path (status timeout)"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "x"));
  run = RunNudge("export " + dir.string() + " --format glb -o " + (dir / "x").string(), dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("scene.file: \"nowhere.yaml\" does not exist"), std::string::npos) << run.err;
}

}  // namespace
