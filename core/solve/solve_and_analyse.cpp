#include "core/solve/solve_and_analyse.h"

#include <optional>
#include <utility>

#include "core/space/config_space.h"
#include "core/path/path_postprocess.h"
#include "core/util/demand.h"

namespace nudge {

SolveOutcome SolveAndAnalyse(const Scene& scene, const PlannerOptions& options, CollisionChecker& checker,
                             const StopCondition& stop, const SolveSettings& settings) {
  NUDGE_DEMAND(options.resolution.has_value(), "SolveAndAnalyse: the options' resolution must be set");
  const auto step = [&](const char* what) {
    if (settings.on_step) settings.on_step(what);
  };
  SolveOutcome out;
  // Step 4 is skipped, or its partial answer dropped, once the interrupt is set or the
  // checker's stop (the command's deadline) is reached.
  const auto stopped = [&] {
    const bool interrupt = (settings.interrupt != nullptr && settings.interrupt->load()) || checker.Stop().Interrupted();
    if (interrupt) out.depth_pass_interrupted = true;
    else if (checker.Stop().DeadlinePassed()) out.depth_pass_timed_out = true;
    return out.depth_pass_interrupted || out.depth_pass_timed_out;
  };
  const PlanResult result = Plan(scene, options, checker, stop, settings.on_progress);
  out.search_status = result.status;
  std::optional<PostProcessResult> post;
  if (result.status == PlanStatus::kSolved) {
    step("post-processing: shortening the path, minimising displacements, verifying at 10x");
    const ConfigSpace space = ConfigSpace::FromScene(scene, options);
    PostProcessOptions post_options;
    post_options.interrupt = settings.interrupt != nullptr ? settings.interrupt : stop.Interrupt();
    post_options.deadline = stop.Deadline();
    // The zeroing asks the analyser for escape directions (core/path/displacement_zeroing.h),
    // only where the depth pass will want it anyway: its convex decomposition costs time.
    if (settings.depth_pass != DepthPass::kOff) post_options.analyser = settings.analyser;
    post = PostProcessPath(checker, space, scene, result.path, *options.resolution, result.seed, post_options);
  }
  out.report = MakePlanReport(scene, options, checker.BackendName(), result, std::move(post));

  const PlanReport& r = out.report;
  const bool due = settings.depth_pass == DepthPass::kReportedPath
                       ? !r.path.empty()
                       : settings.depth_pass == DepthPass::kVerifiedPath && r.status == "solved";
  if (!due || !settings.analyser) return out;
  if (stopped()) return out;
  step("penetration depth along the path");
  PenetrationDepthAnalyser* analyser = settings.analyser();
  if (analyser == nullptr) {
    stopped();  // a null analyser may be one whose building the signal ended
    return out;
  }
  if (stopped()) return out;
  PathPenetration pass = AnalysePathPenetration(*analyser, scene, out.report.path, options.interpolation,
                                                *options.resolution, checker.ContactTolerance(), checker.Stop());
  if (pass.cut_short) {
    stopped();
    return out;
  }
  out.report.penetration = std::move(pass);
  return out;
}

}  // namespace nudge
