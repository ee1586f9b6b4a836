// Limits the user sets are honoured, measured on the real executable:
// - --time-limit S: the search stops within 5% of S plus one motion check. This is a
//   wall-clock limit, so it is measured in wall-clock time: the allowance is S * 1.05 plus
//   a margin of 0.25 s for a loaded machine (two shared cores in CI), multiplied by
//   NUDGE_TEST_TIME_FACTOR (default 1; tools/sanitize sets 3 for the slower sanitizer build).
// - --max-nodes N (once the command has it): status "node_limit", exit 1, at most N nodes.
// - Memory: loading a scene with a part of a million triangles (a generated binary STL) in
//   nudge::LoadScene (YAML, assimp, mesh cleaning: everything before collision structures)
//   in a forked child; the test prints the peak resident memory and the bytes per triangle
//   over a small-scene baseline, and fails above 300 bytes per triangle (skipped in a
//   sanitizer build, whose allocator multiplies memory).

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/scene.h"
#include "core/scene_loader.h"
#include "tests/tools/nudge_process.h"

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
  // time_s and the planner's deadline come from different clock readings (a sanitized CI
  // run reported 0.999987 s for the 1 s limit), so "not before the limit" allows 1 ms.
  EXPECT_GE(search_s, 1.0 - 1e-3) << "stopped before the limit";
  EXPECT_LE(search_s, allowed);
  // The report's total also covers reading the scene and writing the report.
  EXPECT_LE(total_s, allowed + 0.5 * TestTimeFactor());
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
  EXPECT_LE(report["nodes"].get<std::uint64_t>(), 300u);
  EXPECT_GE(report["nodes"].get<std::uint64_t>(), 250u) << "stopped long before the node limit";
  fs::remove_all(dir);
}

/// Writes a closed UV sphere of radius r with 2 * (rings - 1) * segments triangles (the
/// pole caps as fans, poles exact so the mesh is closed) as binary STL; returns the count.
std::size_t WriteSphereStl(const fs::path& file, int rings, int segments, double r) {
  std::ofstream out(file, std::ios::binary);
  char header[80] = "nudge limits_test sphere";
  out.write(header, 80);
  const auto count = static_cast<std::uint32_t>(2 * (rings - 1) * segments);
  out.write(reinterpret_cast<const char*>(&count), 4);
  auto point = [&](int i, int j, float* p) {
    const double theta = M_PI * i / rings, phi = 2 * M_PI * j / segments;
    const double s = (i == 0 || i == rings) ? 0.0 : std::sin(theta);
    p[0] = static_cast<float>(r * s * std::cos(phi));
    p[1] = static_cast<float>(r * s * std::sin(phi));
    p[2] = static_cast<float>(i == 0 ? r : i == rings ? -r : r * std::cos(theta));
  };
  std::size_t written = 0;
  auto triangle = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    float data[12] = {};  // normal (left zero), three corners
    point(i0, j0, data + 3);
    point(i1, j1, data + 6);
    point(i2, j2, data + 9);
    out.write(reinterpret_cast<const char*>(data), sizeof data);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
    ++written;
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int jn = (j + 1) % segments;
      if (i > 0) triangle(i, j, i + 1, j, i, jn);               // none at the top pole
      if (i < rings - 1) triangle(i, jn, i + 1, j, i + 1, jn);  // nor at the bottom one
    }
  return written;
}

fs::path SceneWithPart(const fs::path& dir, const std::string& stem, const fs::path& part_mesh) {
  const std::string robot = std::string(NUDGE_TEST_DATA_DIR) + "/meshes/octahedron_binary.stl";
  const fs::path scene = dir / (stem + ".yaml");
  std::ofstream(scene) << "format: 1\nunits: mm\nrobot:\n  name: probe\n  mesh: " << robot
                       << "\n  start: {position: [0, 0, -40]}\n  goal: {position: [0, 0, 40]}\n"
                       << "parts:\n  - {name: ball, mesh: " << part_mesh.string() << ", play: 1}\n";
  return scene;
}

/// Loads `scene` with nudge::LoadScene in a forked child (so the peak is the loading's
/// alone, not this test process's history) and returns the child's peak RSS in KiB; the
/// child fails unless the part has `triangles` triangles.
long PeakRssOfLoadingKb(const fs::path& scene, std::size_t triangles) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    int code = 3;
    try {
      const nudge::Scene loaded = nudge::LoadScene(scene);
      code = loaded.parts.at(0).mesh.TriangleCount() == triangles ? 0 : 4;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "loading failed: %s\n", e.what());
    }
    _exit(code);
  }
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_maxrss;
}

TEST(Limits, PeakMemoryOfLoadingAMillionTriangleScene) {
#ifdef NUDGE_TEST_ASAN
  GTEST_SKIP() << "memory is not measured in a sanitizer build (its allocator multiplies it)";
#endif
  const fs::path dir = FreshScratch("limit_memory");
  const std::size_t small = WriteSphereStl(dir / "small.stl", 4, 4, 10.0);
  const std::size_t triangles = WriteSphereStl(dir / "million.stl", 501, 1000, 10.0);
  ASSERT_EQ(triangles, 1000000u);
  const long base_kb = PeakRssOfLoadingKb(SceneWithPart(dir, "small", dir / "small.stl"), small);
  const auto began = std::chrono::steady_clock::now();
  const long big_kb =
      PeakRssOfLoadingKb(SceneWithPart(dir, "million", dir / "million.stl"), triangles);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  ASSERT_GT(base_kb, 0) << "loading the small scene failed";
  ASSERT_GT(big_kb, 0) << "loading the million-triangle scene failed";
  const double per_triangle = (big_kb - base_kb) * 1024.0 / static_cast<double>(triangles - small);
  // What the result itself holds: 12 bytes of indices a triangle, 24 bytes a vertex (about
  // half a vertex a triangle in a closed mesh).
  std::printf(
      "loading a %zu-triangle part (%.1f MB binary STL): peak RSS %.1f MiB over a "
      "baseline of %.1f MiB, %.0f bytes per triangle (the mesh kept: 24), %.2f s\n",
      triangles, fs::file_size(dir / "million.stl") / 1e6, big_kb / 1024.0, base_kb / 1024.0,
      per_triangle, seconds);
  RecordProperty("peak_rss_kb", static_cast<int>(big_kb));
  RecordProperty("bytes_per_triangle", static_cast<int>(per_triangle));
  EXPECT_LT(per_triangle, 300.0);
  fs::remove_all(dir);
}

}  // namespace
