#pragma once
// One level of the decreasing-play procedure (the paper's section IV, automated by
// core/solve/min_play_search.h; also the necessity test of core/solve/part_necessity.h): the scene
// with given plays for its active parts, planned R times with seeds derived from the run
// seed, each trial post-processed and re-verified at 10x (core/path/path_postprocess.h). A
// level succeeds when at least one trial gives a verified path; trials stop at the first
// success (one path is all a level needs to say "possible"), so a failed level always
// got all R trials.
//
// Plays: one per active part of the original scene, in Scene::ActivePartIndices() order;
// a play of 0 makes the part passive (it may not move at all), which removes its offset
// from the configurations of that level's paths (LevelOutcome::scene says which parts
// are active there).
//
// Seeds: trial r of the level with stream index `stream` plans with
// DeriveSeed(run_seed, stream, r) (and --threads derive from that as Plan() does).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "core/space/stop_condition.h"

namespace nudge {

/// Builds a collision checker for a scene (core cannot name the Bullet backend; the
/// command passes collision::MakeChecker with its --collision choice).
using CheckerFactory = std::function<std::unique_ptr<CollisionChecker>(const Scene&)>;

/// `scene` with the active parts' plays replaced (see the header comment). `plays` must
/// have one entry per active part, each >= 0.
Scene SceneWithPlays(const Scene& scene, const std::vector<double>& plays);

/// The plays of a scene's active parts, in offset order.
std::vector<double> ActivePlays(const Scene& scene);

struct TrialRecord {
  std::uint64_t seed = 0;
  PlanStatus status = PlanStatus::kTimeout;  ///< the plan report's status (ReportStatus)
  double time_s = 0.0;           ///< search plus post-processing
  double search_time_s = 0.0;    ///< the search alone
  std::uint64_t iterations = 0;
};

struct LevelSettings {
  int trials = 3;                ///< R >= 1
  double trial_time_s = 10.0;    ///< search time per trial (<= 0: none)
  /// Search iterations per trial (tests bound trials this way); nullopt: none.
  std::optional<std::uint64_t> trial_iterations;
  /// The run's interrupt and deadline, shared by every trial of every level (a trial stops
  /// at the earlier of its deadline and its own trial_time_s); by default none.
  StopSignal stop;
  /// Called before each trial with its index r (0-based; may be empty): a progress line.
  std::function<void(int)> on_trial;
};

struct LevelOutcome {
  std::vector<double> plays;     ///< the level's plays (offset order of the original scene)
  Scene scene;                   ///< the scene planned (plays applied)
  std::vector<TrialRecord> trials;
  int successes = 0;
  double time_s = 0.0;           ///< all trials
  std::uint64_t iterations = 0;  ///< all trials
  bool interrupted = false;
  /// The run's deadline (LevelSettings::stop's deadline) ended the level before an answer: the
  /// trials it cut are no evidence of failure.
  bool out_of_time = false;
  /// The verified path of the first successful trial (offsets of `scene`'s active parts).
  Path path;
  std::uint64_t path_seed = 0;
  bool Solved() const { return successes > 0; }
};

/// Plans `scene` at `plays` as described in the header comment. options.time_limit_s and
/// options.max_iterations are replaced by the settings' per-trial budget. Throws
/// InputError when the resolution is too fine for the level's scene (core/analysis/motion_limits.h;
/// never once it passed for `scene`: a level's plays are at most the scene's, so its
/// motions are no longer).
LevelOutcome RunPlayLevel(const Scene& scene, const std::vector<double>& plays,
                          const PlannerOptions& options, const CheckerFactory& make_checker,
                          const LevelSettings& settings, std::uint64_t stream);

}  // namespace nudge
