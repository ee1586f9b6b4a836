#include "core/solve/min_play_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "core/space/config_space.h"
#include "core/analysis/local_optimiser.h"
#include "core/path/path_verifier.h"
#include "core/solve/part_necessity.h"
#include "core/util/demand.h"
#include "core/util/number_format.h"
#include "core/util/json_values.h"

namespace nudge {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool Interrupted(const MinPlaySettings& s) { return s.level.stop.Interrupted(); }

/// A verified path a level found, in the original scene's offset order: `plays` has one
/// entry per active part (a part passive at its level gets its scene play back: its
/// offsets, zero, fit any play) and every configuration every part's offset. A path
/// found at one level is a witness for every larger one: part q needs at most its
/// displacement along it, the others keeping plays no larger than the scene's.
struct Witness {
  std::vector<double> plays;
  Path path;
  std::string source;  ///< "planner", "local_optimisation" or "necessity_test"
  /// Per part: the path is the local optimum of that part's own objective (its
  /// displacement alone), so optimising it for that part again would find no more.
  std::vector<char> local_optimum;
};

double Displacement(const Path& path, std::size_t q) {
  double m = 0.0;
  for (const Configuration& c : path) m = std::max(m, c.offsets[q].norm());
  return m;
}

/// The bracket of one search: hi the smallest level a verified path needs, lo the largest
/// level below it that failed in every trial (or the proven bound).
struct Bracket {
  std::optional<double> known_failed;
  double proven = 0.0;
  double lo = 0.0;
  std::optional<double> hi;
  std::vector<double> failed;
  std::uint64_t level_number = 0;
  bool probe_below = false;  ///< hi came from the local optimisation: probe just below it
};

class Searcher {
 public:
  Searcher(const Scene& scene, const PlannerOptions& options, const CheckerFactory& make_checker,
           const MinPlaySettings& settings, PenetrationDepthAnalyser* analyser, MinPlayResult& result)
      : scene_(scene), options_(options), make_checker_(make_checker), settings_(settings),
        analyser_(analyser), result_(result), began_(Clock::now()), level_settings_(settings.level),
        search_stop_(settings.level.stop.Within(settings.time_limit_s)) {}

  /// The command's deadline or the search's own time limit (from its start) passed.
  bool OutOfTime() const { return search_stop_.DeadlinePassed(); }
  /// Seconds since the search began.
  double Elapsed() const { return Since(began_); }
  /// A checker for a level's scene, or null when the run's stop ended its building.
  std::unique_ptr<CollisionChecker> Checker(const Scene& scene) const {
    try {
      return make_checker_(scene);
    } catch (const StopRequested&) {
      return nullptr;
    }
  }
  LevelSettings& Level() { return level_settings_; }
  bool Stopped() const { return Interrupted(settings_) || OutOfTime(); }

  /// Keeps a verified path of the level with `plays` (offsets of that level's scene).
  void AddWitness(const std::vector<double>& plays, const Path& path, const std::string& source,
                  const std::vector<double>& optimised_for = {}) {
    if (path.empty()) return;
    Witness w;
    w.plays = plays;
    w.local_optimum.assign(plays.size(), 0);
    std::vector<std::size_t> slot_of(plays.size(), plays.size());
    std::size_t k = 0;
    for (std::size_t q = 0; q < plays.size(); ++q) {
      if (plays[q] > 0.0) slot_of[q] = k++;
      else w.plays[q] = result_.plays[q];
    }
    if (path.front().offsets.size() != k) return;
    for (const Configuration& c : path) {
      Configuration full = c;
      full.offsets.assign(plays.size(), Eigen::Vector3d::Zero());
      for (std::size_t q = 0; q < plays.size(); ++q)
        if (slot_of[q] < k) full.offsets[q] = c.offsets[slot_of[q]];
      w.path.push_back(std::move(full));
    }
    w.source = source;
    // Only an objective of one part is that part's own: the common objective also holds
    // every other part to its scaled play, so a part's search optimises a common optimum
    // again (rotate-slot: the common optimum needed 1.055 of the tab, the tab alone 1.007).
    const auto weighted = std::count_if(optimised_for.begin(), optimised_for.end(), [](double v) { return v > 0.0; });
    if (weighted == 1) {
      const double j = PlayObjective(w.path, optimised_for);
      for (std::size_t q = 0; q < plays.size(); ++q)
        w.local_optimum[q] = optimised_for[q] > 0.0 && optimised_for[q] * Displacement(w.path, q) >= j * (1.0 - 1e-9);
    }
    witnesses_.push_back(std::move(w));
  }

  /// The witness that part q needs the least along (nullptr: none); ties keep the first.
  const Witness* BestWitness(std::size_t q) const {
    const Witness* best = nullptr;
    double least = 0.0;
    for (const Witness& w : witnesses_) {
      const double d = Displacement(w.path, q);
      if (best == nullptr || d < least) {
        best = &w;
        least = d;
      }
    }
    return best;
  }

  /// Offers a verified path (in `scene`) that needs `level` to the search: the new hi
  /// when below the old.
  void Offer(PlaySearch& search, Bracket& b, double level, const Scene& scene, Path path, const std::string& source,
             bool from_earlier) {
    if (b.hi && level >= *b.hi) return;
    b.hi = level;
    search.min_play = level;
    search.best_source = source;
    search.best_from_earlier_path = from_earlier;
    search.best_scene = scene;
    search.best_path = std::move(path);
  }

  /// Offers the pool's best witness for part q (a per-part search).
  void OfferPool(PlaySearch& search, Bracket& b, std::size_t q) {
    if (const Witness* w = BestWitness(q))
      Offer(search, b, Displacement(w->path, q), SceneWithPlays(scene_, w->plays), w->path, w->source, true);
  }

  /// lo from the failed levels below hi (an RRT can fail above the minimal play; a success
  /// below a failed level refutes that failure as a bound).
  void UpdateLo(PlaySearch& search, Bracket& b) const {
    b.lo = std::max(b.known_failed.value_or(0.0), b.proven);
    search.largest_failed = b.known_failed;
    for (const double f : b.failed)
      if (!b.hi || f < *b.hi) {
        b.lo = std::max(b.lo, f);
        search.largest_failed = std::max(search.largest_failed.value_or(f), f);
      }
  }

  /// Tells the progress callback where `search` is.
  void Progress(const PlaySearch& search, const std::string& phase, double level, int trial) const {
    if (!settings_.on_progress) return;
    MinPlayProgress p;
    p.search = search.name;
    p.phase = phase;
    p.level = level;
    p.trial = trial;
    p.trials = settings_.level.trials;
    p.best = search.min_play;
    p.largest_failed = search.largest_failed;
    p.elapsed_s = Elapsed();
    settings_.on_progress(p);
  }

  /// The search now running has until `end` (with a time limit; see
  /// MinPlaySettings::local_time_share).
  void SetSearchEnd(Clock::time_point end) { search_end_ = end; }

  /// The time one local optimisation may take (<= 0: no limit of its own): a share of the
  /// run's time left for the run's first, of its search's time left for the others
  /// (MinPlaySettings::local_time_share).
  double OptimisationBudget() const {
    if (!(settings_.time_limit_s > 0.0)) return 0.0;
    double left = settings_.time_limit_s - Elapsed();
    if (optimised_ && search_end_) left = std::min(left, std::chrono::duration<double>(*search_end_ - Clock::now()).count());
    // A little at least: the optimisation of a path is often the best answer there is.
    return std::max(settings_.local_time_share * left, 0.02 * settings_.time_limit_s);
  }

  /// Local optimisation of `path` (verified in `scene`) for `weights` within the
  /// optimisation's budget; the result when it lowered the objective.
  std::optional<LocalOptimiserResult> Optimise(const PlaySearch& search, const Scene& scene, const Path& path,
                                               const std::vector<double>& weights, double& time_s) {
    if (!settings_.local_optimisation || Stopped()) return std::nullopt;
    Progress(search, "local optimisation", PlayObjective(path, weights), 0);
    const std::unique_ptr<CollisionChecker> checker = Checker(scene);
    if (!checker) return std::nullopt;
    const ConfigSpace space = ConfigSpace::FromScene(scene, options_);
    LocalOptimiserOptions lo_options;
    const double budget = OptimisationBudget();
    optimised_ = true;
    lo_options.stop = budget > 0.0 ? search_stop_.Within(budget) : search_stop_;
    LocalOptimiserResult local =
        OptimisePlayLocally(*checker, space, path, *options_.resolution, weights, analyser_, lo_options);
    time_s += local.time_s;
    if (!(local.objective_after < local.objective_before)) return std::nullopt;
    return local;
  }

  /// Plans one level (reusing the scene plays' outcome) and feeds the bracket; false when
  /// the run stopped (interrupt or time) before the level had an answer.
  bool TryLevel(PlaySearch& search, Bracket& b, double level, const std::function<std::vector<double>(double)>& plays_of,
                const std::vector<double>& weights, std::uint64_t search_index) {
    if (OutOfTime()) {
      search.out_of_time = true;
      return false;
    }
    const std::uint64_t stream = (search_index << 16) + b.level_number++;
    const std::vector<double> plays = plays_of(level);
    const bool reuse = scene_plays_outcome_ && plays == result_.plays;
    level_settings_.on_trial = [&](int r) { Progress(search, "planning", level, r + 1); };
    LevelOutcome outcome =
        reuse ? *scene_plays_outcome_ : RunPlayLevel(scene_, plays, options_, make_checker_, level_settings_, stream);
    level_settings_.on_trial = nullptr;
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
    b.probe_below = false;
    if (outcome.Solved()) {
      if (!reuse) AddWitness(plays, outcome.path, "planner");
      const double planner_level = std::min(level, PlayObjective(outcome.path, weights));
      rec.achieved_planner = planner_level;
      const bool better = !b.hi || planner_level < *b.hi;
      Offer(search, b, planner_level, outcome.scene, outcome.path, "planner", false);
      if (std::optional<LocalOptimiserResult> local = Optimise(search, outcome.scene, outcome.path, weights, rec.local_time_s)) {
        rec.achieved_local = local->objective_after;
        AddWitness(plays, local->path, "local_optimisation", weights);
        if (!b.hi || local->objective_after < *b.hi) {
          Offer(search, b, local->objective_after, outcome.scene, std::move(local->path), "local_optimisation", false);
          b.probe_below = true;
        }
      } else if (better) {
        rec.achieved_local = planner_level;
      }
    } else {
      b.failed.push_back(level);
    }
    UpdateLo(search, b);
    search.levels.push_back(std::move(rec));
    return true;
  }

  /// Bisection from the bracket until it is within the precision, the time ends, or
  /// `after_level` (may be empty; called after each level planned) says to stop.
  void Bisect(PlaySearch& search, Bracket& b, const std::function<std::vector<double>(double)>& plays_of,
              const std::vector<double>& weights, std::uint64_t search_index, double floor,
              const std::function<bool()>& after_level = {}, const std::function<bool()>& before_level = {}) {
    while (b.hi && !search.interrupted) {
      search.precision = std::max(settings_.precision * *b.hi, floor);
      if (*b.hi - b.lo <= search.precision) {
        search.converged = true;
        break;
      }
      if (Interrupted(settings_)) {
        search.interrupted = true;
        break;
      }
      // Bisection; after a local optimum, the level just below it (its failure closes
      // the bracket at once, where bisection from lo would spend several failed levels).
      double next = 0.5 * (b.lo + *b.hi);
      if (b.probe_below) next = std::max(next, *b.hi - 0.999 * search.precision);
      if (before_level && before_level()) break;
      if (!TryLevel(search, b, next, plays_of, weights, search_index)) break;
      if (after_level && after_level()) break;
    }
    if (b.hi) search.precision = std::max(settings_.precision * *b.hi, floor);
  }

  /// The common search (see the header comment).
  void RunCommon(PlaySearch& search, const std::vector<double>& weights, double floor,
                 const std::function<void(const PlaySearch&)>& after_start) {
    const auto t0 = Clock::now();
    const auto plays_of = [&](double s) {
      std::vector<double> p = result_.plays;
      for (double& v : p) v *= s;
      return p;
    };
    Bracket b;
    b.proven = search.proven_lower_bound.value_or(0.0);
    b.lo = b.proven;
    search.start_level = 1.0;
    const double share = settings_.time_limit_s > 0.0 ? settings_.common_time_share * settings_.time_limit_s : 0.0;
    SetSearchEnd(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(share)));
    const bool started = TryLevel(search, b, 1.0, plays_of, weights, 1);
    if (after_start) after_start(search);
    // Only a starting point: with a time limit, the common search ends at its share.
    // Its levels' trials fit in what is left of the share; the per-part searches get the
    // adaptive budget back.
    const double full = level_settings_.trial_time_s;
    if (started)
      Bisect(search, b, plays_of, weights, 1, floor, {}, [&] {
        if (!(share > 0.0)) return false;
        const double left = share - Since(t0);
        if (left <= 0.0) {
          search.budget_spent = true;
          return true;
        }
        const double t = std::max(left / std::max(1, settings_.level.trials), settings_.min_trial_time_s);
        level_settings_.trial_time_s = full > 0.0 ? std::min(full, t) : t;
        return false;
      });
    level_settings_.trial_time_s = full;
    if (b.hi) search.displacements = SummariseDisplacements(search.best_scene, search.best_path, *options_.resolution);
    search.time_s = Since(t0);
  }

  /// Whether part q need not move by a witness: a pool path along which it never moves,
  /// verified again with the part fixed (its level 0). Settles the search when so.
  bool NotNeededByWitness(PlaySearch& s, std::size_t q) {
    const Witness* w = BestWitness(q);
    if (w == nullptr || Displacement(w->path, q) > 0.0 || Stopped()) return false;
    std::vector<double> plays = w->plays;
    plays[q] = 0.0;
    const Scene fixed = SceneWithPlays(scene_, plays);
    Path path;
    for (const Configuration& c : w->path) {
      Configuration d = c;
      d.offsets.erase(d.offsets.begin() + static_cast<std::ptrdiff_t>(q));
      path.push_back(std::move(d));
    }
    const std::unique_ptr<CollisionChecker> checker = Checker(fixed);
    if (!checker) return false;
    const ConfigSpace space = ConfigSpace::FromScene(fixed, options_);
    const double fine = *options_.resolution / 10.0;
    if (!VerifyPath(*checker, space, path, fine).valid) return false;
    PartNecessity n;
    n.needed = false;
    n.from_earlier_path = true;
    s.necessity = n;
    SettleNotNeeded(s, fixed, std::move(path));
    return true;
  }

  void SettleNotNeeded(PlaySearch& s, const Scene& fixed, Path path) {
    s.min_play = 0.0;
    s.best_source = "necessity_test";
    s.best_from_earlier_path = s.necessity && s.necessity->from_earlier_path;
    s.best_scene = fixed;
    s.best_path = std::move(path);
    s.largest_failed.reset();
    s.converged = true;
    s.precision = 0.0;
  }

  /// The necessity test proper (level 0, the part fixed), recorded as a level; true when
  /// it ended with a verdict.
  bool TestFixed(PlaySearch& s, std::size_t q) {
    LevelOutcome fixed;
    level_settings_.on_trial = [&](int r) { Progress(s, "necessity test", 0.0, r + 1); };
    s.necessity = TestNecessity(scene_, q, options_, make_checker_, level_settings_,
                                (static_cast<std::uint64_t>(0x100 + q) << 16), &fixed);
    level_settings_.on_trial = nullptr;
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
      s.necessity.reset();
      return false;
    }
    if (!s.necessity->needed) {
      AddWitness(fixed.plays, fixed.path, "necessity_test");
      SettleNotNeeded(s, fixed.scene, std::move(fixed.path));
    }
    return true;
  }

  /// The per-part search of part q (see the header comment).
  /// The pool's bound for a part whose search never ran.
  void OfferPoolOnly(PlaySearch& s, std::size_t q) {
    Bracket b;
    OfferPool(s, b, q);
    if (s.min_play) s.displacements = SummariseDisplacements(s.best_scene, s.best_path, *options_.resolution);
    s.interrupted = s.interrupted || Interrupted(settings_);
  }

  /// Step a. of a per-part search alone (see the header comment), before any search runs;
  /// true when it settled part q as not needed.
  bool SettleByWitness(PlaySearch& s, std::size_t q) {
    const auto t0 = Clock::now();
    s.start_level = result_.plays[q];
    const bool settled = NotNeededByWitness(s, q);
    if (settled) s.displacements = SummariseDisplacements(s.best_scene, s.best_path, *options_.resolution);
    s.time_s = Since(t0);
    return settled;
  }

  void RunPart(PlaySearch& s, std::size_t q, double proven, double floor, std::size_t parts_left) {
    const auto t0 = Clock::now();
    const std::size_t n = result_.plays.size();
    std::vector<double> weights(n, 0.0);
    weights[q] = 1.0;
    const auto plays_of = [&](double p) {
      std::vector<double> v = result_.plays;
      v[q] = p;
      return v;
    };
    const std::uint64_t index = 0x200 + q;
    // The part's share of the time left (its local optimisations take part of it).
    if (settings_.time_limit_s > 0.0) {
      const double left = std::max(0.0, settings_.time_limit_s - Elapsed());
      SetSearchEnd(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                            left / static_cast<double>(std::max<std::size_t>(1, parts_left)))));
    }
    Bracket b;
    b.proven = proven;
    b.lo = proven;
    s.start_level = result_.plays[q];
    // 1. The pool's best path: an upper bound at once, also when no time is left.
    OfferPool(s, b, q);
    UpdateLo(s, b);
    const auto finish = [&] {
      if (s.min_play && s.best_path.size() > 0 && !s.best_scene.parts.empty())
        s.displacements = SummariseDisplacements(s.best_scene, s.best_path, *options_.resolution);
      if (b.hi && !s.converged) s.precision = std::max(settings_.precision * *b.hi, floor);
      s.time_s = Since(t0);
    };
    if (proven > 0.0) {
      PartNecessity needed;
      needed.needed = true;
      needed.proven = true;
      s.necessity = needed;
    }
    if (Stopped()) {
      s.out_of_time = s.out_of_time || OutOfTime();
      s.interrupted = s.interrupted || Interrupted(settings_);
      finish();
      return;
    }
    if (!b.hi) {
      // No path yet at all: the scene's plays first, as a start level.
      if (!TryLevel(s, b, result_.plays[q], plays_of, weights, index)) return finish();
    }
    // 2. The necessity test first, where a path already settles it: the part never moves along it.
    if (!s.necessity && NotNeededByWitness(s, q)) return finish();
    // 3. The pool's best path and the common search's, optimised for this part alone.
    if (b.hi && *b.hi > 0.0) {
      // One start, the pool's best path for the part (the common search's paths are in the
      // pool): optimising each earlier path costs about as much as a level.
      std::vector<std::pair<std::vector<double>, Path>> starts;  // a copy: the pool grows below
      const Witness* best = BestWitness(q);
      if (best != nullptr && best->local_optimum[q]) {
        // Already the local optimum of q's own objective (an earlier optimisation for q
        // alone, or the common search's with q its only active part): the bisection
        // probes just below it.
        b.probe_below = true;
      } else if (best != nullptr) {
        starts.emplace_back(best->plays, best->path);
      }
      for (auto& [plays, path] : starts) {
        const Scene scene = SceneWithPlays(scene_, plays);
        double time_s = 0.0;
        std::optional<LocalOptimiserResult> local = Optimise(s, scene, path, weights, time_s);
        s.local_time_s += time_s;
        // Improved or not, hi is now a local optimum of this part's objective: the
        // bisection probes just below it first (key-turn's tab: bisecting from the middle
        // cost a failed level of 12 s before the probe).
        if (time_s > 0.0) b.probe_below = true;
        if (!local) continue;
        AddWitness(plays, local->path, "local_optimisation", weights);
        if (local->objective_after < *b.hi) {
          Offer(s, b, local->objective_after, scene, std::move(local->path), "local_optimisation", true);
          b.probe_below = true;
        }
      }
      UpdateLo(s, b);
      if (!s.necessity && NotNeededByWitness(s, q)) return finish();
    }
    ShareTheTimeLeft(parts_left);
    // 4. The bisection; the necessity test proper as soon as a level below the start
    // succeeded without a failed level (a part the local optimisation did not settle may
    // still be free to stay: a success at level 0 ends the search).
    Bisect(s, b, plays_of, weights, index, floor, [&] {
      if (s.necessity || Stopped()) return false;
      const LevelRecord& last = s.levels.back();
      if (settings_.necessity_from_failed_level && last.successes == 0 && last.trials == settings_.level.trials &&
          last.level > 0.0) {
        PartNecessity needed;
        needed.needed = true;
        needed.tested_play = last.level;
        needed.trials = last.trials;
        needed.time_s = last.time_s;
        needed.iterations = last.iterations;
        needed.trial_time_s = level_settings_.trial_time_s > 0.0 ? level_settings_.trial_time_s : 0.0;
        needed.trial_iterations = level_settings_.trial_iterations;
        s.necessity = needed;
        return false;
      }
      // Not while the local optimisation's answer waits for its probe just below: that
      // level's failure is a verdict too (above) and closes the bracket, where level 0
      // would cost the whole trial budget for the verdict alone (rotate-slot's tab: two
      // trials of 10 s at level 0 ran the run out of time, the probe below took 5 s).
      if (last.successes > 0 && !b.probe_below && TestFixed(s, q)) {
        if (!s.necessity->needed) {
          b.hi = 0.0;
          return true;
        }
        b.failed.push_back(0.0);
        UpdateLo(s, b);
      }
      return false;
    });
    if (s.converged && s.min_play && *s.min_play == 0.0) return finish();
    // 5. No verdict yet: the necessity test proper.
    if (!s.necessity && !s.interrupted && !Stopped()) {
      if (TestFixed(s, q) && s.necessity->needed) {
        b.failed.push_back(0.0);
        UpdateLo(s, b);
        if (b.hi) s.converged = *b.hi - b.lo <= std::max(settings_.precision * *b.hi, floor);
      }
    } else if (!s.necessity && OutOfTime()) {
      s.out_of_time = true;
    }
    finish();
  }

  /// With a time limit, the per-trial search time of a part's levels: at most the
  /// adaptive budget, and at most the part's share of the time left (each of the
  /// `parts_left` parts still to search gets room for one level of R trials), so that a
  /// part late in the order still gets a level and with it a bracket and a verdict.
  void ShareTheTimeLeft(std::size_t parts_left) {
    if (!(settings_.time_limit_s > 0.0)) return;
    if (!full_trial_time_s_) full_trial_time_s_ = level_settings_.trial_time_s;
    const double left = settings_.time_limit_s - Elapsed();
    const double parts = static_cast<double>(std::max<std::size_t>(1, parts_left));
    const double share = 0.8 * left / (parts * std::max(1, settings_.level.trials));
    // Never below the adaptive budget's own floor (a failed level of shorter trials would
    // be little evidence; with many trials the run then ends at its limit instead).
    const double full = *full_trial_time_s_;
    const double least = full > 0.0 ? std::min(full, settings_.min_trial_time_s) : settings_.min_trial_time_s;
    level_settings_.trial_time_s = full > 0.0 ? std::min(full, std::max(share, least)) : std::max(share, least);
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
  std::vector<Witness> witnesses_;                   ///< every verified path found, in order
  std::optional<double> full_trial_time_s_;          ///< the per-trial time before ShareTheTimeLeft
  std::optional<Clock::time_point> search_end_;      ///< the running search's share ends (time limit)
  bool optimised_ = false;                           ///< a local optimisation has run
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
    // The adaptive per-trial budget is set from the start level's successful trials.
    // The floor in scale units: the resolution relative to the largest play.
    const double largest = *std::max_element(result.plays.begin(), result.plays.end());
    double bound = 0.0;
    for (std::size_t q = 0; q < n; ++q) bound = std::max(bound, proven[q] / result.plays[q]);
    if (bound > 0.0) common.proven_lower_bound = bound;
    searcher.RunCommon(common, weights, settings.precision_floor / largest, adapt);
    result.common = std::move(common);
  } else if (adaptive) {
    searcher.Level().trial_time_s = std::max(settings.min_trial_time_s, std::min(options.time_limit_s, 10.0));
  }
  result.trial_time_s = searcher.Level().trial_time_s;
  result.trial_iterations = searcher.Level().trial_iterations;

  if (settings.per_part && !Interrupted(settings)) {
    // The necessity tests first where a path settles them (no planning: a decoy costs one
    // verification, before the needed parts' bisections take the time), then the searches.
    std::vector<PlaySearch> parts(n);
    std::vector<char> settled(n, 0);
    for (std::size_t q = 0; q < n; ++q) {
      parts[q].name = result.part_names[q];
      parts[q].slot = q;
      if (proven[q] > 0.0) parts[q].proven_lower_bound = proven[q];
      else settled[q] = searcher.SettleByWitness(parts[q], q);
    }
    std::size_t left = static_cast<std::size_t>(std::count(settled.begin(), settled.end(), 0));
    for (std::size_t q = 0; q < n && !Interrupted(settings); ++q) {
      if (settled[q]) continue;
      searcher.RunPart(parts[q], q, proven[q], settings.precision_floor, left--);
    }
    // A part the interrupt kept from its search gets the pool's bound all the same.
    for (std::size_t q = 0; q < n; ++q) {
      if (!settled[q] && parts[q].levels.empty() && !parts[q].min_play) searcher.OfferPoolOnly(parts[q], q);
      result.parts.push_back(std::move(parts[q]));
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
          {"budget_spent", s.budget_spent},
          {"local_optimisation_time_s", s.local_time_s},
          {"out_of_time", s.out_of_time},
          {"interrupted", s.interrupted},
          {"time_s", s.time_s},
          {"levels", levels},
          {"best_path_waypoints", s.best_path.size()},
          {"displacements", displacements}};
}

}  // namespace nudge
