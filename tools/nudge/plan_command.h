#pragma once
// `nudge plan SCENE -o DIR`: plans a path for the robot in which the active parts get out
// of the way (core/plan/planner.h), post-processes it (shortcut, displacement minimisation,
// re-verification at 10x finer resolution: core/path/path_postprocess.h), writes
// DIR/report.json (core/analysis/plan_report.h) and DIR/path.csv (core/path/path_csv.h), each to a
// temporary name renamed into place, and prints a short summary on stdout: the status,
// the time, which parts moved by how much in which direction, where the report is.
//
// By default the penetration-depth post-pass (core/analysis/penetration_analysis.h) runs on the
// solved path and fills parts[].penetration_depth (--no-penetration-depth skips it). With
// --needed each active part is also tested for necessity (core/solve/part_necessity.h: fixed in
// place, --trials R searches with the planner's limits and seeds derived from the run
// seed) and parts[].needed is filled; without it parts[].needed is null. parts[].min_play
// is always null here (`nudge min-play` computes it).
//
// Exit codes (tools/nudge/exit_codes.h): 0 solved; 1 not solved (time or iteration limit,
// or a path that failed the re-verification); 2 bad input (scene or option: nothing is
// written, DIR is not created); 3 invalid start or goal (the report is written with that
// status); 130 interrupted by SIGINT or SIGTERM (the report is written with status
// "interrupted").
//
// --time-limit is the command's (core/space/stop_condition.h StopSignal): reading the scene,
// building the collision structures, the search, the post-processing, the penetration
// pass and --needed's trials share one deadline counted from the start, and a signal
// stops each of them within a second. Stopped before the search, the report still is
// written: status "timeout" or "interrupted", no path, `message` saying where it stopped.
// The pictures are drawn after the report, outside the limit.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/analysis/plan_report.h"
#include "core/report/report_folder.h"
#include "core/scene/scene.h"

#include "tools/nudge/planner_flags.h"
#include "tools/nudge/scene_options.h"

namespace nudge::cli {

class PlanCommand {
 public:
  /// Registers the subcommand and its options on `app`; the object must outlive parsing.
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  /// Runs it; returns the exit code.
  int Run() const;

 private:
  /// Writes the report with the command's own fields (the scene file as given, the total
  /// time since `began`), draws the pictures when wanted and `stop` (the command's: its
  /// interrupt and time limit) allows, prints the summary; returns the exit code.
  int Finish(PlanReport& report, ReportFolder& folder, const std::filesystem::path& dir, const Scene& scene,
             std::chrono::steady_clock::time_point began, const StopSignal& stop, bool pictures_wanted) const;

  CLI::App* command_ = nullptr;
  SceneOptions scene_;
  PlannerFlags planner_;
  std::string output_dir_;
  bool no_pictures_ = false;
  bool no_penetration_depth_ = false;
  bool needed_ = false;
  int trials_ = 3;
};

}  // namespace nudge::cli
