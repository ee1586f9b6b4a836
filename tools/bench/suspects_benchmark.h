#pragma once
// `nudge-bench suspects`: what every part a suspect costs (issue 21), on the generated
// assembly of tools/bench/suspects_assembly.h (a cube out of a cup past two lids, both
// needed, among far-away cubes; every part but the cup active with play 1).
//   1. Plan time with few vs many far suspects: `nudge plan`'s search and post-processing
//      (no depth pass) for each --far count, seeds 1 .. --seeds, in one process, every count
//      in the default bounds of the largest (so only the far suspects differ); the median
//      wall-clock and CPU time, collision checks and iterations, and each count's median
//      time as a ratio to the first count's (the baseline, same script).
//   2. min-play on the assembly with --min-play-far far parts (default 198: 200 parts): the
//      parts it names as needed (the truth: the two lids), min plays, and its time (the
//      issue asks for the 2 needed of 200 within 10 minutes on this machine).
// Output: Markdown on stdout.
//
// Wiring (tools/bench/main.cpp): construct a SuspectsCommand, Register(app), and
// `if (suspects.Chosen()) return suspects.Run();` after parsing.

#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct SuspectsBenchOptions {
  std::vector<int> far = {1, 50};  ///< far-part counts of part 1; the first is the baseline
  int seeds = 5;
  int min_play_far = 198;          ///< part 2; < 0: skip it
  double min_play_time_limit_s = 600.0;
  /// Part 1 without the goal connection (PlannerOptions::goal_connect): the search then
  /// iterates (with it, the start's greedy connection solves the assembly at once), so the
  /// per-iteration cost of the far suspects (their offsets drawn, the metric) shows.
  bool no_goal_connect = false;
  bool quiet = false;
};

int RunSuspectsBenchmark(const SuspectsBenchOptions& options);

class SuspectsCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() { return RunSuspectsBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  SuspectsBenchOptions options_;
};

}  // namespace nudge::bench
