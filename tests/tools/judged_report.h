#pragma once
// The tools tests' use of the FCL judge (tests/support/fcl_path_judge.h): the path a real
// `nudge plan` run wrote (path.csv in its report folder) is read back and judged at 10x the
// resolution report.json says the run planned with, under its interpolation. Header-only
// (inline) because all tests/tools/*_test.cpp link into one executable.

#include <gtest/gtest.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/path/path_csv.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene_loader.h"
#include "tests/core/file_text.h"
#include "tests/support/fcl_path_judge.h"

namespace nudge::test {

/// When the run in `folder` says "solved", records a gtest failure unless the FCL judge
/// finds every pose of its path.csv free in the scene of `scene_file` (as the run read it:
/// no --active overrides). Returns whether a path was judged.
inline bool ExpectSolvedPathJudgedFree(const std::filesystem::path& scene_file, const std::filesystem::path& folder) {
  const nlohmann::json report = nlohmann::json::parse(ReadFileText(folder / "report.json"));
  if (report.at("status") != "solved") return false;
  const Scene scene = LoadScene(scene_file);
  std::ifstream csv(folder / "path.csv");
  const PathTable table = ReadPathCsv(csv, (folder / "path.csv").string());
  const std::clock_t c0 = std::clock();
  const judge::FclPathJudge judge(scene);
  EXPECT_EQ(table.part_names, judge.ActivePartNames()) << "path.csv's offset columns vs the parts of play > 0";
  const std::string interpolation = report.at("planner").at("interpolation");
  const auto mode = ParseObstacleInterpolation(interpolation);
  EXPECT_TRUE(mode.has_value()) << interpolation;
  if (!mode) return false;
  const double resolution = report.at("planner").at("resolution").get<double>();
  const judge::PathVerdict verdict = judge.Judge(table.path, *mode, resolution);
  EXPECT_TRUE(verdict.free) << folder.string() << ": the FCL judge: " << verdict.failure;
  std::printf("  judged %s: %zu configurations, %llu poses, %.3f s cpu\n", folder.string().c_str(), table.path.size(),
              static_cast<unsigned long long>(verdict.poses), double(std::clock() - c0) / CLOCKS_PER_SEC);
  return true;
}

}  // namespace nudge::test
