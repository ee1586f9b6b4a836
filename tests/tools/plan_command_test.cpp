// End-to-end tests of `nudge plan`: the built executable run as a user runs it, on the
// bundled scenes (with --seed and --max-iterations: never stopped by the clock) and on
// scenes made to fail in each documented way. Every path a run says is solved is judged by
// FCL at 10x the resolution (tests/tools/judged_report.h).

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/path/path_csv.h"

extern char** environ;

#include "tests/tools/judged_report.h"
#include "tests/tools/nudge_process.h"
#include "tools/bench/expected_outcome.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::BundledScene;
using nudge::test::FreshScratch;
using nudge::test::ModelsDir;
using nudge::test::NudgeBinary;
using nudge::test::ReadFileText;
using nudge::test::TestTimeFactor;
using nlohmann::json;

// nudge with space-separated words, stdout and stderr to files in the scratch folder (not
// a terminal).
using Outcome = nudge::test::RunResult;
using nudge::test::RunNudge;

json ReadReport(const fs::path& dir) { return json::parse(ReadFileText(dir / "report.json")); }

/// The report without the fields that differ between identical runs.
json WithoutTimings(json j) {
  j.erase("time_s");
  j.erase("total_time_s");
  j["postprocess"].erase("time_s");
  j["postprocess"]["zeroing"].erase("time_s");
  j["penetration_depth"].erase("time_s");
  return j;
}

/// A bundled scene, the options it is planned with and the iteration budget: the defaults,
/// except slot-tab with two trees (one tree does not get the peg past the tab within the
/// budget; see tests/core/plan/planner_test.cpp's SceneCase). The search-needed scenes
/// (issue 20) take few iterations with seed 1 since slide_when_blocked (channel-bends 28,
/// decoys-16 3, bugtrap-flap 727, key-turn 2,983; at main 105,000+ unsolved, unsolved,
/// unsolved, 115,509); their budgets are ten times that or more.
struct BundledCase {
  std::string scene;
  std::string options;
  int iterations = 100000;
};

void PrintTo(const BundledCase& c, std::ostream* out) { *out << c.scene << " " << c.options; }

/// One case per bundled scene (EveryBundledSceneHasACase compares the list with models/).
std::vector<BundledCase> BundledCases() {
  return {BundledCase{"fig1-screws", ""},
          BundledCase{"pins-1", ""},
          BundledCase{"pins-2", ""},
          BundledCase{"pins-4", ""},
          BundledCase{"pins-8", ""},
          BundledCase{"slot-tab", "--bidirectional"},
          BundledCase{"rotate-slot", ""},
          BundledCase{"key-turn", "", 30000},
          BundledCase{"channel-bends", "", 10000},
          BundledCase{"decoys-16", "", 10000},
          BundledCase{"bugtrap-flap", "", 10000},
          BundledCase{"gearbox", ""}};
}

class PlanBundledScene : public ::testing::TestWithParam<BundledCase> {};

TEST_P(PlanBundledScene, SolvedWithTheReadmesAnswer) {
  const std::string& name = GetParam().scene;
  const fs::path dir = FreshScratch("bundled_" + name);
  const fs::path out = dir / "out";
  const Outcome run = RunNudge("plan " + BundledScene(name) + " -o " + out.string() +
                                   " --seed 1 --max-iterations " + std::to_string(GetParam().iterations) +
                                   " --time-limit 0 " + GetParam().options,
                               dir);
  ASSERT_EQ(run.exit_code, 0) << name << "\n" << run.out << run.err;
  ASSERT_TRUE(fs::exists(out / "report.json")) << name;
  ASSERT_TRUE(fs::exists(out / "path.csv")) << name;
  const json report = ReadReport(out);
  EXPECT_EQ(report["status"], "solved") << name;
  EXPECT_TRUE(report["postprocess"]["verification"]["passed"].get<bool>()) << name;
  const double resolution = report["planner"]["resolution"].get<double>();
  const auto truth = nudge::ReadExpectedOutcome(ModelsDir() / name / "README.md");
  ASSERT_EQ(truth.size(), report["parts"].size()) << name << ": the README lists every active part";
  for (const json& part : report["parts"]) {
    const std::string part_name = part["name"];
    const nudge::ExpectedPart* expected = nudge::FindExpected(truth, part_name);
    ASSERT_NE(expected, nullptr) << name << ": " << part_name;
    const nudge::ExpectedPart& t = *expected;
    const double d = part["max_displacement"].get<double>();
    if (t.must_move) {
      EXPECT_GE(d, t.minimal_play) << name << ": " << part_name << " must move at least its minimal play";
      EXPECT_TRUE(part["moved"].get<bool>()) << name << ": " << part_name;
    } else {
      EXPECT_EQ(d, 0.0) << name << ": " << part_name << " need not move (zeroing leaves it at rest)";
      EXPECT_FALSE(part["moved"].get<bool>()) << name << ": " << part_name;
    }
    // The penetration-depth post-pass (on by default): PD <= used displacement <= play at
    // every sample, and along a path through the binding cut the depth reaches the
    // minimal play (the README's infimum bounds max PD over any path from below; the
    // samples are a resolution apart).
    ASSERT_TRUE(part["penetration_depth"].is_object()) << name << ": " << part_name;
    const json& pd = part["penetration_depth"];
    EXPECT_TRUE(pd["bound_holds"].get<bool>()) << name << ": " << part_name << " " << pd.dump();
    EXPECT_EQ(pd["samples_exceeding_used"], 0) << name << ": " << part_name;
    EXPECT_EQ(pd["samples_exceeding_play"], 0) << name << ": " << part_name;
    EXPECT_LE(pd["max_lower"].get<double>(), pd["max_upper"].get<double>() + 1e-12);
    EXPECT_LE(pd["max_used"].get<double>(), part["play"].get<double>() * (1 + 1e-9));
    EXPECT_LE(pd["max_used"].get<double>(), d + 1e-12) << "the samples' offsets are the path's";
    if (t.must_move) {
      EXPECT_GE(pd["max_upper"].get<double>(), t.minimal_play - resolution) << name << ": " << part_name;
    }
    EXPECT_TRUE(part["needed"].is_null()) << "without --needed";
    EXPECT_TRUE(part["min_play"].is_null());
  }
  EXPECT_TRUE(report["penetration_depth"]["ran"].get<bool>());
  EXPECT_TRUE(nudge::test::ExpectSolvedPathJudgedFree(BundledScene(name), out));
  fs::remove_all(dir);
}

// --no-penetration-depth: parts[].penetration_depth null; --needed fills parts[].needed.
TEST(PlanCommand, PenetrationDepthOffAndNecessityOn) {
  const fs::path dir = FreshScratch("pd_needed");
  const Outcome off = RunNudge("plan " + BundledScene("fig1-screws") + " -o " + (dir / "a").string() +
                                   " --seed 1 --max-iterations 20000 --time-limit 0 --no-penetration-depth --no-pictures",
                               dir);
  ASSERT_EQ(off.exit_code, 0) << off.out << off.err;
  const json a = ReadReport(dir / "a");
  EXPECT_FALSE(a["penetration_depth"]["ran"].get<bool>());
  for (const json& p : a["parts"]) EXPECT_TRUE(p["penetration_depth"].is_null());
  const Outcome on = RunNudge("plan " + BundledScene("fig1-screws") + " -o " + (dir / "b").string() +
                                  " --seed 1 --max-iterations 4000 --time-limit 0 --needed --trials 2 --no-pictures",
                              dir);
  ASSERT_EQ(on.exit_code, 0) << on.out << on.err;
  const json b = ReadReport(dir / "b");
  for (const json& p : b["parts"]) {
    if (p["name"] == "screw-B") {
      EXPECT_EQ(p["needed"], "needed");
      EXPECT_EQ(p["necessity"]["trials"], 2);
      EXPECT_EQ(p["necessity"]["successes"], 0);
    } else {
      EXPECT_EQ(p["needed"], "not_needed");
      EXPECT_GE(p["necessity"]["successes"].get<int>(), 1);
    }
    EXPECT_TRUE(p["min_play"].is_null());
  }
  EXPECT_NE(on.out.find("screw-B is needed"), std::string::npos) << on.out;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Models, PlanBundledScene,
                         ::testing::ValuesIn(BundledCases()),
                         [](const auto& info) {
                           std::string n = info.param.scene;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(PlanCommand, EveryBundledSceneHasACase) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(ModelsDir()))
    if (fs::exists(entry.path() / "scene.yaml")) found.push_back(entry.path().filename().string());
  std::sort(found.begin(), found.end());
  std::vector<std::string> listed;
  for (const BundledCase& c : BundledCases()) listed.push_back(c.scene);
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(found, listed) << "add new bundled scenes to BundledCases()";
}

TEST(PlanCommand, DefaultSceneSummaryReportAndCsvAgree) {
  const fs::path dir = FreshScratch("fig1");
  const fs::path out = dir / "out";
  const Outcome run = RunNudge("plan " + BundledScene("fig1-screws") + " -o " + out.string() +
                               " --seed 1 --max-iterations 100000",
                           dir);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(run.err, "") << "no progress line when stderr is not a terminal";
  for (const std::string& word : std::vector<std::string>{"solved in ", "screw-B", "moved ", " mm towards +x", "screw-A",
                                 "did not move", "report: " + (out / "report.json").string()})
    EXPECT_NE(run.out.find(word), std::string::npos) << "summary lacks '" << word << "':\n" << run.out;

  const json report = ReadReport(out);
  EXPECT_EQ(report["scene"]["name"], "fig1-screws");
  EXPECT_EQ(report["scene"]["units"], "mm");
  EXPECT_EQ(report["scene"]["file"], BundledScene("fig1-screws"));
  EXPECT_EQ(report["collision_backend"], "bullet");
  EXPECT_EQ(report["seed"], 1);
  EXPECT_EQ(report["planner"]["seed"], 1);
  EXPECT_EQ(report["planner"]["time_limit_s"], 60.0) << "the scene's planner block";
  EXPECT_EQ(report["planner"]["max_iterations"], 100000);
  // The greedy connection from the start may solve it before the first iteration (push
  // away): the counters only need to agree with the summary line and the budget.
  EXPECT_LE(report["iterations"].get<std::uint64_t>(), 100000u);
  EXPECT_NE(run.out.find(std::to_string(report["iterations"].get<std::uint64_t>()) + " iterations, " +
                         std::to_string(report["nodes"].get<std::uint64_t>()) + " nodes"),
            std::string::npos)
      << run.out;
  EXPECT_GE(report["nodes"].get<std::uint64_t>(), 2u) << "at least the start and the goal";
  EXPECT_GT(report["collision_checks"].get<std::uint64_t>(), 0u);

  // path.csv holds the report's path, bit for bit.
  std::ifstream csv(out / "path.csv");
  const nudge::PathTable table = nudge::ReadPathCsv(csv);
  EXPECT_EQ(table.part_names, (std::vector<std::string>{"screw-A", "screw-B"}));
  ASSERT_EQ(table.path.size(), report["path"].size());
  ASSERT_GE(table.path.size(), 2u);
  for (std::size_t j = 0; j < table.path.size(); ++j) {
    const json& c = report["path"][j];
    const auto& p = table.path[j].robot.position;
    EXPECT_EQ(c["position"], json::array({p.x(), p.y(), p.z()})) << j;
    const auto& q = table.path[j].robot.rotation;
    EXPECT_EQ(c["quaternion"], json::array({q.w(), q.x(), q.y(), q.z()})) << j;
    for (std::size_t k = 0; k < table.part_names.size(); ++k) {
      const auto& o = table.path[j].offsets[k];
      EXPECT_EQ(c["offsets"][table.part_names[k]], json::array({o.x(), o.y(), o.z()})) << j;
    }
  }
  // The start and the goal are the scene's.
  EXPECT_EQ(report["path"].front()["position"], json::array({0.5, 0.0, 0.0}));
  EXPECT_EQ(report["path"].back()["position"], json::array({0.5, 0.0, 110.0}));
  EXPECT_TRUE(nudge::test::ExpectSolvedPathJudgedFree(BundledScene("fig1-screws"), out));

  // The folder's manifest lists every file the run wrote, pictures included, so a rerun
  // without pictures leaves none of the first run's.
  EXPECT_EQ(nudge::test::ManifestNames(out), nudge::test::ReportFolderFiles(out));
  for (const char* file : {"overview.png", "closeup-screw-B.png", "report.html", "path.glb", "path-glb.js",
                           "three.min.js"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const Outcome again = RunNudge("plan " + BundledScene("fig1-screws") + " -o " + out.string() +
                                     " --seed 1 --max-iterations 100000 --no-pictures",
                                 dir);
  ASSERT_EQ(again.exit_code, 0) << again.out << again.err;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(out)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left,
            (std::vector<std::string>{nudge::ReportFolder::kManifest, "path.csv", "path.glb", "report.json"}));
  fs::remove_all(dir);
}

TEST(PlanCommand, SameSeedOneThreadGivesTheSameReport) {
  const fs::path dir = FreshScratch("repeat");
  std::vector<json> reports;
  for (const char* sub : {"a", "b"}) {
    const Outcome run = RunNudge("plan " + BundledScene("fig1-screws") + " -o " + (dir / sub).string() +
                                 " --seed 1 --threads 1 --max-iterations 100000",
                             dir);
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    reports.push_back(ReadReport(dir / sub));
  }
  EXPECT_EQ(WithoutTimings(reports[0]), WithoutTimings(reports[1]));
  EXPECT_EQ(ReadFileText(dir / "a" / "path.csv"), ReadFileText(dir / "b" / "path.csv"));
  fs::remove_all(dir);
}

TEST(PlanCommand, WinningThreadsSeedReproducesThePathWithOneThread) {
  const fs::path dir = FreshScratch("threads");
  const Outcome two = RunNudge("plan " + BundledScene("pins-2") + " -o " + (dir / "two").string() +
                               " --seed 3 --threads 2 --max-iterations 100000",
                           dir);
  ASSERT_EQ(two.exit_code, 0) << two.out << two.err;
  const json a = ReadReport(dir / "two");
  EXPECT_EQ(a["planner"]["threads"], 2);
  EXPECT_EQ(a["run_seed"], 3);
  const std::uint64_t seed = a["seed"];
  const Outcome one = RunNudge("plan " + BundledScene("pins-2") + " -o " + (dir / "one").string() +
                               " --seed " + std::to_string(seed) + " --threads 1 --max-iterations 100000",
                           dir);
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  const json b = ReadReport(dir / "one");
  EXPECT_EQ(b["seed"], seed);
  EXPECT_EQ(a["path"], b["path"]);
  EXPECT_EQ(a["parts"], b["parts"]);
  EXPECT_TRUE(nudge::test::ExpectSolvedPathJudgedFree(BundledScene("pins-2"), dir / "two"));
  fs::remove_all(dir);
}

TEST(PlanCommand, IterationLimitIsExitOneWithATimeoutReport) {
  // slot-tab with its tab made passive has no solution: the peg cannot pass.
  const fs::path dir = FreshScratch("limit");
  const Outcome run = RunNudge("plan " + BundledScene("slot-tab") + " --active tab:0 -o " + (dir / "out").string() +
                               " --max-iterations 50",
                           dir);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  const json report = ReadReport(dir / "out");
  EXPECT_EQ(report["status"], "timeout");
  EXPECT_EQ(report["iterations"], 50);
  EXPECT_TRUE(report["path"].empty());
  EXPECT_TRUE(report["parts"].empty()) << "no active part left";
  EXPECT_EQ(report["postprocess"]["ran"], false);
  EXPECT_NE(run.out.find("not solved"), std::string::npos) << run.out;
  EXPECT_EQ(ReadFileText(dir / "out" / "path.csv"), "index,x,y,z,qw,qx,qy,qz,angle_deg,axis_x,axis_y,axis_z\n");
  // An iteration limit is no stop: the scene at start is in path.glb.
  EXPECT_EQ(report["path_glb"], "path.glb");
  EXPECT_TRUE(report["path_glb_missing"].is_null());
  EXPECT_TRUE(fs::exists(dir / "out" / "path.glb"));
  fs::remove_all(dir);
}

// Nothing is built once the time limit is reached (issue 22: path.glb of a scene with a
// million-triangle part took seconds past the limit): a run the deadline ended has no
// path.glb, says so in report.json and the summary, and leaves neither the previous run's
// glb nor a temporary behind. Driven by the stop (the search ends at the deadline), not
// timed.
// A search that the time limit ends leaves a tenth of the limit to the report: the failure's
// diagnosis with its close-up (closest.png) and path.glb are written, within the limit.
// (An interrupted run writes no path.glb: tests/tools/signal_test.cpp.)
TEST(PlanCommand, ATimedOutSearchLeavesTimeForItsDiagnosisAndPathGlb) {
  const fs::path dir = FreshScratch("limit_glb");
  const double limit = 2.0 * nudge::test::TestTimeFactor();
  const Outcome run = RunNudge("plan " + BundledScene("slot-tab") + " --active tab:0 -o " + (dir / "out").string() +
                                   " --time-limit " + std::to_string(limit),
                               dir);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  const json report = ReadReport(dir / "out");
  EXPECT_EQ(report["status"], "timeout");
  EXPECT_TRUE(report.contains("diagnosis")) << report.dump();
  EXPECT_FALSE(report.contains("path_glb_missing") && report["path_glb_missing"].is_string()) << report.dump();
  EXPECT_TRUE(fs::exists(dir / "out" / "path.glb"));
  EXPECT_TRUE(fs::exists(dir / "out" / "closest.png")) << run.out;
  EXPECT_LE(report["time_s"].get<double>(), 0.9 * limit + 0.05) << "the search did not leave the report its time";
  for (const auto& e : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary left: " << e.path();
  fs::remove_all(dir);
}

TEST(PlanCommand, InvalidStartIsExitThreeWithAReport) {
  // fig1-screws with the pentagon's start pushed down through the housing's floor.
  const fs::path dir = FreshScratch("invalid_start");
  const fs::path meshes = ModelsDir() / "fig1-screws" / "meshes";
  std::ofstream(dir / "scene.yaml") << "format: 1\nname: sunk\nunits: mm\nrobot:\n  name: pentagon\n"
                                    << "  mesh: " << (meshes / "pentagon.stl").string() << "\n"
                                    << "  start:\n    position: [0.5, 0, -15]\n"
                                    << "  goal:\n    position: [0.5, 0, 110]\nparts:\n"
                                    << "  - name: housing\n    mesh: " << (meshes / "housing.stl").string() << "\n"
                                    << "  - name: screw-B\n    mesh: " << (meshes / "screw-B.stl").string()
                                    << "\n    play: 5\nbounds:\n  min: [-8, -8, -20]\n  max: [8, 8, 120]\n";
  const Outcome run = RunNudge("plan " + (dir / "scene.yaml").string() + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(run.exit_code, 3) << run.out << run.err;
  const json report = ReadReport(dir / "out");
  EXPECT_EQ(report["status"], "invalid_start");
  EXPECT_NE(report["message"].get<std::string>().find("housing"), std::string::npos) << report["message"];
  EXPECT_TRUE(report["path"].empty());
  ASSERT_EQ(report["parts"].size(), 1u);
  EXPECT_EQ(report["parts"][0]["moved"], false);
  EXPECT_NE(run.out.find("invalid start"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "path.csv"));
  fs::remove_all(dir);
}

TEST(PlanCommand, BadInputIsExitTwoAndCreatesNothing) {
  const fs::path dir = FreshScratch("bad_input");
  const fs::path out = dir / "never";
  const std::string scene = BundledScene("slot-tab");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--extend sideways", "--extend"},
      {"--threads 0", "--threads"},
      {"--collision ode", "--collision"},
      {"--resolution -1", "--resolution"},
      {"--resolution 0", "--resolution"},
      {"--range nan", "--range"},
      {"--goal-bias 2", "--goal-bias"},
      {"--obstacle-weight 0", "--obstacle-weight"},
      {"--obstacle-sampler gaussian", "--obstacle-sampler"},
      {"--robot-sampler gaussian", "--robot-sampler"},
      {"--interpolation cubic", "--interpolation"},
      {"--time-limit -1", "--time-limit"},
      {"--max-iterations 0", "--max-iterations"},
      {"--seed minus-one", "--seed"},
      {"--seed -1", "--seed"},
      {"--seed 18446744073709551616", "--seed"},
      {"--max-iterations -3", "--max-iterations"},
      {"--threads 1.5", "--threads"},
      {"--frobnicate", "--frobnicate"},
      {"--active tab", "--active"},
      {"--active nosuchpart:1", "nosuchpart"},
  };
  for (const auto& [args, named] : cases) {
    const Outcome run = RunNudge("plan " + scene + " -o " + out.string() + " " + args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out << run.err;
    EXPECT_NE((run.out + run.err).find(named), std::string::npos) << args << " not named:\n" << run.err;
    EXPECT_FALSE(fs::exists(out)) << args << " created the output folder";
  }
  const Outcome no_output = RunNudge("plan " + scene, dir);
  EXPECT_EQ(no_output.exit_code, 2);
  EXPECT_NE(no_output.err.find("--output"), std::string::npos) << no_output.err;
  const Outcome missing = RunNudge("plan " + (dir / "absent.yaml").string() + " -o " + out.string(), dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.yaml"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(fs::exists(out));
  // An output path that is a file.
  std::ofstream(dir / "file") << "x";
  const Outcome file = RunNudge("plan " + scene + " -o " + (dir / "file").string(), dir);
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_NE(file.err.find("not a folder"), std::string::npos) << file.err;
  fs::remove_all(dir);
}

TEST(PlanCommand, NaiveAndSwitchesAndSceneBlockPrecedence) {
  const fs::path dir = FreshScratch("naive");
  const std::string scene = BundledScene("fig1-screws");
  const Outcome naive = RunNudge("plan " + scene + " -o " + (dir / "a").string() + " --naive --max-iterations 1", dir);
  EXPECT_EQ(naive.exit_code, 1) << naive.out << naive.err;
  const json a = ReadReport(dir / "a")["planner"];
  EXPECT_EQ(a["obstacle_weight"], 1.0);
  EXPECT_EQ(a["obstacle_sampler"], "neighbourhood");
  EXPECT_EQ(a["interpolation"], "linear");
  EXPECT_EQ(a["extend"], "standard");
  EXPECT_EQ(a["bidirectional"], false);
  EXPECT_EQ(a["seed"], 1) << "the scene's seed";
  EXPECT_EQ(a["time_limit_s"], 60.0) << "the scene's time limit";

  const Outcome mixed = RunNudge("plan " + scene + " -o " + (dir / "b").string() +
                                 " --naive --interpolation teleport --bidirectional --seed 9 "
                                 "--time-limit 5 --obstacle-weight 0.01 --goal-bias 0.2 --range 7 "
                                 "--resolution 0.25 --robot-sampler neighbourhood --threads 1 "
                                 "--max-iterations 1 --collision fcl",
                             dir);
  EXPECT_TRUE(mixed.exit_code == 0 || mixed.exit_code == 1) << mixed.out << mixed.err;
  const json report = ReadReport(dir / "b");
  const json& b = report["planner"];
  EXPECT_EQ(b["interpolation"], "teleport");
  EXPECT_EQ(b["bidirectional"], true);
  EXPECT_EQ(b["extend"], "standard");
  EXPECT_EQ(b["obstacle_sampler"], "neighbourhood");
  EXPECT_EQ(b["obstacle_weight"], 0.01);
  EXPECT_EQ(b["robot_sampler"], "neighbourhood");
  EXPECT_EQ(b["goal_bias"], 0.2);
  EXPECT_EQ(b["range"], 7.0);
  EXPECT_EQ(b["resolution"], 0.25);
  EXPECT_EQ(b["seed"], 9);
  EXPECT_EQ(b["time_limit_s"], 5.0);
  EXPECT_EQ(report["collision_backend"], "fcl");

  const Outcome off = RunNudge("plan " + scene + " -o " + (dir / "c").string() +
                               " --bidirectional --no-bidirectional --extend manhattan --max-iterations 1",
                           dir);
  EXPECT_TRUE(off.exit_code == 0 || off.exit_code == 1) << off.out << off.err;
  EXPECT_EQ(ReadReport(dir / "c")["planner"]["bidirectional"], false);
  EXPECT_EQ(ReadReport(dir / "c")["planner"]["extend"], "manhattan");
  fs::remove_all(dir);
}

/// Starts `nudge plan` on a scene without a solution (slot-tab with its tab made
/// passive), waits until it is planning (its output folder exists: that happens after the
/// signal handlers are installed and the scene is read), sends `signal_number`, and
/// checks the exit code and the report.
void InterruptRun(int signal_number, const std::string& tag) {
  const fs::path dir = FreshScratch(tag);
  const fs::path out = dir / "out";
  const std::string scene = BundledScene("slot-tab");
  const std::string binary = NudgeBinary();
  std::vector<std::string> args = {binary, "plan", scene, "--active", "tab:0", "-o", out.string(),
                                   "--time-limit", "600"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out_file = (dir / "stdout.txt").string();
  const std::string err_file = (dir / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  // Readiness, not timing: poll for the output folder (up to a minute), then give the
  // planner a moment to be inside its loop (longer in the slower sanitizer build).
  for (int i = 0; i < 600 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(out)) << "nudge plan never created its output folder";
  std::this_thread::sleep_for(std::chrono::duration<double>(0.3 * TestTimeFactor()));
  ASSERT_EQ(kill(pid, signal_number), 0);
  int status = 0;
  pid_t waited = 0;
  for (int i = 0; i < 600 && waited == 0; ++i) {
    waited = waitpid(pid, &status, WNOHANG);
    if (waited == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (waited == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "nudge plan did not stop within a minute of the signal";
  }
  ASSERT_EQ(waited, pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 130) << ReadFileText(out_file) << ReadFileText(err_file);
  const json report = ReadReport(out);  // complete: it parses
  EXPECT_EQ(report["status"], "interrupted");
  EXPECT_TRUE(report["path"].empty());
  EXPECT_GT(report["iterations"].get<std::uint64_t>(), 0u);
  EXPECT_LT(report["time_s"].get<double>(), 600.0);
  EXPECT_TRUE(fs::exists(out / "path.csv"));
  EXPECT_FALSE(fs::exists(out / "path.glb")) << "nothing is built after the interrupt";
  EXPECT_EQ(report["path_glb_missing"], "the run was interrupted before it was written");
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary left: " << e.path();
  EXPECT_NE(ReadFileText(out_file).find("interrupted"), std::string::npos) << ReadFileText(out_file);
  fs::remove_all(dir);
}

TEST(PlanCommand, SigintWritesAnInterruptedReport) { InterruptRun(SIGINT, "sigint"); }
TEST(PlanCommand, SigtermWritesAnInterruptedReport) { InterruptRun(SIGTERM, "sigterm"); }

TEST(PlanCommand, ProgressLineOnATerminalOnly) {
  // util-linux's script(1) gives the command a pseudo-terminal.
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "script(1) not found";
  const fs::path dir = FreshScratch("tty");
  const std::string command = "script -qec \"" + NudgeBinary() + " plan " + BundledScene("slot-tab") +
                              " --active tab:0 -o " + (dir / "out").string() +
                              " --time-limit 2\" /dev/null > " + (dir / "tty.txt").string();
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status));
  const std::string text = ReadFileText(dir / "tty.txt");
  EXPECT_NE(text.find("\rsearching: "), std::string::npos) << text;
  EXPECT_NE(text.find(" iterations, "), std::string::npos) << text;
  EXPECT_NE(text.find(" nodes, "), std::string::npos) << text;
  EXPECT_NE(text.find(" mm to the goal"), std::string::npos) << text;
  EXPECT_NE(text.find("\r\033[K"), std::string::npos) << "the line is erased before the summary";
  EXPECT_NE(text.find("not solved within the limits"), std::string::npos) << text;
  fs::remove_all(dir);
}

TEST(PlanCommand, HelpListsEveryOption) {
  const fs::path dir = FreshScratch("help");
  const Outcome run = RunNudge("plan --help", dir);
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option : {"--output", "--time-limit", "--seed", "--threads", "--resolution",
                             "--active", "--max-iterations", "--collision", "--obstacle-sampler",
                             "--robot-sampler", "--obstacle-weight", "--interpolation", "--extend",
                             "--bidirectional", "--no-bidirectional", "--goal-bias", "--range",
                             "--naive", "Exit codes"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option << "\n" << run.out;
  fs::remove_all(dir);
}

}  // namespace
