// Issue 18, point 1, end to end: a resolution too fine for the scene is refused before
// anything is planned or written (exit 2, naming what set it), never answered "solved".
// The scene: a passive 60 x 60 x 1 slab across the whole bounds and a unit cube robot
// from z = -5 to z = 5, so no path exists. Before the fix, each refused case below exited
// 0 with a two-row path through the slab (the step count wrapped to one step).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nudge::test::FreshScratch;
using nudge::test::ReadFileText;
using nudge::test::RunNudgeArgs;
using nudge::test::RunResult;

/// A closed box [-h, h] as an OBJ file.
void WriteBoxObj(const fs::path& file, double hx, double hy, double hz) {
  std::ofstream out(file);
  for (int i = 0; i < 8; ++i)
    out << "v " << ((i & 1) ? hx : -hx) << " " << ((i & 2) ? hy : -hy) << " " << ((i & 4) ? hz : -hz) << "\n";
  out << "f 1 3 2\nf 2 3 4\nf 1 2 5\nf 2 6 5\nf 1 5 3\nf 3 5 7\n"
         "f 2 4 6\nf 4 8 6\nf 3 7 4\nf 4 7 8\nf 5 6 7\nf 6 8 7\n";
}

/// Writes the slab scene into `dir` (robot_extra after the robot's mesh line, line 5;
/// slab_extra after the slab's mesh line) and returns its file.
std::string WriteSlabScene(const fs::path& dir, const std::string& robot_extra = "",
                           const std::string& slab_extra = "") {
  WriteBoxObj(dir / "cube.obj", 0.5, 0.5, 0.5);
  WriteBoxObj(dir / "slab.obj", 30, 30, 0.5);
  const fs::path file = dir / "slab.yaml";
  std::ofstream(file) << "format: 1\nunits: mm\nrobot:\n  mesh: cube.obj\n"
                      << robot_extra
                      << "  start: {position: [0, 0, -5]}\n  goal: {position: [0, 0, 5]}\n"
                      << "parts:\n  - name: slab\n    mesh: slab.obj\n"
                      << slab_extra << "bounds: {min: [-30, -30, -6], max: [30, 30, 6]}\n";
  return file.string();
}

RunResult Plan(const std::string& scene, const fs::path& out, std::vector<std::string> extra, const fs::path& dir) {
  std::vector<std::string> args = {"plan", scene, "-o", out.string(), "--no-pictures", "--seed", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  return RunNudgeArgs(args, dir, 300.0);
}

void ExpectRefused(const RunResult& r, const fs::path& out, const std::vector<std::string>& messages) {
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  for (const std::string& m : messages) EXPECT_NE(r.err.find(m), std::string::npos) << "want: " << m << "\n" << r.err;
  EXPECT_NE(r.err.find("the finest resolution for this scene is 8.85e-06 mm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written for a refused resolution";
}

TEST(MotionLimitsCommand, DefaultsFindNoPathThroughTheSlab) {
  const fs::path dir = FreshScratch("slab_default");
  const std::string scene = WriteSlabScene(dir);
  const RunResult r = Plan(scene, dir / "out", {"--max-iterations", "200"}, dir);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(json::parse(ReadFileText(dir / "out" / "report.json"))["status"], "solved");
  fs::remove_all(dir);
}

TEST(MotionLimitsCommand, CommandLineResolutionTooFineIsRefused) {
  const fs::path dir = FreshScratch("slab_cli");
  const std::string scene = WriteSlabScene(dir);
  for (const std::string resolution : {"1e-9", "1e-12"}) {
    const RunResult r = Plan(scene, dir / "out", {"--resolution", resolution}, dir);
    ExpectRefused(r, dir / "out", {"nudge plan: --resolution: " + std::string(resolution == "1e-9" ? "1e-09" : "1e-12") +
                                       " mm is too fine for this scene"});
  }
  fs::remove_all(dir);
}

TEST(MotionLimitsCommand, TinyPlayIsRefusedNamingThePart) {
  const fs::path dir = FreshScratch("slab_play");
  const std::string scene = WriteSlabScene(dir, "", "    play: 1e-12\n");
  ExpectRefused(Plan(scene, dir / "out", {}, dir), dir / "out",
                {scene + ":10: parts[0].play: the default resolution, play / 10 of part \"slab\""});
  fs::remove_all(dir);
}

TEST(MotionLimitsCommand, TinyRobotIsRefusedNamingItsScale) {
  const fs::path dir = FreshScratch("slab_scale");
  // 1e-6, the smallest scale the reader accepts (core/scene/input_ranges.h): the default
  // resolution R / 100 = 8.7e-9 is far below the finest.
  const std::string scene = WriteSlabScene(dir, "  scale: 1e-6\n");
  // The slab scene's finest resolution with a robot of radius ~0: 85.7 * 10 / 1e8.
  const RunResult r = Plan(scene, dir / "out", {}, dir);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(scene + ":5: robot.scale: the default resolution, the robot's bounding radius"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the finest resolution for this scene is 8.57e-06 mm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // `nudge check` refuses it the same way, and says what it accepts.
  const RunResult check = RunNudgeArgs({"check", scene}, dir, 60.0);
  EXPECT_EQ(check.exit_code, 2) << check.out << check.err;
  EXPECT_NE(check.err.find(scene + ":5: robot.scale:"), std::string::npos) << check.err;
  // The 1e-7 is below the scale range: refused by the reader, naming the key too.
  const std::string smaller = WriteSlabScene(dir, "  scale: 1e-7\n");
  const RunResult r7 = Plan(smaller, dir / "out", {}, dir);
  EXPECT_EQ(r7.exit_code, 2) << r7.out << r7.err;
  EXPECT_NE(r7.err.find(smaller + ":5: robot.scale: must be"), std::string::npos) << r7.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(MotionLimitsCommand, CheckPrintsTheResolution) {
  const fs::path dir = FreshScratch("slab_check");
  const std::string scene = WriteSlabScene(dir);
  const RunResult check = RunNudgeArgs({"check", scene}, dir, 60.0);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("resolution: 0.00866 mm (the default resolution, the robot's bounding radius 0.866 / "
                           "100: robot.mesh at line 4); the finest this scene allows is 8.85e-06 mm"),
            std::string::npos)
      << check.out;
  fs::remove_all(dir);
}

TEST(MotionLimitsCommand, FineResolutionNearTheLimitStillFindsNoPath) {
  // Accepted (the finest is 8.85e-06): every motion is checked at ~1e5 to 1e6 poses and the
  // 10x re-verification would be at the limit; the slab still blocks every one.
  const fs::path dir = FreshScratch("slab_fine");
  const std::string scene = WriteSlabScene(dir);
  const RunResult r = Plan(scene, dir / "out", {"--resolution", "9e-6", "--max-iterations", "3"}, dir);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const json report = json::parse(ReadFileText(dir / "out" / "report.json"));
  EXPECT_NE(report["status"], "solved");
  EXPECT_TRUE(report["path"].empty());
  fs::remove_all(dir);
}

}  // namespace
