#pragma once
// `nudge plan SCENE -o DIR`: plans a path for the robot in which the active parts get out
// of the way (core/planner.h), post-processes it (shortcut, displacement minimisation,
// re-verification at 10x finer resolution: core/path_postprocess.h), writes
// DIR/report.json (core/plan_report.h) and DIR/path.csv (core/path_csv.h), each to a
// temporary name renamed into place, and prints a short summary on stdout: the status,
// the time, which parts moved by how much in which direction, where the report is.
//
// Exit codes (tools/nudge/exit_codes.h): 0 solved; 1 not solved (time or iteration limit,
// or a path that failed the re-verification); 2 bad input (scene or option: nothing is
// written, DIR is not created); 3 invalid start or goal (the report is written with that
// status); 130 interrupted by SIGINT or SIGTERM (the report is written with status
// "interrupted").

#include <string>

#include <CLI/CLI.hpp>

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
  CLI::App* command_ = nullptr;
  SceneOptions scene_;
  PlannerFlags planner_;
  std::string output_dir_;
  bool no_pictures_ = false;
};

}  // namespace nudge::cli
