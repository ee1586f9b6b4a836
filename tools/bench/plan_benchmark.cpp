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
#include "core/input_error.h"
#include "core/planner.h"
#include "core/rng.h"
#include "core/scene_loader.h"
#include "core/stop_condition.h"

namespace nudge::bench {
namespace {

namespace fs = std::filesystem;

/// The bundled scenes of the source tree this file was compiled from.
fs::path DefaultModelsDir() {
  return fs::path(__FILE__).parent_path().parent_path().parent_path() / "models";
}

std::vector<std::string> DefaultScenes() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(DefaultModelsDir(), ec))
    if (entry.is_directory() && fs::exists(entry.path() / "scene.yaml"))
      out.push_back((entry.path() / "scene.yaml").string());
  std::sort(out.begin(), out.end());
  return out;
}

struct Variant {
  PlannerOptions options;
};

/// The settings of a variant, or nullopt for an unknown name.
std::optional<Variant> FindVariant(const std::string& name) {
  Variant v{PlannerOptions::NaiveAugmentedRrt()};
  PlannerOptions& o = v.options;
  if (name == "naive") return v;
  o.obstacle_sampler = ObstacleSampler::kUniform;
  if (name == "+uniform") return v;
  o.obstacle_weight = PlannerOptions{}.obstacle_weight;
  if (name == "+weights") return v;
  o.interpolation = ObstacleInterpolation::kTeleport;
  if (name == "+teleport") return v;
  o.extend = ExtendKind::kManhattan;
  if (name == "+manhattan") return v;
  o.extend = ExtendKind::kManhattanWithRobot;
  if (name == "+alg2") return v;
  o.translate_when_blocked = true;
  if (name == "+translate") return v;
  o.goal_connect = true;
  if (name == "+goal-connect") return v;
  o.bidirectional = true;
  if (name == "bidirectional") return v;
  o.threads = 2;
  if (name == "2-threads") return v;
  return std::nullopt;
}

struct RunRecord {
  std::uint64_t seed = 0;
  PlanResult result;
};

struct Stats {
  double success = 0, mean = 0, median = 0, stddev = 0;
};

Stats Summarise(const std::vector<RunRecord>& runs) {
  Stats s;
  if (runs.empty()) return s;
  std::vector<double> t;
  for (const RunRecord& r : runs) {
    t.push_back(r.result.counters.time_s);
    if (r.result.status == PlanStatus::kSolved) s.success += 1;
  }
  const double n = static_cast<double>(t.size());
  s.success /= n;
  for (const double x : t) s.mean += x / n;
  std::sort(t.begin(), t.end());
  s.median = t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
  if (t.size() > 1) {
    double ss = 0;
    for (const double x : t) ss += (x - s.mean) * (x - s.mean);
    s.stddev = std::sqrt(ss / (n - 1));
  }
  return s;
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

nlohmann::json OptionsJson(const PlannerOptions& o, double resolution, double range) {
  nlohmann::json j;
  j["obstacle_sampler"] = ToString(o.obstacle_sampler);
  j["robot_sampler"] = ToString(o.robot_sampler);
  j["obstacle_weight"] = o.obstacle_weight;
  j["interpolation"] = ToString(o.interpolation);
  j["extend"] = ToString(o.extend);
  j["bidirectional"] = o.bidirectional;
  j["threads"] = o.threads;
  j["goal_bias"] = o.goal_bias;
  j["resolution"] = resolution;
  j["range"] = range;
  return j;
}

}  // namespace

std::vector<std::string> PlanBenchVariants() {
  return {"naive",      "+uniform",      "+weights",      "+teleport", "+manhattan",
          "+alg2",      "+translate",    "+goal-connect", "bidirectional", "2-threads"};
}

int RunPlanBenchmark(const PlanBenchOptions& options) {
  const std::vector<std::string> variants =
      options.variants.empty() ? PlanBenchVariants() : options.variants;
  for (const std::string& v : variants)
    if (!FindVariant(v)) {
      std::cerr << "nudge-bench plan: unknown variant '" << v << "' (choices:";
      for (const std::string& c : PlanBenchVariants()) std::cerr << " " << c;
      std::cerr << ")\n";
      return 2;
    }
  const std::vector<std::string> files = options.scenes.empty() ? DefaultScenes() : options.scenes;
  if (files.empty()) {
    std::cerr << "nudge-bench plan: no scenes given and none found in " << DefaultModelsDir() << "\n";
    return 2;
  }
  std::vector<ActiveOverride> overrides;
  std::vector<Scene> scenes;
  try {
    for (const std::string& a : options.active) overrides.push_back(ParseActiveOverride(a));
    for (const std::string& f : files) {
      scenes.push_back(LoadScene(f));
      ApplyActiveOverrides(scenes.back(), overrides);
    }
  } catch (const std::exception& e) {
    std::cerr << "nudge-bench plan: " << e.what() << "\n";
    return 2;
  }

  nlohmann::json report;
  report["benchmark"] = "plan";
  report["seed"] = options.seed;
  report["runs"] = options.runs;
  report["time_limit_s"] = options.time_limit_s;
  report["statistics"] = "time over all runs, unsolved runs at the time they stopped; stddev with n - 1";
  report["scenes"] = nlohmann::json::array();

  std::printf("%-14s %-14s %-9s %8s %9s %11s %14s %9s %12s\n", "Model", "Variant", "Play (mm)",
              "Success", "Mean (s)", "Median (s)", "Std. Dev. (s)", "Iter med", "Checks med");
  std::map<std::string, std::map<std::string, Stats>> medians;  // scene name -> variant -> stats
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const Scene& scene = scenes[si];
    std::unique_ptr<CollisionChecker> checker = collision::MakeBulletChecker(scene);
    const double resolution = options.resolution.value_or(DefaultResolution(scene));
    const double range = options.range.value_or(DefaultRange(scene));
    nlohmann::json jscene;
    jscene["scene"] = scene.name;
    jscene["file"] = files[si];
    jscene["active_parts"] = scene.ActivePartIndices().size();
    jscene["variants"] = nlohmann::json::array();
    for (const std::string& variant : variants) {
      const Variant settings = *FindVariant(variant);
      PlannerOptions o = settings.options;
      o.resolution = resolution;
      o.range = range;
      o.time_limit_s = options.time_limit_s;
      std::vector<RunRecord> runs;
      for (int run = 0; run < options.runs; ++run) {
        o.seed = DeriveSeed(options.seed, static_cast<std::uint64_t>(run));
        const StopCondition stop(options.time_limit_s, std::nullopt);
        RunRecord rec;
        rec.seed = o.seed;
        rec.result = Plan(scene, o, *checker, stop);
        if (!options.quiet)
          std::fprintf(stderr, "  %s %s run %d: %s %.3f s, %llu iterations, %llu nodes\n",
                       scene.name.c_str(), variant.c_str(), run, ToString(rec.result.status).c_str(),
                       rec.result.counters.time_s,
                       static_cast<unsigned long long>(rec.result.counters.iterations),
                       static_cast<unsigned long long>(rec.result.counters.nodes));
        runs.push_back(std::move(rec));
      }
      const Stats s = Summarise(runs);
      medians[scene.name][variant] = s;
      std::vector<double> iters, checks;
      for (const RunRecord& r : runs) {
        iters.push_back(static_cast<double>(r.result.counters.iterations));
        checks.push_back(static_cast<double>(r.result.counters.collision_checks));
      }
      std::sort(iters.begin(), iters.end());
      std::sort(checks.begin(), checks.end());
      std::printf("%-14s %-14s %-9s %7.0f%% %9.3f %11.3f %14.3f %9.0f %12.0f\n", scene.name.c_str(),
                  variant.c_str(), PlayText(scene).c_str(), 100.0 * s.success, s.mean, s.median,
                  s.stddev, iters.empty() ? 0.0 : iters[iters.size() / 2],
                  checks.empty() ? 0.0 : checks[checks.size() / 2]);
      std::fflush(stdout);

      nlohmann::json jv;
      jv["variant"] = variant;
      jv["planner"] = OptionsJson(o, resolution, range);
      jv["planner"]["translate_when_blocked"] = o.translate_when_blocked;
      jv["planner"]["goal_connect"] = o.goal_connect;
      jv["success_rate"] = s.success;
      jv["mean_s"] = s.mean;
      jv["median_s"] = s.median;
      jv["stddev_s"] = s.stddev;
      jv["runs"] = nlohmann::json::array();
      for (const RunRecord& r : runs) {
        const PlanCounters& c = r.result.counters;
        jv["runs"].push_back({{"seed", r.seed},
                              {"status", ToString(r.result.status)},
                              {"time_s", c.time_s},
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

  // The targets, when the scenes and variants were run.
  nlohmann::json targets = nlohmann::json::object();
  auto median = [&](const std::string& scene, const std::string& variant) -> std::optional<double> {
    const auto s = medians.find(scene);
    if (s == medians.end()) return std::nullopt;
    const auto v = s->second.find(variant);
    if (v == s->second.end()) return std::nullopt;
    return v->second.median;
  };
  std::printf("\n");
  for (const std::string& v : {std::string("+alg2"), std::string("+goal-connect"), std::string("bidirectional"),
                               std::string("2-threads")})
    if (const auto naive = median("pins-4", "naive"), full = median("pins-4", v); naive && full) {
      std::printf("pins-4: median naive / median %s = %.1f (target >= 10)\n", v.c_str(), *naive / *full);
      targets["pins4_naive_over_" + v] = *naive / *full;
    }
  for (const std::string& v : {std::string("+alg2"), std::string("+goal-connect"), std::string("bidirectional"),
                               std::string("2-threads")})
    if (const auto t1 = median("pins-1", v), t8 = median("pins-8", v); t1 && t8) {
      std::printf("%s: median t(pins-8) / t(pins-1) = %.2f (target <= 8)\n", v.c_str(), *t8 / *t1);
      targets["pins8_over_pins1_" + v] = *t8 / *t1;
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
                       "Variants to run (repeatable): naive +uniform +weights +teleport +manhattan "
                       "+alg2 +translate +goal-connect bidirectional 2-threads; default: all")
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
  command_->callback([this] {
    if (resolution_ > 0.0) options_.resolution = resolution_;
    if (range_ > 0.0) options_.range = range_;
  });
}

bool PlanCommand::Chosen() const { return command_ && command_->parsed(); }

}  // namespace nudge::bench
