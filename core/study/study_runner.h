#pragma once
// Runs a list of study trials on `jobs` threads. Each thread owns, per play level, its own
// collision checker (a Clone() of one built per play level from PlayLevelScene) and its own
// penetration-depth analyser (made lazily, when its first verified path needs it): nothing
// mutable is shared. Threads take trials in list order from a shared counter; a finished
// trial is handed to `on_finished` (one call at a time, under a lock) unless it was
// interrupted. The interrupt flag stops the running trials at their next check and no
// new trial starts; trials interrupted that way are dropped (rerun on resume).
//
// core/ knows no collision backend: the caller passes the factories
// (collision/make_checker.h, collision/depth_post_pass.h).

#include <functional>
#include <memory>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/analysis/penetration_analysis.h"
#include "core/scene/scene.h"
#include "core/study/study_grid.h"
#include "core/study/study_spec.h"
#include "core/study/study_trial_record.h"

namespace nudge {

struct StudyBackend {
  std::function<std::unique_ptr<CollisionChecker>(const Scene&)> make_checker;
  /// May be empty: no penetration-depth post-pass (the bracket stays null).
  std::function<std::unique_ptr<PenetrationDepthAnalyser>(const Scene&, const CollisionChecker&)> make_analyser;
};

struct StudyRunStats {
  std::size_t finished = 0;     ///< handed to on_finished
  std::size_t interrupted = 0;  ///< dropped
  double trials_s = 0.0;        ///< sum of the finished trials' total_s
  double setup_s = 0.0;         ///< building the per-play-level checkers
  double wall_s = 0.0;          ///< the whole call
};

/// Runs `todo` (keys into spec.grid) on max(1, jobs) threads (see the header comment).
/// An exception from on_finished stops every thread and is rethrown.
StudyRunStats RunStudyTrials(const Scene& scene, const StudySpec& spec, const std::vector<StudyTrialKey>& todo,
                             int jobs, const StudyBackend& backend, const StopSignal& stop,
                             const std::function<void(const StudyTrialRecord&)>& on_finished);

}  // namespace nudge
