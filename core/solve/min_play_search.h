#pragma once
// The paper's decreasing-play procedure (section IV: "start with a high play, solve, reduce
// the play and solve again"), automated: `nudge min-play`.
//
// Searches, in this order:
//   1. common: every active part's play scaled by one factor s (level = s; s = 1 is the
//      scene's plays). Its answer is the smallest s that succeeded; per part s * play.
//      Only the per-part searches' starting point: with a time limit it ends once it has
//      used MinPlaySettings::common_time_share of it (PlaySearch::budget_spent).
//   2. per part q: q's play lowered (level = q's play, scene units), every other part
//      keeping the scene's play. Every verified path found so far (any level, any search)
//      is a witness: part q needs at most its displacement along it, the others keeping
//      plays no larger than the scene's, so the search starts from the smallest such
//      displacement without planning (an upper bound at once; when the time limit ends
//      the run, a part not searched yet still gets it). Then, in this order:
//      a. the necessity test where a path settles it: a witness along which q never
//         moves is verified again with q fixed (its level 0) at the fine resolution;
//         passing, q is not needed (PartNecessity::from_earlier_path, no trial planned);
//      b. the local optimisation of that witness for q alone (kept when it improved it,
//         PlaySearch::best_from_earlier_path), and a. again on its result;
//      c. the bisection (below); after its first level: when it failed in every trial at
//         play L > 0, that is the necessity verdict (needed, PartNecessity::tested_play =
//         L: a path with q fixed would be one at play L;
//         MinPlaySettings::necessity_from_failed_level); when it succeeded, the necessity
//         test proper (core/solve/part_necessity.h: level 0, the part fixed) runs at once:
//         a path there means not_needed and min_play 0, otherwise level 0 is a failed level;
//      d. without a verdict by the end of the bisection, the necessity test proper.
// Bisection: between lo (the largest level that failed in every trial below hi; 0 before
// any: the RRT may fail above the minimal play, and a success below a failed level refutes
// it) and hi (the smallest level a verified path needs), until hi - lo <=
// max(precision * hi, precision_floor) or the time limit (the next level is the midpoint,
// except right after hi came from the local optimisation: then hi minus just under that
// bracket width, the level just below the local optimum, whose failure closes the bracket
// at once), each level with R trials (core/solve/play_level.h; the level at the scene's plays
// is planned once and its outcome reused, LevelRecord::reused) and seeds
// DeriveSeed(run_seed, stream, trial), stream = (search << 16) + level number. Every
// successful level's path is also optimised locally (core/analysis/local_optimiser.h), which
// can lower hi below the level that was tried: the smallest play the path needs is
// max |offset| (common: max |offset_q| / play_q), and that path is valid at any play at
// least that large. Each search says whether its best answer came from the planner
// ("planner": the level's own path after the usual post-processing), from the local
// optimisation ("local_optimisation") or from the necessity test ("necessity_test").
//
// With a depth analyser, every search also has a proven lower bound: each path starts and
// ends at the robot's start and goal poses, so a part needs at least the exact penetration
// depth there (PlaySearch::proven_lower_bound; the bisection's lo starts there). A part
// with a depth > 0 there is needed by proof (PartNecessity::proven), with no level 0.
//
// A level that failed is not a proof that no path exists there (an RRT cannot prove the
// absence of a path); each level records its trials, time and iterations as the evidence.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/part_displacement.h"
#include "core/solve/part_necessity.h"
#include "core/analysis/penetration_analysis.h"
#include "core/solve/play_level.h"

namespace nudge {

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
