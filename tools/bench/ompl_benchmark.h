#pragma once
// `nudge-bench ompl`: nudge's planner against OMPL's RRTConnect with FCL
// (tools/bench/ompl_rrt_connect.h), by default on the ten OMPL.app problems of
// kOmplProblems (read from --omplapp-dir, default the build's NUDGE_BENCH_OMPLAPP_DIR; a
// missing problem is skipped with a message; --problems picks rows by name, also the
// bundled active-obstacle scenes of kOmplActiveProblems; positional scene files replace
// them). On a scene with active parts OMPL plans the naive augmented space SE3 x R^3k
// (ompl_rrt_connect.h), its paths verified with the active parts moving linearly, and the
// target is "OMPL / nudge >= 10 and every nudge run solved" (issue 20).
//
// Two tables (--tables equal | defaults | both):
// - equal: both planners at the same motion-check density res (default
//   DefaultResolution(scene) = R / 100 there): nudge checks motions at MotionSteps(res),
//   OMPL at the longest-valid-segment fractions of ompl_rrt_connect.h; --runs runs (5);
// - defaults: each planner at its own defaults: OMPL's default longest valid segment
//   fraction (0.01 of each subspace's extent), nudge PlannerOptions{} with resolution and
//   range left to Plan() (as `nudge plan` picks them); --defaults-runs runs (3).
// Both tables share --time-limit (60 s). In table t (0 equal, 1 defaults), run i uses seed
// DeriveSeed(seed, 100 t + i) for every planner, and the planners take turns within a run
// (OMPL, nudge, then each --variant) so that load changes on a shared machine hit them alike.
// "nudge" is PlannerOptions{} with the keys of --nudge-options (a JSON object in the scene's
// `planner:` spelling) applied, in both tables; each --variant JSON adds a row "nudge JSON"
// with its keys applied on top of that (--bidirectional: the variant
// {"bidirectional": true}). The target is OMPL against the "nudge" row.
//
// Independent verification: every solved path, OMPL's and nudge's (raw, before any
// post-processing), is re-checked with nudge's Bullet checker: each configuration, and each
// segment with CheckMotion at res and at res / 10. The detail tables give how many fail.
//
// Output (stdout, Markdown), per table: the motion-check settings per scene; one row per
// problem with, per planner, success count and median time with min and max (a failure
// counted as the time limit); the median ratio OMPL / nudge (">=" / "<=" when a median hit
// the time limit, see tools/bench/run_statistics.h) with the target "nudge no slower than
// OMPL" (ratio >= 1) as PASS / FAIL (the exit code does not change on a miss); a detail
// table (CPU time, checks, verification). JSON (--json FILE): every run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

/// The OMPL.app problems of the comparison (issue 20), in table order.
inline constexpr const char* kOmplProblems[] = {"alpha-1.5", "alpha-1.2", "alpha-1.1", "alpha-1.0",
                                                "Twistycool", "Twistycooler", "bugtrap", "Home",
                                                "Apartment", "cubicles"};
/// The bundled search-needed scenes with active parts (models/NAME/scene.yaml), which
/// --problems also names: OMPL plans them on the naive augmented space.
inline constexpr const char* kOmplActiveProblems[] = {"channel-bends", "decoys-16", "bugtrap-flap", "key-turn",
                                                      "rotate-slot"};

struct OmplBenchOptions {
  std::vector<std::string> scenes;    ///< scene files; empty: `problems` in omplapp_dir
  std::vector<std::string> problems;  ///< names (file stem); empty: all of kOmplProblems
  std::string omplapp_dir;            ///< empty: NUDGE_BENCH_OMPLAPP_DIR
  std::string tables = "both";        ///< equal | defaults | both
  int runs = 5;                       ///< runs of the equal-density table
  int defaults_runs = 3;              ///< runs of the own-defaults table
  double time_limit_s = 60.0;
  std::string clock = "wall";         ///< wall | cpu: what the limit and the times count
  std::uint64_t seed = 1;
  std::optional<double> resolution;  ///< unset: DefaultResolution of each scene
  std::optional<double> ompl_range;  ///< unset: OMPL's default range
  bool bidirectional = false;        ///< also nudge with bidirectional = true
  std::string nudge_options;         ///< JSON object of PlannerOptions keys; empty: defaults
  std::vector<std::string> variants;  ///< JSON objects: more nudge rows, on top of nudge_options
  std::string json;
  bool quiet = false;
};

/// Returns 0, or 2 on bad input (a scene that does not load, an unknown problem name or
/// table, bad --nudge-options).
int RunOmplBenchmark(const OmplBenchOptions& options);

class OmplCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const;
  int Run() { return RunOmplBenchmark(options_); }

 private:
  CLI::App* command_ = nullptr;
  OmplBenchOptions options_;
  double resolution_ = 0.0;
  double ompl_range_ = 0.0;
};

}  // namespace nudge::bench
