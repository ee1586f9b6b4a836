#include "tools/bench/suspects_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/plan/planner.h"
#include "core/solve/min_play_search.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"
#include "tools/bench/run_statistics.h"
#include "tools/bench/suspects_assembly.h"

namespace nudge::bench {
namespace {

constexpr double kPlay = 1.0;

PlannerOptions OptionsFor(const Scene& scene) {
  PlannerOptions options = scene.planner;
  options.resolution = DefaultResolution(scene);
  options.range = DefaultRange(scene);
  return options;
}

struct CountRow {
  int far = 0;
  std::vector<RunTime> wall;
  std::vector<double> cpu, checks, iterations;
};

/// `bounds_far`: the far-part count whose default bounds every count plans in, so that the
/// counts differ in their far suspects only (more far parts would widen the bounds).
CountRow PlanRuns(int far, int bounds_far, const SuspectsBenchOptions& o) {
  Scene scene = SuspectsAssembly(far, kPlay);
  scene.bounds = SuspectsAssembly(bounds_far, kPlay).bounds;
  PlannerOptions options = OptionsFor(scene);
  options.goal_connect = !o.no_goal_connect;
  const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
  CountRow row;
  row.far = far;
  for (int seed = 1; seed <= o.seeds; ++seed) {
    options.seed = static_cast<std::uint64_t>(seed);
    SolveSettings settings;
    settings.depth_pass = DepthPass::kOff;
    const double cpu = ProcessCpuSeconds();
    const auto began = std::chrono::steady_clock::now();
    const PlanStages stages =
        SolveAndAnalyse(scene, options, *checker, StopCondition(options.time_limit_s, std::nullopt), settings);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    row.wall.push_back({wall, ReportStatus(stages) == PlanStatus::kSolved});
    row.cpu.push_back(ProcessCpuSeconds() - cpu);
    row.checks.push_back(static_cast<double>(stages.search.counters.collision_checks));
    row.iterations.push_back(static_cast<double>(stages.search.counters.iterations));
    if (!o.quiet)
      std::fprintf(stderr, "  %d far suspects, seed %d: %s, %.3f s, %llu iterations\n", far, seed,
                   ToString(ReportStatus(stages)).c_str(), wall,
                   static_cast<unsigned long long>(stages.search.counters.iterations));
  }
  return row;
}

int MinPlayRun(const SuspectsBenchOptions& o) {
  const Scene scene = SuspectsAssembly(o.min_play_far, kPlay);
  const PlannerOptions options = OptionsFor(scene);
  const CheckerFactory factory = [](const Scene& s) { return collision::MakeChecker(s, collision::Backend::kBullet); };
  MinPlaySettings settings;  // as `nudge min-play` with its defaults
  settings.precision_floor = *options.resolution / 100.0;
  settings.time_limit_s = o.min_play_time_limit_s;
  const auto checker = factory(scene);
  const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
  const auto began = std::chrono::steady_clock::now();
  const MinPlayResult r = SearchMinimalPlay(scene, options, factory, settings, analyser.get());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::string needed;
  int undecided = 0;
  for (const PlaySearch& s : r.parts) {
    if (!s.necessity) {
      ++undecided;
      continue;
    }
    if (s.necessity->needed)
      needed += (needed.empty() ? "" : ", ") + s.name + " (min play " +
                (s.min_play ? FixedText(*s.min_play, 3) : std::string("-")) + ")";
  }
  std::cout << "\n## min-play, every part a suspect (play " << FixedText(kPlay, 1) << ", " << scene.parts.size()
            << " parts, " << r.parts.size() << " active)\n\n"
            << "| parts | named needed | undecided | out of time | time (s) |\n| --- | --- | --- | --- | --- |\n"
            << "| " << scene.parts.size() << " | " << (needed.empty() ? "none" : needed) << " | " << undecided
            << " | " << (r.out_of_time ? "yes" : "no") << " | " << FixedText(wall, 1) << " |\n"
            << "\nTruth: lid-east and lid-west are needed (min play 0.5 each), no far part is.\n";
  return 0;
}

}  // namespace

int RunSuspectsBenchmark(const SuspectsBenchOptions& o) {
  std::cout << "## Plan time with far-away suspects (search and post-processing, no depth pass"
            << (o.no_goal_connect ? ", no goal connection" : "") << "; seeds 1 .. " << o.seeds
            << "; every count in the bounds of the largest)\n\n"
            << "| far suspects | solved | median wall (s) | median CPU (s) | median collision checks | median "
               "iterations | wall vs " << o.far.front() << " far |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  RunStats baseline;
  const int bounds_far = *std::max_element(o.far.begin(), o.far.end());
  for (std::size_t k = 0; k < o.far.size(); ++k) {
    const CountRow row = PlanRuns(o.far[k], bounds_far, o);
    const RunStats stats = Summarise(row.wall);
    if (k == 0) baseline = stats;
    std::cout << "| " << row.far << " | " << stats.solved << "/" << stats.runs << " | " << FixedText(stats.median_s, 3)
              << " | " << FixedText(Median(row.cpu), 3) << " | " << FixedText(Median(row.checks), 0) << " | "
              << FixedText(Median(row.iterations), 0) << " | " << RatioText(MedianRatio(stats, baseline), 2)
              << " |\n";
  }
  if (o.min_play_far >= 0) return MinPlayRun(o);
  return 0;
}

void SuspectsCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("suspects", "What every part a suspect costs: plan time with far suspects, min-play "
                                            "on 200 parts of which 2 are needed");
  command_->add_option("--far", options_.far, "Far-part counts to plan with (the first is the baseline)")
      ->delimiter(',')
      ->allow_extra_args(false);  // one comma-separated value per --far, as --problems
  command_->add_option("--seeds", options_.seeds, "Seeds 1 .. N per count")->check(CLI::Range(1, 1000));
  command_->add_option("--min-play-far", options_.min_play_far,
                       "Far parts of the min-play run (default 198: 200 parts); -1 skips it");
  command_->add_option("--min-play-time-limit", options_.min_play_time_limit_s, "min-play's time limit (s)");
  command_->add_flag("--no-goal-connect", options_.no_goal_connect,
                     "Plan without the goal connection, so that the search iterates");
  command_->add_flag("--quiet", options_.quiet, "No per-run lines on stderr");
}

}  // namespace nudge::bench
