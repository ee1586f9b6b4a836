// Issue 22 as a user meets it on the command line: a mistyped option gets a suggestion
// and the command's help; help text without CLI11's "{false}"; `check` tests start and goal
// against the bounds and says when --active lowers the resolution; a failed plan says where
// it came closest and what to try; a solved one says what its path moved, never what a part
// must move; `render --at` takes a place along the path.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/nudge_process.h"

namespace honest_words_test {

namespace fs = std::filesystem;
using nlohmann::json;

struct Said {
  int exit_code = -1;
  std::string out, err;
};

Said Nudge(const std::string& words, const std::string& tag) {
  const nudge::test::RunResult run = nudge::test::RunNudge(words, nudge::test::FreshScratch(tag), 120.0);
  return {run.exit_code, run.out, run.err};
}

std::string SlotTab() { return nudge::test::BundledScene("slot-tab"); }

TEST(HonestWords, ATypoGetsTheNearestOptionAndTheCommandsHelp) {
  const Said run = Nudge("plan " + SlotTab() + " -o /tmp/x --timelimit 5", "typo");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nudge plan: unknown option --timelimit: did you mean --time-limit?"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("Run 'nudge plan --help' for usage."), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("Run 'nudge --help'"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("not expected"), std::string::npos) << "said once, as an unknown option: " << run.err;
  const Said far = Nudge("check " + SlotTab() + " --frobnicate", "typo-far");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << "nothing is near: " << far.err;
  EXPECT_NE(far.err.find("nudge check: unknown option --frobnicate\n"), std::string::npos) << far.err;
  EXPECT_NE(far.err.find("Run 'nudge check --help'"), std::string::npos) << far.err;
}

TEST(HonestWords, HelpShowsFlagsWithoutDefaultsInBracesAndOneWordForUnits) {
  const Said help = Nudge("plan --help", "help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.out.find("{false}"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--push-away, --no-push-away"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("metric units"), std::string::npos) << "--range and --resolution both in scene units";
  const Said check = Nudge("check --help", "check-help");
  EXPECT_NE(check.out.find("Exit codes: 0 the scene is valid, 2 bad input, 3 invalid start or goal"),
            std::string::npos)
      << check.out;
  EXPECT_EQ(check.out.find("130"), std::string::npos) << "check is never interrupted mid-plan: " << check.out;
  EXPECT_EQ(check.out.find("1 not solved"), std::string::npos) << check.out;
}

TEST(HonestWords, CheckTestsStartAndGoalAgainstTheBounds) {
  const fs::path dir = nudge::test::FreshScratch("bounds");
  const std::string meshes = (nudge::test::ModelsDir() / "slot-tab" / "meshes").string() + "/";
  std::ofstream(dir / "scene.yaml") << "format: 1\nunits: mm\nrobot:\n  name: peg\n  mesh: " << meshes << "peg.stl\n"
                                    << "  start: {position: [0, 0, -30]}\n  goal: {position: [0, 0, 100]}\n"
                                    << "parts:\n  - {name: plate, mesh: " << meshes << "plate.stl}\n"
                                    << "  - {name: tab, mesh: " << meshes << "tab.stl, play: 3}\n"
                                    << "bounds: {min: [-15, -15, -70], max: [15, 15, 70]}\n";
  const Said run = Nudge("check " + (dir / "scene.yaml").string(), "bounds-run");
  EXPECT_EQ(run.exit_code, 3) << run.out << run.err;
  EXPECT_NE(run.out.find("goal: outside the bounds"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("goal: free"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("goal pose: the robot's reference point"), std::string::npos) << run.err;
}

TEST(HonestWords, CheckAndPlanSayWhenActiveLowersTheResolution) {
  const Said check = Nudge("check " + SlotTab() + " --active tab:0.05", "lowered");
  ASSERT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("note: --active lowers the default resolution to 0.005 mm"), std::string::npos)
      << check.out;
  const Said unlowered = Nudge("check " + SlotTab(), "unlowered");
  EXPECT_EQ(unlowered.out.find("lowers the default resolution"), std::string::npos) << unlowered.out;
}

TEST(HonestWords, ASolvedPlanSaysWhatThisPathMovedAndItsQuickLeastDisplacement) {
  const fs::path dir = nudge::test::FreshScratch("solved");
  const Said run = Nudge("plan " + SlotTab() + " -o " + (dir / "out").string() +
                             " --seed 1 --max-iterations 20000 --no-pictures --no-penetration-depth",
                         "solved-run");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("this path moved"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("needs at least"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("run `nudge min-play` for the least play"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("must move"), std::string::npos) << run.out;
  const json report = json::parse(nudge::test::ReadFileText(dir / "out" / "report.json"));
  const json& tab = report["parts"][0];
  ASSERT_TRUE(tab["least_displacement"].is_number()) << tab.dump(2);
  EXPECT_LE(tab["least_displacement"].get<double>(), tab["max_displacement"].get<double>());
  EXPECT_GE(tab["least_displacement"].get<double>(), 1.5 - 0.01) << "the tab's minimal play (models/slot-tab)";
  EXPECT_TRUE(report["diagnosis"].is_null());
  // The rotation in degrees next to the quaternion.
  const std::string csv = nudge::test::ReadFileText(dir / "out" / "path.csv");
  EXPECT_EQ(csv.rfind("index,x,y,z,qw,qx,qy,qz,angle_deg,axis_x,axis_y,axis_z,tab.dx", 0), 0u) << csv;
  EXPECT_TRUE(report["path"][0]["angle_deg"].is_number());
  // render --at: a place between the stored configurations, and a clear refusal.
  const std::string render = "render " + SlotTab() + " --report " + (dir / "out" / "report.json").string() +
                             " --width 64 --height 48 -o " + (dir / "half.png").string() + " --at ";
  const Said half = Nudge(render + "50%", "render-half");
  if (half.exit_code != 4) {  // 4: no renderer on this machine
    EXPECT_EQ(half.exit_code, 0) << half.out << half.err;
    EXPECT_TRUE(fs::exists(dir / "half.png"));
  }
  const Said wrong_unit = Nudge(render + "12.5cm", "render-unit");
  EXPECT_EQ(wrong_unit.exit_code, 2);
  EXPECT_NE(wrong_unit.err.find("--at: expected a configuration index (3), a percentage of the path (40%) or a "
                                "distance along it in mm (12.5mm), got \"12.5cm\""),
            std::string::npos)
      << wrong_unit.err;
}

TEST(HonestWords, AFailedPlanSaysWhereItCameClosestAndWhatToTry) {
  // The tab fixed in place blocks the hole: no path, and every part is passive. Which
  // part the closest configuration meets depends on where the search got to (there the
  // peg may be turned against the plate); the rules are tested on hand-known scenes in
  // tests/core/analysis/failure_diagnosis_test.cpp.
  const fs::path dir = nudge::test::FreshScratch("failed");
  const Said run = Nudge("plan " + SlotTab() + " --active tab:0 -o " + (dir / "out").string() +
                             " --seed 1 --max-iterations 300 --no-pictures",
                         "failed-run");
  ASSERT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("The search came closest to the goal"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("In the way from there to the goal: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Next step: make "), std::string::npos) << "only passive parts are in the way: " << run.out;
  const json report = json::parse(nudge::test::ReadFileText(dir / "out" / "report.json"));
  const json& d = report["diagnosis"];
  ASSERT_TRUE(d.is_object()) << report.dump(2);
  EXPECT_EQ(d["next_step"], "make_active");
  EXPECT_GT(d["distance"].get<double>(), 0.0);
  ASSERT_FALSE(d["contacts"].empty());
  EXPECT_EQ(d["contacts"][0]["role"], "passive");
  EXPECT_EQ(d["part"], d["contacts"][0]["name"]) << "the smallest passive part in the way";
  EXPECT_EQ(d["closest"]["offsets"].size(), 0u) << "no active part";
}

}  // namespace honest_words_test
