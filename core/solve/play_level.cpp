#include "core/solve/play_level.h"

#include <chrono>
#include <string>

#include "core/analysis/motion_limits.h"
#include "core/plan/planner.h"
#include "core/util/demand.h"
#include "core/util/rng.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"

namespace nudge {

Scene SceneWithPlays(const Scene& scene, const std::vector<double>& plays) {
  const std::vector<std::size_t> active = scene.ActivePartIndices();
  NUDGE_DEMAND(plays.size() == active.size(), "SceneWithPlays: " + std::to_string(plays.size()) +
                                                  " plays for " + std::to_string(active.size()) +
                                                  " active parts");
  Scene out = scene;
  for (std::size_t q = 0; q < active.size(); ++q) {
    NUDGE_DEMAND(plays[q] >= 0.0, "SceneWithPlays: negative play");
    out.parts[active[q]].play = plays[q];
  }
  return out;
}

std::vector<double> ActivePlays(const Scene& scene) {
  std::vector<double> out;
  for (const std::size_t i : scene.ActivePartIndices()) out.push_back(scene.parts[i].play);
  return out;
}

LevelOutcome RunPlayLevel(const Scene& scene, const std::vector<double>& plays,
                          const PlannerOptions& options, const CheckerFactory& make_checker,
                          const LevelSettings& settings, std::uint64_t stream) {
  const auto began = std::chrono::steady_clock::now();
  LevelOutcome out;
  out.plays = plays;
  out.scene = SceneWithPlays(scene, plays);
  PlannerOptions o = options;
  o.time_limit_s = settings.trial_time_s;
  o.max_iterations = settings.trial_iterations;
  if (!o.resolution) o.resolution = DefaultResolution(scene);  // the original scene's
  CheckResolution(out.scene, o.interpolation, *o.resolution, OriginOfResolution(scene, options, false));
  if (!o.range) o.range = DefaultRange(scene);
  const StopSignal& run_stop = settings.stop;
  const auto stopped = [&] {
    if (const auto why = run_stop.Reached()) {
      (*why == PlanStatus::kInterrupted ? out.interrupted : out.out_of_time) = true;
      return true;
    }
    return false;
  };
  std::unique_ptr<CollisionChecker> checker;
  try {
    checker = make_checker(out.scene);
  } catch (const StopRequested&) {
    stopped();
    out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return out;
  }
  for (int r = 0; r < settings.trials; ++r) {
    if (stopped()) break;
    if (settings.on_trial) settings.on_trial(r);
    const auto t0 = std::chrono::steady_clock::now();
    o.seed = DeriveSeed(options.seed, stream, static_cast<std::uint64_t>(r));
    const StopCondition stop(run_stop.Within(o.time_limit_s), o.max_iterations);
    PlanStages solved = SolveAndAnalyse(out.scene, o, *checker, stop, SolveSettings{});
    TrialRecord t;
    t.seed = o.seed;
    t.status = ReportStatus(solved);
    t.iterations = solved.search.counters.iterations;
    t.search_time_s = solved.search.counters.time_s;
    t.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.iterations += t.iterations;
    out.trials.push_back(t);
    if (t.status == PlanStatus::kInterrupted) {
      out.interrupted = true;
      break;
    }
    // A trial the run's deadline ended is no failed trial: the level has no answer.
    if (t.status != PlanStatus::kSolved && run_stop.DeadlinePassed()) {
      out.out_of_time = true;
      break;
    }
    if (t.status == PlanStatus::kSolved) {
      ++out.successes;
      out.path = std::move(solved.postprocess->path);  // ReportedPath(solved): verified
      out.path_seed = solved.search.seed;
      break;
    }
  }
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return out;
}

}  // namespace nudge
