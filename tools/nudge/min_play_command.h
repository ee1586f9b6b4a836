#pragma once
// `nudge min-play SCENE -o DIR`: the paper's decreasing-play procedure, automated
// (core/solve/min_play_search.h): the smallest common play scale for all active parts, then per
// part the smallest play with the others kept, and whether the part is needed at all
// (core/solve/part_necessity.h). Writes DIR/report.json (min-play's schema, README
// "nudge min-play"), DIR/path.csv (the best path of the common search), DIR/path-PART.csv
// (each part's best path) and DIR/report.html, each atomically, and prints a summary.
//
// Options: the planner's (tools/nudge/planner_flags.h) with one change of meaning:
// --time-limit S is the limit of the whole run (default: none), not of one search;
// --trial-time S is the search time per trial (default: adaptive, 20 times the slowest
// successful trial at the scene's plays, at least 0.5 s, at most the scene's planner time
// limit); --max-iterations N bounds each trial's search. --trials R (default 3),
// --precision P (relative, default 0.02; the bracket also stops at the planner's
// resolution), --no-local-optimisation.
//
// Exit codes: 0 every part got a minimal play; 1 some part got none (no path even at the
// scene's play) or the time limit ended the run first; 2 bad input; 130 interrupted
// (Ctrl-C or SIGTERM: the report is written, status "interrupted", with what was found).

#include <string>

#include <CLI/CLI.hpp>

#include "tools/nudge/planner_flags.h"
#include "tools/nudge/scene_options.h"

namespace nudge::cli {

class MinPlayCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  SceneOptions scene_;
  PlannerFlags planner_;
  std::string output_dir_;
  int trials_ = 3;
  double precision_ = 0.02;
  double trial_time_s_ = 0.0;
  bool no_local_ = false;
};

}  // namespace nudge::cli
