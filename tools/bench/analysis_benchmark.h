#pragma once
// `nudge-bench analysis`: the cost of issue 5's analyses on the bundled scenes.
// - Penetration-depth post-pass: per run r (seed DeriveSeed(seed, r)) the scene is planned,
//   post-processed and analysed as `nudge plan` does (core/solve/solve_and_analyse.h), on
//   verified paths.
//   Reported: medians over the runs of the planning time (search + post-processing), the
//   post-pass time, configurations analysed, time per configuration, and the pass's share
//   of the planning time, against the target (share <= 10 %).
// - min-play: SearchMinimalPlay (core/solve/min_play_search.h) with --precision (default 0.02, as
//   `nudge min-play`),
//   --trials (default 3), the adaptive per-trial budget, seeds DeriveSeed(seed, 1000 + r),
//   --min-play-runs times per scene: median, min and max wall-clock time, the common
//   scale and per-part minimal plays found (first run) next to the hand-derived truth of
//   the scene's README ("Expected outcome"; the common scale's truth is the largest
//   minimal play / play) and whether every one is within 5 % of it, against the target
//   (pins-4 <= 60 s); then a table per part of the first run: found, largest failed,
//   truth, error, needed (against the README's), the part's search time and the run's. The
//   time limit (--time-limit, 30 s as `nudge min-play`'s default) also stops the checkers,
//   as the command's does. Every scene gets its min-play runs, also one none of whose
//   post-pass runs was solved (min-play plans its own levels within its own limit).
// Scenes: the arguments, or every models/*/scene.yaml. Markdown tables on stdout.
//
// Wiring (tools/bench/main.cpp): construct an AnalysisCommand, Register(app), and
// `if (analysis.Chosen()) return analysis.Run();` after parsing.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct AnalysisBenchOptions {
  std::vector<std::string> scenes;
  int runs = 5;                 ///< post-pass runs per scene
  int min_play_runs = 3;        ///< min-play runs per scene (0: skip min-play)
  double precision = 0.02;     ///< `nudge min-play`'s default
  int trials = 3;
  double min_play_time_limit_s = 30.0;  ///< per min-play run (`nudge min-play`'s default)
  std::uint64_t seed = 1;
  bool quiet = false;
  std::vector<double> turn;  ///< --turn: roll, pitch, yaw in degrees (tools/bench/turn_option.h), or none
};

int RunAnalysisBenchmark(const AnalysisBenchOptions& options);

class AnalysisCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() { return RunAnalysisBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  AnalysisBenchOptions options_;
};

}  // namespace nudge::bench
