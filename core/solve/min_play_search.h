#pragma once
// The paper's decreasing-play procedure (section IV: "start with a high play, solve, reduce
// the play and solve again"), automated: `nudge min-play`.
//
// Contract: first a common search (every active part's play scaled by one factor s), only
// the per-part searches' starting point, with at most MinPlaySettings::common_time_share of
// the time limit; then, per active part, whether the part must move (PartNecessity) and a
// search with that part's play lowered. Every verified path found at any level is a
// witness: a part needs at most its displacement along it, so every part has an upper
// bound as soon as one path is found, also when the time limit ends the run; a witness
// along which a part never moves, verified again with the part fixed, settles that the part
// is not needed before any of its trials is planned. Each search bisects between the
// largest level that failed in every trial and the smallest that succeeded, until the
// bracket is narrower than the precision or the time limit; each search says whether its
// best answer came from the planner, the local optimisation
// (core/analysis/local_optimiser.h) or the necessity test. With a depth analyser every
// search also has a proven lower bound. Seeds: DeriveSeed(run_seed, stream, trial). A level
// that failed is not a proof that no path exists there (an RRT cannot prove the absence of
// a path); each level records its trials, time and iterations as the evidence. The order
// of the searches, the bisection's steps and the streams: docs/algorithms.md, "The min-play
// search".

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/part_displacement.h"
#include "core/solve/part_necessity.h"
#include "core/analysis/penetration_analysis.h"
#include "core/solve/play_level.h"

namespace nudge {

/// Where a running search is (MinPlaySettings::on_progress): what a progress line shows.
struct MinPlayProgress {
  std::string search;           ///< "common" or the part's name
  std::string phase;            ///< "planning", "local optimisation" or "necessity test"
  double level = 0.0;           ///< the level tried (s for the common search, else the part's play)
  int trial = 0;                ///< 1-based, while planning
  int trials = 0;               ///< of the level
  std::optional<double> best;   ///< the search's smallest level with a path so far
  std::optional<double> largest_failed;
  double elapsed_s = 0.0;       ///< since the search began
};

struct MinPlaySettings {
  LevelSettings level;          ///< trials, per-trial budget, interrupt
  /// Per-trial budget when level.trial_time_s <= 0: adaptive, from the successful trials
  /// of the common search's start level: 20 times the slowest one's search time (at least
  /// min_trial_time_s, at most the planner's time limit) and, unless
  /// level.trial_iterations is set, 20 times the most iterations one took (at least
  /// min_trial_iterations, also when they took none). A trial stops at whichever comes
  /// first; the iteration budget, normally reached first, keeps the search each failed
  /// level got, and so the answer, the same on a loaded machine.
  double min_trial_time_s = 0.5;
  std::uint64_t min_trial_iterations = 2000;
  double precision = 0.02;      ///< relative bracket width to stop at
  /// Absolute, scene units (the command passes the resolution); the common search uses it
  /// divided by the largest play.
  double precision_floor = 0.0;
  /// Whole run (<= 0: none), from the search's start; checked before each level. The
  /// command's deadline, level.stop's (from the command's start), also ends the trials
  /// inside a level: a level it cuts ends the search as out of time, not as failed.
  double time_limit_s = 0.0;
  bool local_optimisation = true;
  /// A per-part search's level with play L > 0 that failed in every trial gives the
  /// necessity verdict (needed, PartNecessity::tested_play = L) instead of a level 0 of its
  /// own; false: the necessity test proper always runs when the bisection is over.
  bool necessity_from_failed_level = true;
  bool common = true;
  bool per_part = true;
  /// With a time limit, the common search ends once it has used this share of it (it is
  /// only the per-part searches' starting point); without one it runs to the precision.
  double common_time_share = 0.25;
  /// With a time limit, one local optimisation ends at this share of the time left (at
  /// least 2 % of the limit), with the best path verified by then: the run's first of the
  /// run's time left (its result is a witness for every part, often the best answer there
  /// is), every later one of its search's time left (the common search's share, or a
  /// part's share: the time left over the parts still to search). Without a time limit it
  /// runs to its own rounds' end.
  double local_time_share = 0.5;
  /// Called before each trial and each local optimisation (may be empty; from the thread
  /// that called SearchMinimalPlay).
  std::function<void(const MinPlayProgress&)> on_progress;
};

struct LevelRecord {
  double level = 0.0;           ///< s (common) or the part's play
  std::vector<double> plays;    ///< every active part's play there
  int trials = 0;
  int successes = 0;
  double time_s = 0.0;
  std::uint64_t iterations = 0;
  std::vector<TrialRecord> trial_records;
  /// The outcome of an earlier level with the same plays, not planned again: a per-part
  /// search's start level (the scene's plays) is the common search's start level.
  bool reused = false;
  /// Solved: what the level's path needs (planner), and after local optimisation.
  std::optional<double> achieved_planner;
  std::optional<double> achieved_local;
  /// The start level of a per-part search: the common search's best path after this
  /// search's local optimisation (when that improved it).
  std::optional<double> achieved_local_from_earlier;
  double local_time_s = 0.0;   ///< all local optimisation runs of the level
};

struct PlaySearch {
  std::string name;             ///< "common" or the part's name
  std::optional<std::size_t> slot;  ///< the part's offset index (per-part searches)
  double start_level = 0.0;
  std::vector<LevelRecord> levels;  ///< in the order tried
  std::optional<double> min_play;       ///< smallest level that succeeded (hi)
  std::optional<double> largest_failed; ///< largest level that failed in every trial (lo)
  /// A level no path can be below, proven (set when > 0): the exact penetration depth's
  /// lower bound at the robot's start and goal poses (per part: its own; common: the
  /// largest over the parts divided by their plays). The bisection's lo is never below it.
  std::optional<double> proven_lower_bound;
  std::string best_source;      ///< "planner", "local_optimisation", "necessity_test" or ""
  /// The best path is the local optimisation of an earlier search's path (the common
  /// search's best), not of a path this search's levels planned.
  bool best_from_earlier_path = false;
  double precision = 0.0;       ///< the absolute bracket width it stopped at or aimed for
  bool converged = false;       ///< hi - lo reached the precision
  /// The common search ended at its share of the time limit (MinPlaySettings::common_time_share).
  bool budget_spent = false;
  /// Per-part searches: the local optimisation of earlier searches' paths before the first level.
  double local_time_s = 0.0;
  bool out_of_time = false;
  bool interrupted = false;
  Scene best_scene;             ///< the scene of the best path (plays of its level)
  Path best_path;               ///< verified; empty when nothing succeeded
  std::vector<PartDisplacement> displacements;  ///< of the best path, per active part of best_scene
  std::optional<PartNecessity> necessity;       ///< per-part searches
  double time_s = 0.0;
};

struct MinPlayResult {
  std::optional<PlaySearch> common;
  std::vector<PlaySearch> parts;  ///< per active part, offset order (when per_part)
  std::vector<std::string> part_names;
  std::vector<double> plays;      ///< the scene's
  std::uint64_t run_seed = 0;
  double trial_time_s = 0.0;      ///< the per-trial search time used after the start level
  std::optional<std::uint64_t> trial_iterations;  ///< and the per-trial iterations (nullopt: none)
  bool interrupted = false;
  bool out_of_time = false;
  double time_s = 0.0;
};

/// Runs the searches (see the header comment). `options` must have its resolution set
/// (it stays fixed over all levels). `analyser` (may be null) is built from `scene` and
/// guides the local optimisation.
MinPlayResult SearchMinimalPlay(const Scene& scene, const PlannerOptions& options,
                                const CheckerFactory& make_checker, const MinPlaySettings& settings,
                                PenetrationDepthAnalyser* analyser = nullptr);

/// The sentence every min-play report carries about failures, with the search they got.
std::string FailureDisclaimer(const MinPlayResult& result, const MinPlaySettings& settings);

/// JSON of one search: {name, start_level, min_play, largest_failed, best_source,
/// best_from_earlier_path, proven_lower_bound, precision,
/// converged, out_of_time, interrupted, time_s, levels: [{level, plays, trials, successes,
/// success_rate, time_s, time_per_trial_s, iterations, achieved_planner, achieved_local,
/// achieved_local_from_earlier, local_optimisation_time_s, reused, trial_runs}],
/// displacements: [{name, max_displacement, displacement_at_max, direction_text, moved}]}.
nlohmann::json ToJson(const PlaySearch& search);

}  // namespace nudge
