// Limits the user sets are honoured, measured on the real executable:
// - --time-limit S: the search stops within 5% of S plus one motion check. This is a
//   wall-clock limit, so it is measured in wall-clock time: the allowance is S * 1.05 plus
//   a margin of 0.25 s for a loaded machine (two shared cores in CI), multiplied by
//   NUDGE_TEST_TIME_FACTOR (default 1; tools/sanitize sets 3 for the slower sanitizer build).
// - --max-nodes N (once the command has it): status "node_limit", exit 1, at most N nodes.
// - Memory: loading a scene with a part of a million triangles (a generated binary STL) in
//   nudge::LoadScene (YAML, assimp, mesh cleaning: everything before collision structures)
//   in a forked child (tools/bench/load_measurement.h, which `nudge-bench load` uses
//   too); the test prints the peak resident memory and the bytes per triangle
//   over a small-scene baseline, and fails above 300 bytes per triangle (skipped in a
//   sanitizer build, whose allocator multiplies memory).
// - --time-limit S is the whole command's (core/space/stop_condition.h StopSignal): one test per
//   long loop, each on an input where that loop alone would take far longer than S
//   (tests/tools/long_scenes.h, or a bundled scene with a short limit): the command must
//   end within S * 1.05 + 0.5 s (the 0.5 s times NUDGE_TEST_TIME_FACTOR) with a complete
//   report saying the limit ended it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/tools/long_scenes.h"
#include "tests/tools/nudge_process.h"
#include "tools/bench/load_measurement.h"

#if defined(__SANITIZE_ADDRESS__)
#define NUDGE_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NUDGE_TEST_ASAN 1
#endif
#endif

namespace {

namespace fs = std::filesystem;
using nudge::test::BundledScene;
using nudge::test::TestTimeFactor;
using json = nlohmann::json;
using nudge::test::FreshScratch;
using nudge::test::ReadFileText;
using nudge::test::RunNudgeArgs;
using nudge::test::RunResult;
using nudge::bench::LoadMeasurement;
using nudge::bench::MeasureSceneLoad;
using nudge::bench::WriteSceneWithPart;
using nudge::bench::WriteSphereStl;

TEST(Limits, TimeLimitIsHonouredWithinFivePercent) {
  const fs::path dir = FreshScratch("limit_time");
  // No solution (the tab made passive), so only the clock can stop the search.
  const RunResult r = RunNudgeArgs({"plan", BundledScene("slot-tab"), "--active", "tab:0", "--time-limit",
                                    "1", "--no-pictures", "-o", (dir / "out").string()},
                                   dir, 120.0);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const json report = json::parse(ReadFileText(dir / "out" / "report.json"));
  EXPECT_EQ(report["status"], "timeout");
  const double search_s = report["time_s"];
  const double total_s = report["total_time_s"];
  const double allowed = 1.0 * 1.05 + 0.25 * TestTimeFactor();
  std::printf("--time-limit 1: search %.3f s, total %.3f s (allowed %.3f s)\n", search_s, total_s,
              allowed);
  // The limit counts from the command's start (reading the scene and building the
  // checker come out of it), and the search stops a tenth of it earlier, leaving that to
  // the report (tools/nudge/plan_command.cpp), so the command's total reaches 0.9 s. The
  // deadline and total_time_s come from different clock readings (a sanitized CI run
  // reported 0.999987 s for a 1 s deadline), so "not before" allows 1 ms.
  EXPECT_GE(total_s, 0.9 - 1e-3) << "stopped before the search's share of the limit";
  EXPECT_LE(search_s, allowed);
  EXPECT_LE(total_s, allowed);
  fs::remove_all(dir);
}

/// What a command with --time-limit `limit` may take, wall-clock.
/// The wall-clock time a run with `limit` may take: the limit, 5 %, and half a second (times
/// the build's time factor) for the work after the deadline, stretched by the machine's
/// load during the run (LoadStretch: a wall second of a loaded machine is less work).
double Allowed(double limit, const RunResult& r) {
  return limit * 1.05 + 0.5 * TestTimeFactor() * nudge::test::LoadStretch(r.cpu_seconds, r.seconds);
}

/// Runs nudge with `args` and checks that it ended within Allowed(limit) with exit code
/// `exit_code` and a complete report; returns the parsed report.
json RunWithinLimit(const std::vector<std::string>& args, double limit, int exit_code, const fs::path& report,
                    const fs::path& dir) {
  const RunResult r = RunNudgeArgs(args, dir, 300.0);
  EXPECT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, exit_code) << r.out << r.err;
  std::printf("nudge %s --time-limit %g: %.3f s (allowed %.3f s)\n", args.front().c_str(), limit, r.seconds,
              Allowed(limit, r));
  EXPECT_LE(r.seconds, Allowed(limit, r)) << r.out << r.err;
  const json parsed = json::parse(ReadFileText(report), nullptr, false);
  EXPECT_FALSE(parsed.is_discarded()) << report << " is not complete JSON";
  return parsed;
}

// One motion check of millions of poses (the slab scene, --resolution 1e-5, --range 100):
// the stop is polled inside CheckMotion.
TEST(Limits, TimeLimitEndsALongMotionCheck) {
  const fs::path dir = FreshScratch("limit_motion");
  const json report = RunWithinLimit({"plan", nudge::test::SlabScene(dir).string(), "--resolution", "1e-5",
                                      "--range", "100", "--threads", "1", "--time-limit", "2", "--no-pictures",
                                      "-o", (dir / "out").string()},
                                     2.0, 1, dir / "out" / "report.json", dir);
  EXPECT_EQ(report.value("status", std::string()), "timeout");
  EXPECT_TRUE(report["path"].empty());
  fs::remove_all(dir);
}

// Reading 1,000 parts, each mesh parsed in a child process (1.3 ms a part on a machine with
// cheap forks, 10 ms to 80 ms on others, so 1.3 s to 80 s), under a limit of half a second:
// the limit counts from the command's start and ends the reading; the report says where it
// stopped. (Not more parts, so that the one step not polled, yaml-cpp parsing the scene's
// text, about 0.2 ms a part, and unwinding its nodes stay short. With 300 parts and a limit
// of 1 s the reading ended in 0.4 s on a machine with cheap forks, and the test failed.)
TEST(Limits, TimeLimitEndsTheLoadingOfAScene) {
  const fs::path dir = FreshScratch("limit_loading");
  const json report = RunWithinLimit({"plan", nudge::test::ManyPartsScene(dir, 1000).string(), "--time-limit",
                                      "0.5", "--no-pictures", "-o", (dir / "out").string()},
                                     0.5, 1, dir / "out" / "report.json", dir);
  EXPECT_EQ(report.value("status", std::string()), "timeout");
  EXPECT_NE(report.value("message", std::string()).find("reading the scene"), std::string::npos) << report.dump();
  fs::remove_all(dir);
}

// The pictures come after the report, within the same limit: pins-8 is solved in a fraction
// of that limit (1 s, times the test time factor: 3 s under the sanitizers, where the search
// and post-processing take about 1.4 s), and its 18 pictures and charts take longer than
// the rest of it (about 2.4 s here, several times that under the sanitizers), so only the
// deadline polled between pictures ends the run in time. The report is complete, the path
// solved, and the summary says the rest was not drawn.
TEST(Limits, TimeLimitEndsThePictures) {
  const fs::path dir = FreshScratch("limit_pictures");
  const double limit = TestTimeFactor();
  const RunResult r = RunNudgeArgs({"plan", BundledScene("pins-8"), "--time-limit", std::to_string(limit), "-o",
                                    (dir / "out").string()},
                                   dir, 300.0);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::printf("nudge plan pins-8 --time-limit %g with pictures: %.3f s (allowed %.3f s)\n", limit, r.seconds,
              Allowed(limit, r));
  EXPECT_LE(r.seconds, Allowed(limit, r)) << r.out << r.err;
  const json report = json::parse(ReadFileText(dir / "out" / "report.json"), nullptr, false);
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report.value("status", std::string()), "solved");
  std::size_t pngs = 0;
  for (const auto& entry : fs::directory_iterator(dir / "out")) pngs += entry.path().extension() == ".png";
  // The summary says the rest was not drawn exactly when a picture was left out.
  EXPECT_EQ(pngs < 18, r.out.find("(the time limit ran out: the rest not drawn)") != std::string::npos) << r.out;
  fs::remove_all(dir);
}

// --needed on slot-tab: the path is found at once, then the tab fixed in place has no
// path, so each of its trials would run the whole limit. The trials share the command's
// budget: the run ends at the limit, the path stays solved and the verdict not reached
// is null.
TEST(Limits, NeededSharesTheCommandsTimeLimit) {
  const fs::path dir = FreshScratch("limit_needed");
  const json report = RunWithinLimit({"plan", BundledScene("slot-tab"), "--needed", "--time-limit", "3",
                                      "--no-pictures", "-o", (dir / "out").string()},
                                     3.0, 0, dir / "out" / "report.json", dir);
  EXPECT_EQ(report.value("status", std::string()), "solved");
  bool tab_seen = false;
  for (const json& part : report["parts"])
    if (part["name"] == "tab") {
      tab_seen = true;
      EXPECT_TRUE(part["needed"].is_null()) << "a verdict from trials the deadline cut: " << part.dump();
    }
  EXPECT_TRUE(tab_seen);
  EXPECT_NE(report.value("message", std::string()).find("necessity"), std::string::npos) << report.dump();
  fs::remove_all(dir);
}

// min-play: every phase and level shares the one --time-limit of the run.
TEST(Limits, MinPlaySharesOneTimeLimit) {
  const fs::path dir = FreshScratch("limit_min_play");
  const json report = RunWithinLimit({"min-play", BundledScene("slot-tab"), "--trials", "50", "--precision",
                                      "0.000001", "--time-limit", "3", "-o", (dir / "out").string()},
                                     3.0, 1, dir / "out" / "report.json", dir);
  EXPECT_EQ(report.value("status", std::string()), "time_limit");
  // When the limit ends the run, every part still gets the bracket found so far: once any
  // path was found (the common search's), it is an upper bound for every part.
  if (report.contains("common") && report["common"].is_object() && report["common"]["min_play"].is_number()) {
    ASSERT_TRUE(report["parts"].is_array());
    for (const json& p : report["parts"]) EXPECT_TRUE(p["min_play"].is_number()) << p.dump();
  }
  fs::remove_all(dir);
}

TEST(Limits, MaxNodesStopsTheSearchWithItsOwnStatus) {
  const fs::path dir = FreshScratch("limit_nodes");
  const RunResult help = RunNudgeArgs({"plan", "--help"}, dir, 60.0);
  if (help.out.find("--max-nodes") == std::string::npos)
    GTEST_SKIP() << "`nudge plan` has no --max-nodes option in this build yet; this test "
                    "runs once it has";
  const RunResult r = RunNudgeArgs(
      {"plan", BundledScene("slot-tab"), "--active", "tab:0", "--time-limit", "0", "--max-nodes", "300",
       "--threads", "1", "--seed", "1", "--no-pictures", "-o", (dir / "out").string()},
      dir, 300.0);
  ASSERT_TRUE(r.exited) << r.Describe();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const json report = json::parse(ReadFileText(dir / "out" / "report.json"));
  EXPECT_EQ(report["status"], "node_limit");
  // Checked before each extend step (two trees here: no part is active), so the last step may
  // add its few nodes past the limit.
  EXPECT_LE(report["nodes"].get<std::uint64_t>(), 310u);
  EXPECT_GE(report["nodes"].get<std::uint64_t>(), 250u) << "stopped long before the node limit";
  fs::remove_all(dir);
}

TEST(Limits, PeakMemoryOfLoadingAMillionTriangleScene) {
#ifdef NUDGE_TEST_ASAN
  GTEST_SKIP() << "memory is not measured in a sanitizer build (its allocator multiplies it)";
#endif
  const fs::path dir = FreshScratch("limit_memory");
  const std::size_t small = WriteSphereStl(dir / "small.stl", 4, 4, 10.0);
  const std::size_t triangles = WriteSphereStl(dir / "million.stl", 501, 1000, 10.0);
  ASSERT_EQ(triangles, 1000000u);
  const fs::path robot = fs::path(NUDGE_TEST_DATA_DIR) / "meshes" / "octahedron_binary.stl";
  const long base_kb =
      MeasureSceneLoad(WriteSceneWithPart(dir, "small", robot, dir / "small.stl"), small).peak_rss_kb;
  const LoadMeasurement big = MeasureSceneLoad(WriteSceneWithPart(dir, "million", robot, dir / "million.stl"), triangles);
  const long big_kb = big.peak_rss_kb;
  const double seconds = big.seconds;
  ASSERT_GT(base_kb, 0) << "loading the small scene failed";
  ASSERT_GT(big_kb, 0) << "loading the million-triangle scene failed";
  const double per_triangle = (big_kb - base_kb) * 1024.0 / static_cast<double>(triangles - small);
  // What the result itself holds: 12 bytes of indices a triangle, 24 bytes a vertex (about
  // half a vertex a triangle in a closed mesh).
  std::printf(
      "loading a %zu-triangle part (%.1f MB binary STL): peak RSS %.1f MiB over a "
      "baseline of %.1f MiB, %.0f bytes per triangle (the mesh kept, computed: 24), %.2f s\n",
      triangles, fs::file_size(dir / "million.stl") / 1e6, big_kb / 1024.0, base_kb / 1024.0,
      per_triangle, seconds);
  RecordProperty("peak_rss_kb", static_cast<int>(big_kb));
  RecordProperty("bytes_per_triangle", static_cast<int>(per_triangle));
  EXPECT_LT(per_triangle, 300.0);
  fs::remove_all(dir);
}

}  // namespace
