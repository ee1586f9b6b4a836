#pragma once
// `nudge-bench ompl`: nudge's planner against OMPL's RRTConnect with FCL
// (tools/bench/ompl_rrt_connect.h) on scenes with no active parts, by default the OMPL.app
// problems alpha-1.5 and Twistycool (read from --omplapp-dir, default the build's
// NUDGE_BENCH_OMPLAPP_DIR; a missing problem is skipped with a message).
//
// Per scene, run i (0 <= i < runs) uses seed DeriveSeed(seed, i) for every planner, and the
// planners take turns within a run (OMPL, nudge default, nudge bidirectional) so that load
// changes on a shared machine hit them alike. Every planner gets the same time limit and
// the same resolution res (default DefaultResolution(scene) = R / 100 there): nudge checks
// motions at MotionSteps(res), OMPL at the longest-valid-segment fractions of
// ompl_rrt_connect.h. "nudge default" is PlannerOptions{}; "nudge bidirectional" the same
// with bidirectional = true.
//
// Independent verification: every solved path, OMPL's and nudge's (raw, before any
// post-processing), is re-checked with nudge's Bullet checker: each configuration, and each
// segment with CheckMotion at res and at res / 10. The tables give how many paths fail.
//
// Output (stdout, Markdown): the motion-check settings per scene; a Table I style table
// (success, mean, median, std. dev., median validity checks, paths failing verification);
// the median ratio OMPL / nudge (">=" / "<=" when a median hit the time limit, see
// tools/bench/run_statistics.h) with the target "nudge no slower than OMPL" (ratio >= 1)
// as PASS / FAIL (the exit code does not change on a miss). JSON (--json FILE): every run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nudge::bench {

struct OmplBenchOptions {
  std::vector<std::string> scenes;  ///< empty: alpha-1.5.cfg and Twistycool.cfg in omplapp_dir
  std::string omplapp_dir;          ///< empty: NUDGE_BENCH_OMPLAPP_DIR
  int runs = 5;
  double time_limit_s = 60.0;
  std::uint64_t seed = 1;
  std::optional<double> resolution;  ///< unset: DefaultResolution of each scene
  std::optional<double> ompl_range;  ///< unset: OMPL's default range
  bool skip_bidirectional = false;
  std::string json;
  bool quiet = false;
};

/// Returns 0, or 2 on bad input (a scene that does not load or has active parts).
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
