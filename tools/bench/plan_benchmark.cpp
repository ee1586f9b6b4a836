#include "tools/bench/plan_benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/analysis/motion_limits.h"
#include "core/plan/planner.h"
#include "core/scene/planner_options_json.h"
#include "core/plan/planner_variants.h"
#include "core/util/rng.h"
#include "core/scene/scene_loader.h"
#include "core/space/stop_condition.h"
#include "tools/bench/bundled_scenes.h"
#include "tools/bench/run_statistics.h"

namespace nudge::bench {
namespace {

struct RunRecord {
  std::uint64_t seed = 0;
  PlanResult result;
  double cpu_s = 0.0;  ///< process CPU time of the run (every thread)
};

RunStats SummariseRuns(const std::vector<RunRecord>& runs) {
  std::vector<RunTime> times;
  for (const RunRecord& r : runs)
    times.push_back({r.result.counters.time_s, r.result.status == PlanStatus::kSolved});
  return Summarise(times);
}

/// One scene's results for one variant.
struct Cell {
  RunStats stats;
  double iterations_median = 0, nodes_median = 0, checks_median = 0;
  double us_per_check = 0;  ///< total search time / total collision checks, microseconds
  double cpu_median = 0;    ///< median CPU time of a run, s
  double cpu_over_wall = 0; ///< total CPU time / total wall-clock time of the runs
};

Cell MakeCell(const std::vector<RunRecord>& runs) {
  Cell c;
  c.stats = SummariseRuns(runs);
  std::vector<double> iters, nodes, checks, cpu;
  double time = 0, total_checks = 0, total_cpu = 0;
  for (const RunRecord& r : runs) {
    cpu.push_back(r.cpu_s);
    total_cpu += r.cpu_s;
    iters.push_back(static_cast<double>(r.result.counters.iterations));
    nodes.push_back(static_cast<double>(r.result.counters.nodes));
    checks.push_back(static_cast<double>(r.result.counters.collision_checks));
    time += r.result.counters.time_s;
    total_checks += static_cast<double>(r.result.counters.collision_checks);
  }
  c.iterations_median = Median(iters);
  c.nodes_median = Median(nodes);
  c.checks_median = Median(checks);
  c.us_per_check = total_checks > 0 ? 1e6 * time / total_checks : 0.0;
  c.cpu_median = Median(cpu);
  c.cpu_over_wall = time > 0 ? total_cpu / time : 0.0;
  return c;
}

std::string PlayText(const Scene& scene) {
  double lo = 0, hi = 0;
  bool any = false;
  for (const Part& p : scene.parts) {
    if (!p.Active()) continue;
    lo = any ? std::min(lo, p.play) : p.play;
    hi = any ? std::max(hi, p.play) : p.play;
    any = true;
  }
  if (!any) return "-";
  std::ostringstream s;
  s << lo;
  if (hi > lo) s << "-" << hi;
  return s.str();
}

/// The variant's settings (the shared spelling), with the resolution and range it ran at.
nlohmann::json OptionsJson(const PlannerOptions& o, double resolution, double range) {
  nlohmann::json j = PlannerOptionsJson(o);
  j["resolution"] = resolution;
  j["range"] = range;
  return j;
}

}  // namespace

std::vector<std::string> PlanBenchVariants() { return PlannerVariantNames(); }

int RunPlanBenchmark(const PlanBenchOptions& options) {
  std::vector<std::string> variants = options.variants;
  std::vector<std::string> files = options.scenes;
  if (!options.scaling.empty()) {
    if (options.scaling != "pins") {
      std::cerr << "nudge-bench plan: unknown --scaling '" << options.scaling << "' (choices: pins)\n";
      return 2;
    }
    if (files.empty())
      for (const int k : {1, 2, 4, 8})
        files.push_back((BundledModelsDir() / ("pins-" + std::to_string(k)) / "scene.yaml").string());
    if (variants.empty()) variants = {"+slide", "bidirectional"};
  }
  if (variants.empty()) variants = PlanBenchVariants();
  for (const std::string& v : variants)
    if (!FindPlannerVariant(v)) {
      std::cerr << "nudge-bench plan: unknown variant '" << v << "' (choices:";
      for (const std::string& c : PlanBenchVariants()) std::cerr << " " << c;
      std::cerr << ")\n";
      return 2;
    }
  if (files.empty()) files = BundledSceneFiles();
  if (files.empty()) {
    std::cerr << "nudge-bench plan: no scenes given and none found in " << BundledModelsDir() << "\n";
    return 2;
  }
  std::vector<ActiveOverride> overrides;
  std::vector<Scene> scenes;
  try {
    for (const std::string& a : options.active) overrides.push_back(ParseActiveOverride(a));
    for (const std::string& f : files) {
      scenes.push_back(LoadScene(f));
      ApplyActiveOverrides(scenes.back(), overrides);
      // Each variant's interpolation at the resolution of the runs (core/analysis/motion_limits.h).
      for (const std::string& v : variants) {
        PlannerOptions o = *FindPlannerVariant(v);
        o.resolution = options.resolution;
        CheckedResolution(scenes.back(), o, options.resolution.has_value());
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "nudge-bench plan: " << e.what() << "\n";
    return 2;
  }

  nlohmann::json report;
  report["benchmark"] = options.scaling.empty() ? "plan" : "plan --scaling " + options.scaling;
  report["seed"] = options.seed;
  report["runs"] = options.runs;
  report["time_limit_s"] = options.time_limit_s;
  report["statistics"] =
      "time over all runs, unsolved runs at the time they stopped; stddev with n - 1; "
      "*_is_lower_bound: censored by the time limit";
  report["scenes"] = nlohmann::json::array();

  std::map<std::string, std::map<std::string, Cell>> cells;  // scene name -> variant -> results
  std::vector<std::string> scene_order;
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const Scene& scene = scenes[si];
    scene_order.push_back(scene.name);
    std::unique_ptr<CollisionChecker> checker = collision::MakeBulletChecker(scene);
    const double resolution = options.resolution.value_or(DefaultResolution(scene));
    const double range = options.range.value_or(DefaultRange(scene));
    nlohmann::json jscene;
    jscene["scene"] = scene.name;
    jscene["file"] = files[si];
    jscene["play"] = PlayText(scene);
    jscene["active_parts"] = scene.ActivePartIndices().size();
    jscene["variants"] = nlohmann::json::array();
    for (const std::string& variant : variants) {
      PlannerOptions o = *FindPlannerVariant(variant);
      o.resolution = resolution;
      o.range = range;
      o.time_limit_s = options.time_limit_s;
      std::vector<RunRecord> runs;
      for (int run = 0; run < options.runs; ++run) {
        o.seed = DeriveSeed(options.seed, static_cast<std::uint64_t>(run));
        const StopCondition stop(options.time_limit_s, std::nullopt);
        RunRecord rec;
        rec.seed = o.seed;
        const double cpu0 = ProcessCpuSeconds();
        rec.result = Plan(scene, o, *checker, stop);
        rec.cpu_s = ProcessCpuSeconds() - cpu0;
        if (!options.quiet)
          std::fprintf(stderr, "  %s %s run %d: %s %.3f s (CPU %.3f s), %llu iterations, %llu nodes, %llu checks\n",
                       scene.name.c_str(), variant.c_str(), run, ToString(rec.result.status).c_str(),
                       rec.result.counters.time_s, rec.cpu_s,
                       static_cast<unsigned long long>(rec.result.counters.iterations),
                       static_cast<unsigned long long>(rec.result.counters.nodes),
                       static_cast<unsigned long long>(rec.result.counters.collision_checks));
        runs.push_back(std::move(rec));
      }
      const Cell cell = MakeCell(runs);
      cells[scene.name][variant] = cell;
      const RunStats& s = cell.stats;

      nlohmann::json jv;
      jv["variant"] = variant;
      jv["planner"] = OptionsJson(o, resolution, range);
      jv["success_rate"] = s.success_rate;
      jv["solved"] = s.solved;
      jv["mean_s"] = s.mean_s;
      jv["median_s"] = s.median_s;
      jv["stddev_s"] = s.stddev_s;
      jv["mean_is_lower_bound"] = s.mean_is_lower_bound;
      jv["median_is_lower_bound"] = s.median_is_lower_bound;
      jv["median_iterations"] = cell.iterations_median;
      jv["median_nodes"] = cell.nodes_median;
      jv["median_collision_checks"] = cell.checks_median;
      jv["us_per_collision_check"] = cell.us_per_check;
      jv["median_cpu_s"] = cell.cpu_median;
      jv["cpu_over_wall"] = cell.cpu_over_wall;
      jv["runs"] = nlohmann::json::array();
      for (const RunRecord& r : runs) {
        const PlanCounters& c = r.result.counters;
        jv["runs"].push_back({{"seed", r.seed},
                              {"status", ToString(r.result.status)},
                              {"time_s", c.time_s},
                              {"cpu_s", r.cpu_s},
                              {"iterations", c.iterations},
                              {"nodes", c.nodes},
                              {"collision_checks", c.collision_checks},
                              {"motion_checks", c.motion_checks},
                              {"winner_seed", r.result.seed},
                              {"winner_thread", r.result.thread},
                              {"path_configurations", r.result.path.size()}});
      }
      jscene["variants"].push_back(std::move(jv));
    }
    report["scenes"].push_back(std::move(jscene));
  }
  std::map<std::string, std::string> plays;
  for (const Scene& scene : scenes) plays[scene.name] = PlayText(scene);

  // Table I layout: a row per scene, a column group per variant.
  std::printf("Table I layout: %d runs per variant, time limit %.1f s per run, seeds DeriveSeed(%llu, run); "
              "times in s over all runs, unsolved runs counted at the limit (\">=\": a lower bound)\n\n",
              options.runs, options.time_limit_s, static_cast<unsigned long long>(options.seed));
  std::printf("| Model | Play (mm) |");
  for (const std::string& v : variants) std::printf(" %s success | mean | median | std. dev. |", v.c_str());
  std::printf("\n| --- | --- |");
  for (std::size_t i = 0; i < variants.size(); ++i) std::printf(" ---: | ---: | ---: | ---: |");
  std::printf("\n");
  for (const std::string& name : scene_order) {
    std::printf("| %s | %s |", name.c_str(), plays[name].c_str());
    for (const std::string& v : variants) {
      const RunStats& s = cells[name][v].stats;
      std::printf(" %zu/%zu | %s | %s | %s |", s.solved, s.runs,
                  FixedText(s.mean_s, 3, s.mean_is_lower_bound).c_str(),
                  FixedText(s.median_s, 3, s.median_is_lower_bound).c_str(), FixedText(s.stddev_s, 3).c_str());
    }
    std::printf("\n");
  }

  nlohmann::json targets = nlohmann::json::object();
  const bool have_naive = std::find(variants.begin(), variants.end(), "naive") != variants.end();
  if (have_naive) {
    std::printf("\nSpeed-up: median(naive) / median(variant), naive run in the same process "
                "(\">= x\": naive's median hit the time limit, so a lower bound; \"<= x\": the variant's did)\n\n");
    std::printf("| Model |");
    for (const std::string& v : variants) std::printf(" %s |", v.c_str());
    std::printf("\n| --- |");
    for (std::size_t i = 0; i < variants.size(); ++i) std::printf(" ---: |");
    std::printf("\n");
    for (const std::string& name : scene_order) {
      std::printf("| %s |", name.c_str());
      for (const std::string& v : variants) {
        const Ratio r = MedianRatio(cells[name]["naive"].stats, cells[name][v].stats);
        std::printf(" %s |", RatioText(r).c_str());
        for (nlohmann::json& js : report["scenes"])
          if (js["scene"] == name)
            for (nlohmann::json& jv : js["variants"])
              if (jv["variant"] == v) jv["speedup_over_naive"] = {{"value", r.value}, {"kind", ToString(r.kind)}};
      }
      std::printf("\n");
    }
  }

  std::printf("\nCounters (medians over the runs; time per check = total search time / total collision checks; "
              "CPU = process CPU time of a run, CPU/wall = total CPU / total wall-clock time: below 1 (or 2 with "
              "2 threads) the machine was busy with other work)\n\n");
  std::printf("| Model | Variant | iterations | nodes | collision checks | us per check | median CPU (s) | CPU/wall |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const std::string& name : scene_order)
    for (const std::string& v : variants) {
      const Cell& c = cells[name][v];
      std::printf("| %s | %s | %.0f | %.0f | %.0f | %.1f | %.3f | %.2f |\n", name.c_str(), v.c_str(),
                  c.iterations_median, c.nodes_median, c.checks_median, c.us_per_check, c.cpu_median,
                  c.cpu_over_wall);
    }

  // The targets, where the scenes and variants ran.
  auto cell = [&](const std::string& scene, const std::string& variant) -> const Cell* {
    const auto s = cells.find(scene);
    if (s == cells.end()) return nullptr;
    const auto v = s->second.find(variant);
    return v == s->second.end() ? nullptr : &v->second;
  };
  std::printf("\n");
  if (const Cell* naive = cell("pins-4", "naive"))
    for (const std::string& v : variants) {
      if (v == "naive") continue;
      const Cell* full = cell("pins-4", v);
      const Ratio r = MedianRatio(naive->stats, full->stats);
      const bool pass = MeetsAtLeast(r, 10.0);
      std::printf("target pins-4 median(naive) / median(%s) >= 10: %s -> %s\n", v.c_str(), RatioText(r).c_str(),
                  Verdict(r, pass).c_str());
      targets["pins4_naive_over_" + v] = {{"value", r.value}, {"kind", ToString(r.kind)}, {"pass", pass}};
    }
  const std::vector<std::string> pins = {"pins-1", "pins-2", "pins-4", "pins-8"};
  for (const std::string& v : variants) {
    const Cell* t1 = cell("pins-1", v);
    const Cell* t8 = cell("pins-8", v);
    if (!t1 || !t8) continue;
    std::printf("scaling %s: median time per k:", v.c_str());
    nlohmann::json per_k = nlohmann::json::object();
    for (const std::string& p : pins)
      if (const Cell* c = cell(p, v)) {
        std::printf(" k=%s %s s (%zu/%zu);", p.substr(5).c_str(),
                    FixedText(c->stats.median_s, 3, c->stats.median_is_lower_bound).c_str(), c->stats.solved,
                    c->stats.runs);
        per_k[p.substr(5)] = c->stats.median_s;
      }
    const Ratio r = MedianRatio(t8->stats, t1->stats);
    const bool pass = MeetsAtMost(r, 8.0);
    std::printf("\ntarget %s t(8) / t(1) <= 8: %s -> %s\n", v.c_str(), RatioText(r, 2).c_str(),
                Verdict(r, pass).c_str());
    targets["pins8_over_pins1_" + v] = {
        {"value", r.value}, {"kind", ToString(r.kind)}, {"pass", pass}, {"median_s_per_k", per_k}};
  }
  report["targets"] = targets;

  if (!options.json.empty()) {
    std::ofstream out(options.json);
    out << report.dump(2) << "\n";
    if (!out) {
      std::cerr << "nudge-bench plan: cannot write " << options.json << "\n";
      return 2;
    }
  }
  return 0;
}

void PlanCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("plan", "The paper's planner ablation (Table I layout) on scenes");
  command_->add_option("scenes", options_.scenes,
                       "Scene files (.yaml or OMPL.app .cfg); default: every bundled scene");
  command_->add_option("--variant", options_.variants,
                       "Variants to run (repeatable): " + PlannerVariantChoices() + "; default: all")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command_->add_option("--active", options_.active, "Mark a part active: NAME:PLAY (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command_->add_option("--runs", options_.runs, "Runs per scene and variant")->check(CLI::PositiveNumber);
  command_->add_option("--time-limit", options_.time_limit_s, "Time limit of each run, s")
      ->check(CLI::PositiveNumber);
  command_->add_option("--seed", options_.seed, "Benchmark seed; run i uses DeriveSeed(seed, i)");
  command_->add_option("--resolution", resolution_, "Motion check resolution (scene units); default per scene")
      ->check(CLI::PositiveNumber);
  command_->add_option("--range", range_, "Extend range (metric units); default per scene")
      ->check(CLI::PositiveNumber);
  command_->add_option("--json", options_.json, "Write the results as JSON to this file");
  command_->add_flag("--quiet", options_.quiet, "No per-run lines on stderr");
  command_->add_option("--scaling", options_.scaling,
                       "pins: the pins-k scaling (models/pins-{1,2,4,8}; variants default +slide "
                       "and bidirectional), median per k and t(8)/t(1) against the target <= 8")
      ->check(CLI::IsMember({"pins"}));
  command_->callback([this] {
    if (resolution_ > 0.0) options_.resolution = resolution_;
    if (range_ > 0.0) options_.range = range_;
  });
}

bool PlanCommand::Chosen() const { return command_ && command_->parsed(); }

}  // namespace nudge::bench
