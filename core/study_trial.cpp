#include "core/study_trial.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/config_space.h"
#include "core/path_postprocess.h"
#include "core/plan_report.h"
#include "core/planner.h"
#include "core/planner_variants.h"
#include "core/stop_condition.h"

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

StudyTrialRecord RunStudyTrial(const Scene& play_scene, const PlannerOptions& options, const StudyTrialIdentity& id,
                          CollisionChecker& checker,
                          const std::function<PenetrationDepthAnalyser*()>& analyser,
                          const std::atomic<bool>* interrupt) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  StudyTrialRecord r;
  r.play = id.play;
  r.variant = id.variant;
  r.run = id.run;
  r.seed = options.seed;
  r.resolution = *options.resolution;
  r.range = *options.range;

  const StopCondition stop(options.time_limit_s, options.max_iterations, std::nullopt, interrupt);
  const PlanResult result = Plan(play_scene, options, checker, stop);
  std::optional<PostProcessResult> post;
  if (result.status == PlanStatus::kSolved) {
    const ConfigSpace space = ConfigSpace::FromScene(play_scene, options);
    PostProcessOptions post_options;
    post_options.interrupt = interrupt;
    post_options.deadline = stop.Deadline();
    post = PostProcessPath(checker, space, play_scene, result.path, *options.resolution, result.seed,
                           post_options);
  }
  const double post_s = post ? post->time_s : 0.0;
  const PlanReport report = MakePlanReport(play_scene, options, checker.BackendName(), result, std::move(post));

  r.status = report.status;
  r.search_status = ToString(result.status);
  r.iterations = result.counters.iterations;
  r.nodes = result.counters.nodes;
  r.collision_checks = result.counters.collision_checks;
  r.motion_checks = result.counters.motion_checks;
  r.time_s = result.counters.time_s;
  r.postprocess_s = post_s;
  r.winner_seed = result.seed;
  r.winner_thread = result.thread;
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
  PenetrationDepthAnalyser* pd = nullptr;
  if (r.Solved() && analyser && !(interrupt != nullptr && interrupt->load())) pd = analyser();
  if (r.Solved() && pd != nullptr && !(interrupt != nullptr && interrupt->load())) {
    const PathPenetration pass = AnalysePathPenetration(*pd, play_scene, report.path, options.interpolation,
                                                        *options.resolution, checker.ContactTolerance());
    r.penetration_s = pass.time_s;
    for (std::size_t i = 0; i < pass.parts.size() && i < r.parts.size(); ++i) {
      r.parts[i].pd_lower = pass.parts[i].max_lower;
      r.parts[i].pd_upper = pass.parts[i].max_upper;
      r.parts[i].pd_exact = pass.parts[i].exact;
    }
  } else if (r.Solved() && analyser && interrupt != nullptr && interrupt->load()) {
    r.status = "interrupted";  // the post-pass did not run: not a complete trial
  }
  r.total_s = std::chrono::duration<double>(Clock::now() - began).count();
  return r;
}

}  // namespace nudge
