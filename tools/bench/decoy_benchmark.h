#pragma once
// `nudge-bench decoys`: whether parts that need not move end with zero displacement
// (issue 20), over many seeds. Each scene (the arguments, or every models/*/scene.yaml)
// is planned as `nudge plan` does (core/solve/solve_and_analyse.h: search, post-processing
// with the minimisation and zeroing, depth pass) with seeds 1 .. --seeds, each run at the
// scene's time limit. A part the scene's README ("Expected outcome") says need not move
// is a decoy; a solved run with a decoy at any non-zero offset counts as a miss.
// Output (stdout, Markdown): per scene the runs solved, the misses, the largest decoy
// displacement, the zeroing's second attempts that were kept, and the median run time.
//
// Wiring (tools/bench/main.cpp): construct a DecoyCommand, Register(app), and
// `if (decoys.Chosen()) return decoys.Run();` after parsing.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct DecoyBenchOptions {
  std::vector<std::string> scenes;
  int seeds = 20;  ///< seeds 1 .. seeds
  bool quiet = false;
  std::vector<double> turn;  ///< --turn: roll, pitch, yaw in degrees (tools/bench/turn_option.h), or none
};

int RunDecoyBenchmark(const DecoyBenchOptions& options);

class DecoyCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() { return RunDecoyBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  DecoyBenchOptions options_;
};

}  // namespace nudge::bench
