#include "core/solve/min_play_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "core/space/config_space.h"
#include "core/analysis/local_optimiser.h"
#include "core/util/demand.h"
#include "core/util/number_format.h"
#include "core/util/json_values.h"

namespace nudge {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool Interrupted(const MinPlaySettings& s) { return s.level.stop.Interrupted(); }

class Searcher {
 public:
  Searcher(const Scene& scene, const PlannerOptions& options, const CheckerFactory& make_checker,
           const MinPlaySettings& settings, PenetrationDepthAnalyser* analyser, MinPlayResult& result)
      : scene_(scene), options_(options), make_checker_(make_checker), settings_(settings),
        analyser_(analyser), result_(result), began_(Clock::now()), level_settings_(settings.level),
        search_stop_(settings.level.stop.Within(settings.time_limit_s)) {}

  /// The command's deadline or the search's own time limit (from its start) passed.
  bool OutOfTime() const { return search_stop_.DeadlinePassed(); }
  /// A checker for a level's scene, or null when the run's stop ended its building.
  std::unique_ptr<CollisionChecker> Checker(const Scene& scene) const {
    try {
      return make_checker_(scene);
    } catch (const StopRequested&) {
      return nullptr;
    }
  }
  LevelSettings& Level() { return level_settings_; }

  /// One search (see the header comment). `plays_of` maps a level to every part's play;
  /// `weights` give the objective whose value is the level a path needs.
  void Run(PlaySearch& search, double start, std::optional<double> known_failed,
           const std::function<std::vector<double>(double)>& plays_of,
           const std::vector<double>& weights, std::uint64_t search_index, double floor,
           const std::function<void(const PlaySearch&)>& after_start = {},
           const std::vector<Path>& earlier_paths = {}) {
    const auto t0 = Clock::now();
    search.start_level = start;
    search.largest_failed = known_failed;
    // A proven lower bound (the exact depth at start or goal) closes the bracket from
    // below as a failed level would, but it is a proof.
    const double proven = search.proven_lower_bound.value_or(0.0);
    double lo = std::max(known_failed.value_or(0.0), proven);
    std::optional<double> hi;
    std::vector<double> failed;
    std::uint64_t level_number = 0;
    bool probe_below = false;  // the last level's success came from the local optimisation
    const auto try_level = [&](double level) -> bool {
      if (OutOfTime()) {
        search.out_of_time = true;
        return false;
      }
      const std::uint64_t stream = (search_index << 16) + level_number++;
      const std::vector<double> plays = plays_of(level);
      const bool reuse = scene_plays_outcome_ && plays == result_.plays;
      LevelOutcome outcome =
          reuse ? *scene_plays_outcome_ : RunPlayLevel(scene_, plays, options_, make_checker_, level_settings_, stream);
      if (!reuse && plays == result_.plays && !outcome.interrupted && !outcome.out_of_time)
        scene_plays_outcome_ = outcome;
      LevelRecord rec;
      rec.level = level;
      rec.plays = outcome.plays;
      rec.trials = static_cast<int>(outcome.trials.size());
      rec.successes = outcome.successes;
      rec.iterations = outcome.iterations;
      rec.trial_records = outcome.trials;
      rec.time_s = reuse ? 0.0 : outcome.time_s;
      rec.reused = reuse;
      if ((outcome.interrupted || outcome.out_of_time) && !outcome.Solved()) {
        (outcome.interrupted ? search.interrupted : search.out_of_time) = true;
        search.levels.push_back(std::move(rec));
        return false;
      }
      probe_below = false;
      if (outcome.Solved()) {
        const double planner_level = std::min(level, PlayObjective(outcome.path, weights));
        rec.achieved_planner = planner_level;
        Path best = outcome.path;
        double best_level = planner_level;
        std::string source = "planner";
        std::unique_ptr<CollisionChecker> checker;
        if (settings_.local_optimisation && !Interrupted(settings_) && !OutOfTime())
          checker = Checker(outcome.scene);
        if (checker) {
          const ConfigSpace space = ConfigSpace::FromScene(outcome.scene, options_);
          LocalOptimiserOptions lo_options;
          lo_options.stop = settings_.level.stop.WithoutDeadline();
          const LocalOptimiserResult local = OptimisePlayLocally(
              *checker, space, outcome.path, *options_.resolution, weights, analyser_, lo_options);
          rec.local_time_s = local.time_s;
          rec.achieved_local = local.objective_after;
          if (local.objective_after < best_level) {
            best_level = local.objective_after;
            best = local.path;
            source = "local_optimisation";
          }
        }
        // The start level also optimises the paths earlier searches found (valid at its
        // plays: their offsets are within them), which their own objective had already
        // pushed against the walls; kept only when the optimisation improved them.
        bool from_earlier = false;
        if (level_number == 1 && settings_.local_optimisation && !earlier_paths.empty() && !Interrupted(settings_) &&
            !OutOfTime() && (checker = Checker(outcome.scene))) {
          const ConfigSpace space = ConfigSpace::FromScene(outcome.scene, options_);
          for (const Path& earlier : earlier_paths) {
            const auto inside = [&](const Configuration& c) { return space.Satisfies(c); };
            if (earlier.empty() || earlier.front().offsets.size() != weights.size() ||
                !std::all_of(earlier.begin(), earlier.end(), inside))
              continue;
            LocalOptimiserOptions lo_options;
            lo_options.stop = settings_.level.stop.WithoutDeadline();
            const LocalOptimiserResult local = OptimisePlayLocally(
                *checker, space, earlier, *options_.resolution, weights, analyser_, lo_options);
            rec.local_time_s += local.time_s;
            if (local.objective_after < local.objective_before) {
              rec.achieved_local_from_earlier =
                  std::min(rec.achieved_local_from_earlier.value_or(local.objective_after), local.objective_after);
              if (local.objective_after < best_level) {
                best_level = local.objective_after;
                best = local.path;
                source = "local_optimisation";
                from_earlier = true;
              }
            }
          }
        }
        if (!hi || best_level < *hi) {
          probe_below = source == "local_optimisation";
          hi = best_level;
          search.min_play = best_level;
          search.best_source = source;
          search.best_from_earlier_path = from_earlier;
          search.best_scene = outcome.scene;
          search.best_path = std::move(best);
        }
      } else {
        failed.push_back(level);
      }
      // lo: the largest failed level below the smallest success (an RRT can fail above the
      // minimal play; a success below a failed level refutes that failure as a bound).
      lo = std::max(known_failed.value_or(0.0), proven);
      search.largest_failed = known_failed;
      for (const double f : failed)
        if (!hi || f < *hi) {
          lo = std::max(lo, f);
          search.largest_failed = std::max(search.largest_failed.value_or(f), f);
        }
      search.levels.push_back(std::move(rec));
      return true;
    };

    const bool started = try_level(start);
    if (after_start) after_start(search);
    if (started && hi) {
      while (!search.interrupted) {
        search.precision = std::max(settings_.precision * *hi, floor);
        if (*hi - lo <= search.precision) {
          search.converged = true;
          break;
        }
        // Bisection; after a local optimum, the level just below it (its failure closes
        // the bracket at once, where bisection from lo would spend several failed levels).
        double next = 0.5 * (lo + *hi);
        if (probe_below) next = std::max(next, *hi - 0.999 * search.precision);
        if (!try_level(next)) break;
      }
    }
    if (hi) search.displacements = SummariseDisplacements(search.best_scene, search.best_path, *options_.resolution);
    search.time_s = Since(t0);
  }

  void Finish() {
    result_.time_s = Since(began_);
    const auto flag = [&](const PlaySearch& s) {
      result_.interrupted = result_.interrupted || s.interrupted;
      result_.out_of_time = result_.out_of_time || s.out_of_time;
    };
    if (result_.common) flag(*result_.common);
    for (const PlaySearch& s : result_.parts) flag(s);
    result_.interrupted = result_.interrupted || Interrupted(settings_);
  }

 private:
  const Scene& scene_;
  const PlannerOptions& options_;
  const CheckerFactory& make_checker_;
  const MinPlaySettings& settings_;
  PenetrationDepthAnalyser* analyser_;
  MinPlayResult& result_;
  Clock::time_point began_;
  LevelSettings level_settings_;
  /// The command's stop with its deadline moved to the search's own time limit when that
  /// comes first (MinPlaySettings::time_limit_s, checked before each level).
  StopSignal search_stop_;
  std::optional<LevelOutcome> scene_plays_outcome_;  ///< the level at the scene's plays
};

std::string Number(double v) { return FormatSignificant(v, 3); }

}  // namespace

MinPlayResult SearchMinimalPlay(const Scene& scene, const PlannerOptions& options,
                                const CheckerFactory& make_checker, const MinPlaySettings& settings,
                                PenetrationDepthAnalyser* analyser) {
  NUDGE_DEMAND(options.resolution.has_value(), "SearchMinimalPlay: the options' resolution must be set");
  MinPlayResult result;
  result.run_seed = options.seed;
  result.plays = ActivePlays(scene);
  for (const std::size_t i : scene.ActivePartIndices()) result.part_names.push_back(scene.parts[i].name);
  const std::size_t n = result.plays.size();
  Searcher searcher(scene, options, make_checker, settings, analyser, result);

  // Proven lower bounds: every path starts and ends with the robot at its start and goal
  // poses, so a part needs at least the exact penetration depth there (the bracket's lower
  // end, certified) at its original pose.
  std::vector<double> proven(n, 0.0);
  if (analyser != nullptr && n > 0) {
    const std::vector<std::size_t> active = scene.ActivePartIndices();
    Configuration c;
    c.offsets.assign(n, Eigen::Vector3d::Zero());
    for (std::size_t q = 0; q < n; ++q)
      for (const Pose& pose : {scene.robot.start, scene.robot.goal}) {
        c.robot = pose;
        proven[q] = std::max(proven[q], analyser->Depth(c, active[q], DepthDetail::kBracket).lower);
      }
  }

  // The first level runs with the planner's own time limit; the adaptive budget follows.
  const bool adaptive = !(settings.level.trial_time_s > 0.0);
  if (adaptive) searcher.Level().trial_time_s = options.time_limit_s;
  const auto adapt = [&](const PlaySearch& s) {
    if (!adaptive) return;
    double slowest = 0.0;
    std::uint64_t most = 0;
    for (const LevelRecord& l : s.levels)
      if (l.successes > 0)
        for (const TrialRecord& t : l.trial_records)
          if (t.status == PlanStatus::kSolved) {
            slowest = std::max(slowest, t.search_time_s);
            most = std::max(most, t.iterations);
          }
    double budget = std::max(settings.min_trial_time_s, 20.0 * slowest);
    if (options.time_limit_s > 0.0) budget = std::min(budget, options.time_limit_s);
    searcher.Level().trial_time_s = budget;
    if (!settings.level.trial_iterations)
      searcher.Level().trial_iterations = std::max(settings.min_trial_iterations, 20 * most);
  };

  if (n > 0 && settings.common) {
    PlaySearch common;
    common.name = "common";
    std::vector<double> weights(n);
    for (std::size_t q = 0; q < n; ++q) weights[q] = 1.0 / result.plays[q];
    const auto plays_of = [&](double s) {
      std::vector<double> p = result.plays;
      for (double& v : p) v *= s;
      return p;
    };
    // The adaptive per-trial budget is set from the start level's successful trials.
    // The floor in scale units: the resolution relative to the largest play.
    const double largest = *std::max_element(result.plays.begin(), result.plays.end());
    double bound = 0.0;
    for (std::size_t q = 0; q < n; ++q) bound = std::max(bound, proven[q] / result.plays[q]);
    if (bound > 0.0) common.proven_lower_bound = bound;
    searcher.Run(common, 1.0, std::nullopt, plays_of, weights, 1, settings.precision_floor / largest, adapt);
    result.common = std::move(common);
  } else if (adaptive) {
    searcher.Level().trial_time_s = std::max(settings.min_trial_time_s, std::min(options.time_limit_s, 10.0));
  }
  result.trial_time_s = searcher.Level().trial_time_s;
  result.trial_iterations = searcher.Level().trial_iterations;

  if (settings.per_part) {
    for (std::size_t q = 0; q < n && !Interrupted(settings); ++q) {
      PlaySearch s;
      s.name = result.part_names[q];
      s.slot = q;
      const auto t0 = Clock::now();
      if (searcher.OutOfTime()) {
        s.out_of_time = true;
        result.parts.push_back(std::move(s));
        continue;
      }
      std::vector<double> weights(n, 0.0);
      weights[q] = 1.0;
      const auto plays_of = [&](double p) {
        std::vector<double> v = result.plays;
        v[q] = p;
        return v;
      };
      if (proven[q] > 0.0) s.proven_lower_bound = proven[q];
      // The bisection first, from the start level (its path and the common search's best
      // path, both optimised for this part alone).
      std::vector<Path> earlier;
      if (result.common && !result.common->best_path.empty() &&
          result.common->best_scene.ActivePartIndices().size() == n)
        earlier.push_back(result.common->best_path);
      searcher.Run(s, result.plays[q], std::nullopt, plays_of, weights, 0x200 + q, settings.precision_floor, {},
                   earlier);
      const LevelRecord* failed = nullptr;
      for (const LevelRecord& l : s.levels)
        if (s.largest_failed && l.successes == 0 && !l.reused && l.level == *s.largest_failed) failed = &l;
      if (proven[q] > 0.0) {
        // The robot penetrates the part at start or goal: with the part fixed no path
        // exists at all. A proof; no level 0 is planned.
        PartNecessity needed;
        needed.needed = true;
        needed.proven = true;
        s.necessity = needed;
      } else if (settings.necessity_from_failed_level && failed != nullptr && failed->trials == settings.level.trials &&
          *s.largest_failed > 0.0) {
        // A level that failed in every trial at play L > 0 is the necessity test's evidence
        // at once: a path with the part fixed would be a path at play L (offset 0 there).
        PartNecessity needed;
        needed.needed = true;
        needed.tested_play = failed->level;
        needed.trials = failed->trials;
        needed.successes = 0;
        needed.time_s = failed->time_s;
        needed.iterations = failed->iterations;
        needed.trial_time_s = searcher.Level().trial_time_s > 0.0 ? searcher.Level().trial_time_s : 0.0;
        needed.trial_iterations = searcher.Level().trial_iterations;
        s.necessity = needed;
      } else if (!s.interrupted && !Interrupted(settings) && !searcher.OutOfTime()) {
        // No level failed: the necessity test proper (level 0, the part fixed).
        LevelOutcome fixed;
        s.necessity = TestNecessity(scene, q, options, make_checker, searcher.Level(),
                                    (static_cast<std::uint64_t>(0x100 + q) << 16), &fixed);
        LevelRecord rec;
        rec.level = 0.0;
        rec.plays = fixed.plays;
        rec.trials = static_cast<int>(fixed.trials.size());
        rec.successes = fixed.successes;
        rec.time_s = fixed.time_s;
        rec.iterations = fixed.iterations;
        rec.trial_records = fixed.trials;
        if (fixed.Solved()) rec.achieved_planner = 0.0;
        s.levels.push_back(rec);
        if (!s.necessity->Complete()) {
          (s.necessity->interrupted ? s.interrupted : s.out_of_time) = true;
        } else if (!s.necessity->needed) {
          s.min_play = 0.0;
          s.best_source = "necessity_test";
          s.best_from_earlier_path = false;
          s.best_scene = fixed.scene;
          s.best_path = std::move(fixed.path);
          s.largest_failed.reset();
          s.converged = true;
          s.displacements = SummariseDisplacements(s.best_scene, s.best_path, *options.resolution);
        } else {
          s.largest_failed = std::max(s.largest_failed.value_or(0.0), 0.0);
          if (s.min_play) s.converged = *s.min_play - *s.largest_failed <= s.precision;
        }
      } else if (searcher.OutOfTime()) {
        s.out_of_time = true;
      }
      s.time_s = Since(t0);
      result.parts.push_back(std::move(s));
    }
  }
  searcher.Finish();
  return result;
}

std::string FailureDisclaimer(const MinPlayResult& result, const MinPlaySettings& settings) {
  std::string budget = std::to_string(settings.level.trials) + " trial" + (settings.level.trials == 1 ? "" : "s");
  budget += " of at most " + Number(result.trial_time_s) + " s search";
  if (result.trial_iterations) budget += " and " + std::to_string(*result.trial_iterations) + " iterations";
  budget += " each";
  return "A play level that failed is not a proof that no path exists there: an RRT cannot prove "
         "the absence of a path. Each failed level got " + budget +
         " (per level: trials, time and iterations are listed under levels).";
}

nlohmann::json ToJson(const PlaySearch& s) {
  nlohmann::json levels = nlohmann::json::array();
  for (const LevelRecord& l : s.levels) {
    nlohmann::json trials = nlohmann::json::array();
    for (const TrialRecord& t : l.trial_records)
      trials.push_back({{"seed", t.seed},
                        {"status", ToString(t.status)},
                        {"time_s", t.time_s},
                        {"search_time_s", t.search_time_s},
                        {"iterations", t.iterations}});
    levels.push_back({{"level", l.level},
                      {"plays", l.plays},
                      {"trials", l.trials},
                      {"successes", l.successes},
                      {"success_rate", l.trials > 0 ? static_cast<double>(l.successes) / l.trials : 0.0},
                      {"time_s", l.time_s},
                      {"time_per_trial_s", l.trials > 0 ? l.time_s / l.trials : 0.0},
                      {"iterations", l.iterations},
                      {"achieved_planner", OrNull(l.achieved_planner)},
                      {"achieved_local", OrNull(l.achieved_local)},
                      {"achieved_local_from_earlier", OrNull(l.achieved_local_from_earlier)},
                      {"local_optimisation_time_s", l.local_time_s},
                      {"reused", l.reused},
                      {"trial_runs", trials}});
  }
  nlohmann::json displacements = nlohmann::json::array();
  for (const PartDisplacement& d : s.displacements)
    displacements.push_back({{"name", d.name},
                             {"max_displacement", d.max_displacement},
                             {"displacement_at_max", Vector3Json(d.displacement_at_max)},
                             {"direction_text", DescribeDirection(d.displacement_at_max)},
                             {"moved", d.moved}});
  return {{"name", s.name},
          {"start_level", s.start_level},
          {"min_play", OrNull(s.min_play)},
          {"largest_failed", OrNull(s.largest_failed)},
          {"best_source", s.best_source.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.best_source)},
          {"best_from_earlier_path", s.best_from_earlier_path},
          {"proven_lower_bound", OrNull(s.proven_lower_bound)},
          {"precision", s.precision},
          {"converged", s.converged},
          {"out_of_time", s.out_of_time},
          {"interrupted", s.interrupted},
          {"time_s", s.time_s},
          {"levels", levels},
          {"best_path_waypoints", s.best_path.size()},
          {"displacements", displacements}};
}

}  // namespace nudge
