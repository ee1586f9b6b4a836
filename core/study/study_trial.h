#pragma once
// One trial of a study: plan (core/plan/planner.h), post-process (core/path/path_postprocess.h:
// shortcut, displacement minimisation, verification at 10x finer resolution) and, for a
// verified path, the penetration-depth post-pass (core/analysis/penetration_analysis.h), recorded
// as a StudyTrialRecord (core/study/study_trial_record.h).
//
// The scene of a trial is the study's scene with every active part's play set to the
// trial's play level (PlayLevelScene); the planner options are the study's base options
// with the variant's settings (core/plan/planner_variants.h; "configured" keeps them as they
// are), the trial's seed, and the resolution and range the planner would choose for that
// scene when the study does not fix them. Deterministic for a seed when the search is
// stopped by its iteration limit (one thread).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/analysis/penetration_analysis.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "core/study/study_trial_record.h"

namespace nudge {

/// The variant that runs the study's base planner options unchanged.
inline constexpr const char* kConfiguredVariant = "configured";

/// True for kConfiguredVariant and the names of core/plan/planner_variants.h.
bool IsStudyVariant(const std::string& name);

/// `scene` with every active part's play set to `play` (> 0).
Scene PlayLevelScene(const Scene& scene, double play);

/// The options of a trial (see the header comment); `play_scene` is PlayLevelScene's.
/// Aborts on an unknown variant (check IsStudyVariant first).
PlannerOptions TrialOptions(const PlannerOptions& base, const Scene& play_scene,
                            const std::string& variant, std::uint64_t seed);

/// Throws InputError (core/analysis/motion_limits.h) when the resolution of some trial of the grid
/// (TrialOptions for each play level and variant) is too fine for its scene, naming
/// --resolution (when resolution_on_command_line), the scene's planner.resolution, or,
/// for the default resolution, --plays (the level sets every active part's play) or the
/// robot. Called before any trial runs.
void CheckTrialResolutions(const Scene& scene, const PlannerOptions& base, const std::vector<double>& plays,
                           const std::vector<std::string>& variants, bool resolution_on_command_line);

struct StudyTrialIdentity {
  double play = 0.0;
  std::string variant;
  int run = 0;
};

/// Runs one trial. `checker` must have been built from `play_scene`; `analyser` gives the
/// penetration-depth analyser for that scene (called only when the path is verified; an
/// empty function or a null answer: the PD bracket stays null). `stop`'s interrupt stops the
/// search and the post-processing (the trial's own time limit is options.time_limit_s,
/// within `stop`'s deadline, if any); the record then has status kInterrupted.
StudyTrialRecord RunStudyTrial(const Scene& play_scene, const PlannerOptions& options, const StudyTrialIdentity& id,
                          CollisionChecker& checker,
                          const std::function<PenetrationDepthAnalyser*()>& analyser,
                          const StopSignal& stop);

}  // namespace nudge
