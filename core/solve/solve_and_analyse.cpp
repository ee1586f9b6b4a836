#include "core/solve/solve_and_analyse.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <utility>

#include "core/space/config_space.h"
#include "core/path/path_postprocess.h"

namespace nudge {

PlanStages SolveAndAnalyse(const Scene& scene, const PlannerOptions& options, CollisionChecker& checker,
                           const StopCondition& stop, const SolveSettings& settings) {
  if (!options.resolution) {
    std::fprintf(stderr, "SolveAndAnalyse: the options' resolution must be set\n");
    std::abort();
  }
  const auto step = [&](const char* what) {
    if (settings.on_step) settings.on_step(what);
  };
  PlanStages out;
  // Step 3 is skipped, or its partial answer dropped, once the interrupt is set or the
  // checker's stop (the command's deadline) is reached.
  const auto stopped = [&] {
    if (stop.Signal().Interrupted() || checker.Stop().Interrupted()) out.depth_pass_interrupted = true;
    else if (checker.Stop().DeadlinePassed()) out.depth_pass_timed_out = true;
    return out.depth_pass_interrupted || out.depth_pass_timed_out;
  };
  out.search = Plan(scene, options, checker, stop, settings.on_progress);
  if (out.search.status == PlanStatus::kSolved) {
    step("post-processing: shortening the path, minimising displacements, verifying at 10x");
    const ConfigSpace space = ConfigSpace::FromScene(scene, options);
    PostProcessOptions post_options;
    post_options.stop = stop.Signal();
    // The zeroing asks the analyser for escape directions (core/path/displacement_zeroing.h),
    // only where the depth pass will want it anyway: its convex decomposition costs time.
    if (settings.depth_pass != DepthPass::kOff) post_options.analyser = settings.analyser;
    out.postprocess =
        PostProcessPath(checker, space, scene, out.search.path, *options.resolution, out.search.seed, post_options);
  }

  const Path& path = ReportedPath(out);
  const bool due = settings.depth_pass == DepthPass::kReportedPath
                       ? !path.empty()
                       : settings.depth_pass == DepthPass::kVerifiedPath && ReportStatus(out) == PlanStatus::kSolved;
  if (!due || !settings.analyser) return out;
  if (stopped()) return out;
  step("penetration depth along the path");
  PenetrationDepthAnalyser* analyser = settings.analyser();
  if (analyser == nullptr) {
    stopped();  // a null analyser may be one whose building the signal ended
    return out;
  }
  if (stopped()) return out;
  PathPenetration pass = AnalysePathPenetration(*analyser, scene, path, options.interpolation,
                                                *options.resolution, checker.ContactTolerance(), checker.Stop());
  if (pass.cut_short) {
    stopped();
    return out;
  }
  out.penetration = std::move(pass);
  return out;
}

}  // namespace nudge
