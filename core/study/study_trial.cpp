#include "core/study/study_trial.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/analysis/motion_limits.h"
#include "core/plan/planner.h"
#include "core/plan/planner_variants.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"

namespace nudge {

bool IsStudyVariant(const std::string& name) {
  return name == kConfiguredVariant || FindPlannerVariant(name).has_value();
}

Scene PlayLevelScene(const Scene& scene, double play) {
  Scene out = scene;
  for (Part& p : out.parts)
    if (p.Active()) p.play = play;
  return out;
}

PlannerOptions TrialOptions(const PlannerOptions& base, const Scene& play_scene, const std::string& variant,
                            std::uint64_t seed) {
  PlannerOptions o = base;
  if (variant != kConfiguredVariant) {
    const std::optional<PlannerOptions> v = ApplyPlannerVariant(variant, base);
    if (!v) {
      std::fprintf(stderr, "TrialOptions: unknown variant '%s'\n", variant.c_str());
      std::abort();
    }
    o = *v;
  }
  o.seed = seed;
  if (!o.resolution) o.resolution = DefaultResolution(play_scene);
  if (!o.range) o.range = DefaultRange(play_scene);
  return o;
}

void CheckTrialResolutions(const Scene& scene, const PlannerOptions& base, const std::vector<double>& plays,
                           const std::vector<std::string>& variants, bool resolution_on_command_line) {
  for (const double play : plays) {
    const Scene play_scene = PlayLevelScene(scene, play);
    for (const std::string& variant : variants) {
      const PlannerOptions o = TrialOptions(base, play_scene, variant, 0);
      CheckResolution(play_scene, o.interpolation, *o.resolution,
                      OriginOfResolution(play_scene, o, resolution_on_command_line, "--plays"));
    }
  }
}

StudyTrialRecord RunStudyTrial(const Scene& play_scene, const PlannerOptions& options, const StudyTrialIdentity& id,
                          CollisionChecker& checker,
                          const std::function<PenetrationDepthAnalyser*()>& analyser,
                          const StopSignal& stop) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  StudyTrialRecord r;
  r.play = id.play;
  r.variant = id.variant;
  r.run = id.run;
  r.seed = options.seed;
  r.resolution = *options.resolution;
  r.range = *options.range;

  const StopCondition trial_stop(stop.Within(options.time_limit_s), options.max_iterations);
  SolveSettings solve;
  solve.depth_pass = DepthPass::kVerifiedPath;
  solve.analyser = analyser;
  const PlanStages stages = SolveAndAnalyse(play_scene, options, checker, trial_stop, solve);
  const PlanReport report = MakePlanReport(play_scene, options, checker.BackendName(), stages);

  r.status = report.status;
  r.search_status = stages.search.status;
  r.iterations = report.counters.iterations;
  r.nodes = report.counters.nodes;
  r.collision_checks = report.counters.collision_checks;
  r.motion_checks = report.counters.motion_checks;
  r.time_s = report.counters.time_s;
  r.postprocess_s = report.postprocess ? report.postprocess->time_s : 0.0;
  r.winner_seed = report.seed;
  r.winner_thread = report.thread;
  r.message = report.message;
  if (r.Solved()) {
    r.path_configurations = report.path.size();
    r.path_length = report.path_length;
  }
  for (const PartDisplacement& d : report.parts) {
    StudyTrialPart p;
    p.name = d.name;
    p.play = d.play;
    p.used_displacement = r.Solved() ? d.max_displacement : 0.0;
    p.moved = r.Solved() && d.moved;
    r.parts.push_back(std::move(p));
  }
  if (report.penetration) {
    const PathPenetration& pass = *report.penetration;
    r.penetration_s = pass.time_s;
    for (std::size_t i = 0; i < pass.parts.size() && i < r.parts.size(); ++i) {
      r.parts[i].pd_lower = pass.parts[i].max_lower;
      r.parts[i].pd_upper = pass.parts[i].max_upper;
      r.parts[i].pd_exact = pass.parts[i].exact;
    }
  } else if (stages.depth_pass_interrupted) {
    r.status = PlanStatus::kInterrupted;  // the post-pass did not run: not a complete trial
  }
  r.total_s = std::chrono::duration<double>(Clock::now() - began).count();
  return r;
}

}  // namespace nudge
