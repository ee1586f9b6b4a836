#include "tools/bench/analysis_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/solve/min_play_search.h"
#include "core/analysis/penetration_analysis.h"
#include "core/plan/planner.h"
#include "core/util/rng.h"
#include "core/scene/scene_loader.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"
#include "tools/bench/bundled_scenes.h"
#include "tools/bench/expected_outcome.h"
#include "tools/bench/run_statistics.h"
#include "tools/bench/turn_option.h"

namespace nudge::bench {
namespace {

namespace fs = std::filesystem;

/// The hand-derived minimal plays of a bundled scene, by part (empty without a README).
std::map<std::string, double> ReadmeMinimalPlays(const fs::path& scene_file) {
  std::map<std::string, double> out;
  for (const ExpectedPart& row : ReadExpectedOutcome(scene_file.parent_path() / "README.md"))
    out[row.name] = row.minimal_play;
  return out;
}

/// Whether `found` is within 5 % of `truth` (absolute 1e-9 for a truth of 0).
bool Within5Percent(double found, double truth) {
  return std::abs(found - truth) <= std::max(0.05 * truth, 1e-9);
}

}  // namespace

int RunAnalysisBenchmark(const AnalysisBenchOptions& o) {
  const std::vector<std::string> files = o.scenes.empty() ? BundledSceneFiles() : o.scenes;
  std::vector<Scene> scenes;
  for (const std::string& f : files) {
    try {
      scenes.push_back(TurnedScene(LoadScene(f), o.turn));
    } catch (const InputError& e) {
      std::cerr << "nudge-bench analysis: " << e.what() << "\n";
      return 2;
    }
  }
  const auto factory = [](const Scene& s) { return collision::MakeChecker(s, collision::Backend::kBullet); };

  std::cout << "## Penetration-depth post-pass (medians over " << o.runs << " runs)\n\n"
            << "| scene | solved | planning (s) | post-pass (s) | configurations | per configuration (us) | share of planning | target <= 10 % |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const Scene& scene = scenes[si];
    PlannerOptions options = scene.planner;
    options.resolution = DefaultResolution(scene);
    options.range = DefaultRange(scene);
    const auto checker = factory(scene);
    const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
    std::vector<double> planning, pass, samples, per_config, share;
    int solved = 0;
    for (int r = 0; r < o.runs; ++r) {
      options.seed = DeriveSeed(o.seed, static_cast<std::uint64_t>(r));
      const StopCondition stop(options.time_limit_s, std::nullopt);
      // Planned, post-processed and analysed as `nudge plan` does.
      SolveSettings solve;
      solve.depth_pass = DepthPass::kVerifiedPath;
      solve.analyser = [&analyser]() { return analyser.get(); };
      const PlanStages outcome = SolveAndAnalyse(scene, options, *checker, stop, solve);
      if (!outcome.penetration) continue;
      ++solved;
      const PathPenetration& p = *outcome.penetration;
      const double plan_s = outcome.search.counters.time_s + outcome.postprocess->time_s;
      planning.push_back(plan_s);
      pass.push_back(p.time_s);
      samples.push_back(static_cast<double>(p.samples));
      per_config.push_back(p.samples > 0 ? 1e6 * p.time_s / p.samples : 0.0);
      share.push_back(plan_s > 0.0 ? p.time_s / plan_s : 0.0);
      if (!o.quiet)
        std::fprintf(stderr, "  %s run %d: planning %.4f s, post-pass %.4f s (%zu configurations)\n",
                     scene.name.c_str(), r, plan_s, p.time_s, p.samples);
    }
    if (solved == 0) {
      std::cout << "| " << scene.name << " | 0/" << o.runs << " | - | - | - | - | - | - |\n";
      continue;
    }
    const double s = Median(share);
    std::cout << "| " << scene.name << " | " << solved << "/" << o.runs << " | " << FixedText(Median(planning), 4)
              << " | " << FixedText(Median(pass), 4) << " | " << FixedText(Median(samples), 0) << " | "
              << FixedText(Median(per_config), 1) << " | " << FixedText(100.0 * s, 1) << " % | "
              << (s <= 0.10 ? "PASS" : "FAIL") << " |\n";
  }

  if (o.min_play_runs <= 0) return 0;
  std::cout << "\n## min-play to " << FixedText(100.0 * o.precision, 0) << " % precision (" << o.trials
            << " trials per level, " << o.min_play_runs << " runs)\n\n"
            << "| scene | median (s) | min (s) | max (s) | common scale (truth) | per part: min play (README truth) / needed | all within 5 % | target |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::vector<std::string> part_rows;
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const Scene& scene = scenes[si];
    const std::map<std::string, double> truth = ReadmeMinimalPlays(files[si]);
    const std::vector<ExpectedPart> expected = ReadExpectedOutcome(fs::path(files[si]).parent_path() / "README.md");
    // The common scale's truth: every part needs its minimal play, so s = max minimal / play.
    // A plain double and a flag rather than std::optional: GCC 12 warned that the
    // optional's value "may be used uninitialized" where it is read behind its check.
    double common_truth = 0.0;
    const std::vector<std::size_t> active = scene.ActivePartIndices();
    bool has_common_truth = !active.empty();
    for (const std::size_t i : active) {
      const auto t = truth.find(scene.parts[i].name);
      if (t == truth.end()) {
        has_common_truth = false;
        break;
      }
      common_truth = std::max(common_truth, t->second / scene.parts[i].play);
    }
    bool all_within = !truth.empty();
    PlannerOptions options = scene.planner;
    options.resolution = DefaultResolution(scene);
    options.range = DefaultRange(scene);
    std::vector<double> times;
    std::string common, parts;
    bool complete = true;
    std::vector<std::string>& rows = part_rows;
    for (int r = 0; r < o.min_play_runs; ++r) {
      options.seed = DeriveSeed(o.seed, static_cast<std::uint64_t>(1000 + r));
      MinPlaySettings settings;
      settings.level.trials = o.trials;
      settings.level.trial_time_s = 0.0;  // the adaptive per-trial budget, as `nudge min-play` has by default
      settings.precision = o.precision;
      settings.precision_floor = *options.resolution / 100.0;  // as `nudge min-play` has
      settings.time_limit_s = o.min_play_time_limit_s;
      // As `nudge min-play` runs: the checkers stop at the run's deadline too.
      const StopSignal run_stop = StopSignal::After(o.min_play_time_limit_s, nullptr, std::chrono::steady_clock::now());
      settings.level.stop = run_stop;
      const CheckerFactory stopped_factory = [run_stop](const Scene& s) {
        CheckerOptions c;
        c.stop = run_stop;
        return collision::MakeChecker(s, collision::Backend::kBullet, c);
      };
      const auto checker = factory(scene);
      const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
      const MinPlayResult m = SearchMinimalPlay(scene, options, stopped_factory, settings, analyser.get());
      times.push_back(m.time_s);
      complete = complete && !m.out_of_time;
      if (r == 0) {
        common = m.common && m.common->min_play ? FixedText(*m.common->min_play, 4) : "none";
        if (has_common_truth) common += " (" + FixedText(common_truth, 4) + ")";
        all_within = all_within && has_common_truth && m.common && m.common->min_play &&
                     Within5Percent(*m.common->min_play, common_truth);
        for (const PlaySearch& s : m.parts) {
          if (!parts.empty()) parts += ", ";
          const auto t = truth.find(s.name);
          parts += s.name + " " + (s.min_play ? FixedText(*s.min_play, 3) : std::string("none"));
          if (t != truth.end()) parts += " (" + FixedText(t->second, 3) + ")";
          parts += std::string(" / ") + (s.necessity ? (s.necessity->needed ? "needed" : "not needed") : "-");
          all_within = all_within && t != truth.end() && s.min_play && Within5Percent(*s.min_play, t->second);
          // The per-part row: found (an upper bound; the bracket's lower end beside it),
          // the truth, the error against it, the verdict against the README's and the time.
          const ExpectedPart* e = FindExpected(expected, s.name);
          std::string error = "-";
          if (s.min_play && e != nullptr)
            error = e->minimal_play > 0.0 ? FixedText(100.0 * (*s.min_play - e->minimal_play) / e->minimal_play, 2) + " %"
                                          : FixedText(*s.min_play, 4) + " (abs.)";
          const std::string verdict = s.necessity ? (s.necessity->needed ? "needed" : "not needed") : "none";
          const std::string truth_verdict = e == nullptr ? "?" : e->must_move ? "needed" : "not needed";
          rows.push_back("| " + scene.name + " | " + s.name + " | " +
                         (s.min_play ? FixedText(*s.min_play, 4) : std::string("none")) + " | " +
                         (s.largest_failed ? FixedText(*s.largest_failed, 4) : std::string("-")) +
                         (s.converged ? "" : " (open)") + " | " +
                         (e != nullptr ? FixedText(e->minimal_play, 4) : std::string("-")) + " | " + error + " | " +
                         verdict + (e == nullptr ? "" : verdict == truth_verdict ? "" : " (WRONG)") + " | " +
                         FixedText(s.time_s, 2) + " | " + FixedText(m.time_s, 2) + " |");
        }
      }
      if (!o.quiet) std::fprintf(stderr, "  min-play %s run %d: %.2f s\n", scene.name.c_str(), r, m.time_s);
    }
    const double med = Median(times);
    const bool has_target = scene.name == "pins-4";
    std::cout << "| " << scene.name << " | " << FixedText(med, 2) << (complete ? "" : " (time limit)") << " | "
              << FixedText(*std::min_element(times.begin(), times.end()), 2) << " | "
              << FixedText(*std::max_element(times.begin(), times.end()), 2) << " | " << common << " | " << parts
              << " | " << (truth.empty() ? "-" : all_within ? "yes" : "NO") << " | " << (has_target ? (med <= 60.0 ? "PASS (<= 60 s)" : "FAIL (> 60 s)") : "-") << " |\n";
  }
  std::cout << "\n## min-play per part (first run; found: the smallest play with a path, an upper bound; "
               "(open): the bracket did not close)\n\n"
            << "| scene | part | found | largest failed | truth | error | needed | part time (s) | run time (s) |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const std::string& row : part_rows) std::cout << row << "\n";
  return 0;
}

void AnalysisCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("analysis",
                                "Time of min-play and of the penetration-depth post-pass on the bundled scenes");
  command_->add_option("scenes", options_.scenes, "Scene files (default: every bundled scene)");
  command_->add_option("--runs", options_.runs, "Post-pass runs per scene")->check(CLI::Range(1, 1000));
  command_->add_option("--min-play-runs", options_.min_play_runs, "min-play runs per scene (0: skip)")
      ->check(CLI::Range(0, 100));
  command_->add_option("--precision", options_.precision, "min-play's relative precision")
      ->check(CLI::Range(1e-4, 1.0));
  command_->add_option("--trials", options_.trials, "min-play's trials per level")->check(CLI::Range(1, 100));
  command_->add_option("--time-limit", options_.min_play_time_limit_s, "Limit of one min-play run (s)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--seed", options_.seed, "Run seed");
  command_->add_flag("--quiet", options_.quiet, "No per-run lines on stderr");
  AddTurnOption(command_, options_.turn);
}

}  // namespace nudge::bench
