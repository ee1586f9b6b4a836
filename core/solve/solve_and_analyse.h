#pragma once
// The one sequence every command that plans runs (`nudge plan`, each trial of a min-play
// level in core/solve/play_level.h, each study trial in core/study/study_trial.h):
//   1. plan (core/plan/planner.h) under the caller's stop condition;
//   2. when the search solved, post-process the path (core/path/path_postprocess.h: shortcut,
//      displacement minimisation, re-verification at 10x finer resolution and repair),
//      under the stop condition's signal (post_options.stop = stop.Signal(): the time
//      limit covers the search and the post-processing; the interrupt) and, when the
//      depth pass is on, with the analyser (the zeroing's escape directions);
//   3. when asked (SolveSettings::depth_pass) and not stopped, the penetration-depth
//      post-pass (core/analysis/penetration_analysis.h) over the path the report will carry
//      (ReportedPath), at the planner's resolution with the checker's contact tolerance;
//      a pass the stop ends leaves stages.penetration empty (a pass over part of the path
//      is no answer) and says why (depth_pass_interrupted / depth_pass_timed_out).
// It returns the stages' results (core/analysis/plan_report.h PlanStages); the caller
// makes the report of them once (MakePlanReport), after any stage of its own (the
// necessity test of `nudge plan --needed`).
// The hard stop is the checker's (CollisionChecker::SetStop: the commands give it their
// deadline and interrupt): it ends a long motion check anywhere in steps 1 to 3, and a
// verification it cuts short makes the status kTimeout or kInterrupted, never solved.
// The stop condition's own time limit (a trial's, within the run's) ends the search and
// bounds the post-processing's optional steps, as before.
// No Bullet type: the checker and the depth analyser are core's interfaces, built by the
// caller from the scene. Deterministic for a seed when the search is stopped by its
// iteration limit (as Plan() and PostProcessPath() are).

#include <functional>
#include <string>

#include "core/space/collision_checker.h"
#include "core/analysis/penetration_analysis.h"
#include "core/analysis/plan_report.h"
#include "core/plan/planner.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "core/space/stop_condition.h"

namespace nudge {

/// Which reported paths get the penetration-depth post-pass (step 3).
enum class DepthPass {
  kOff,
  kReportedPath,   ///< any path the report carries (kSolved or kUnverified): `nudge plan`
  kVerifiedPath,   ///< only a kSolved (verified) path: the study's trials
};

struct SolveSettings {
  DepthPass depth_pass = DepthPass::kOff;
  /// The analyser for the scene, asked only when the pass runs or, with the pass on, by the
  /// post-processing's zeroing (built lazily: the convex decomposition costs time; it may be
  /// asked twice and must then return the same analyser); an empty function or a null
  /// answer skips the pass.
  std::function<PenetrationDepthAnalyser*()> analyser;
  ProgressCallback on_progress;                  ///< the search's progress (may be empty)
  /// Told the name of each step after the search as it starts (may be empty).
  std::function<void(const std::string&)> on_step;
};

/// Runs steps 1 to 3 (see the header comment) and returns their results (necessity left
/// empty). `checker` must have been built from `scene`; `options` must have its resolution
/// set (and its range when the planner needs one: the callers fill both with the planner's
/// defaults). The interrupt and the deadline are `stop`'s (StopCondition::Signal) and the
/// checker's.
PlanStages SolveAndAnalyse(const Scene& scene, const PlannerOptions& options, CollisionChecker& checker,
                           const StopCondition& stop, const SolveSettings& settings);

}  // namespace nudge
