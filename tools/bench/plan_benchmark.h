#pragma once
// `nudge-bench plan`: the paper's ablation (its Table I layout) on the bundled scenes.
// Variants, each adding one enhancement to the previous one: the paper's (section III),
// then the ones beyond it (core/plan/search_tuning.h, PlannerOptions::bidirectional, threads):
//   naive            PlannerOptions::NaiveAugmentedRrt() (section II)
//   +uniform         obstacle DOFs sampled uniformly in their balls (III.A)
//   +weights         obstacle weight 1e-3 (III.B)
//   +teleport        teleportation, eq. (4) (III.C)
//   +manhattan       Manhattan-like extend, Algorithm 1 (III.D.1)
//   +alg2            Algorithm 2 (III.D.2): the paper's full planner
//   +translate       SearchTuning::translate_when_blocked
//   +goal-connect    SearchTuning::goal_connect
//   +aligned         PlannerOptions::rotation_sampler kAligned (core/plan/rotation_sampler.h)
//   +push            SearchTuning::push_away
//   +narrow          PlannerOptions::narrow_sampler bridge
//   +slide           SearchTuning::slide_when_blocked
//   bidirectional    a start and a goal tree
//   2-threads        the same on 2 threads (first solution wins)
// (core/plan/planner_variants.h defines them.) "+slide" is PlannerOptions{} (the `nudge plan`
// defaults). Every variant runs
// `runs` times with seeds DeriveSeed(seed, run) (the same seeds for every variant and
// scene), each run stopped by the time limit.
//
// Output (stdout, Markdown tables):
// - Table I layout: one row per scene (Model, Play), per variant the columns Success
//   (solved/runs), Mean, Median, Std. Dev. of the search time (PlanCounters::time_s) over
//   all runs, unsolved runs counted at the time they stopped; a mean or median that is only
//   a lower bound because of timeouts is printed ">= x" (tools/bench/run_statistics.h).
// - Speed-up against the naive baseline run in the same process: median(naive) /
//   median(variant) per scene, ">= x" when naive's median hit the time limit (a lower
//   bound), "<= x" when the variant's did, "n/a" when both did.
// - Counters per scene and variant: median iterations, nodes, collision checks, the mean
//   time per collision check (total search time / total checks), the median process CPU
//   time of a run and total CPU / total wall-clock time (below 1 per thread: the machine
//   was busy with other work, and the wall-clock times overstate the planner's work).
// - The targets where the scenes ran: naive / full >= 10 on pins-4, and the pins-k
//   scaling t(pins-8) / t(pins-1) <= 8, each with PASS / FAIL (a miss does not change the
//   exit code).
// Scaling mode (`--scaling pins`): the scenes are models/pins-{1,2,4,8}, the variants
// (default: +slide and bidirectional) as given; it prints median time per k and
// t(8) / t(1) against the target.
// The JSON (--json FILE) has every run (seed, status, time, counters) and the summaries.
//
// Wiring (tools/bench/main.cpp): construct a PlanCommand, call Register(app) beside the
// other commands, and `if (plan.Chosen()) return plan.Run();` after parsing.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct PlanBenchOptions {
  /// Scene files (.yaml or OMPL.app .cfg); empty: every models/*/scene.yaml of the source
  /// tree (NUDGE_SOURCE_DIR at build time), sorted by name.
  std::vector<std::string> scenes;
  /// Variant names (see above); empty: all of them, in the order above.
  std::vector<std::string> variants;
  std::vector<std::string> active;  ///< --active NAME:PLAY overrides, applied to every scene
  int runs = 10;
  double time_limit_s = 10.0;       ///< per run
  std::uint64_t seed = 1;
  std::optional<double> resolution;  ///< unset: DefaultResolution of each scene
  std::optional<double> range;       ///< unset: DefaultRange of each scene
  std::string json;                  ///< file to write the JSON to; empty: none
  bool quiet = false;                ///< no per-run lines on stderr
  /// "pins": the pins-k scaling mode (scenes models/pins-{1,2,4,8}); empty: the ablation.
  std::string scaling;
};

/// The variant names, in the order of the table.
std::vector<std::string> PlanBenchVariants();

/// Runs the benchmark, prints the table on stdout (and per-run lines on stderr unless
/// quiet), writes the JSON. Returns 0, or 2 on bad input (an unknown variant, a scene
/// that does not load: the message goes to stderr).
int RunPlanBenchmark(const PlanBenchOptions& options);

/// The `plan` subcommand: Register() adds it and its options to the app.
class PlanCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const;
  int Run() { return RunPlanBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  PlanBenchOptions options_;
  double resolution_ = 0.0;
  double range_ = 0.0;
};

}  // namespace nudge::bench
