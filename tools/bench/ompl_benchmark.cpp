// `nudge-bench ompl` (see tools/bench/ompl_benchmark.h).

#include "tools/bench/ompl_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <utility>

#include <nlohmann/json.hpp>

#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/analysis/motion_limits.h"
#include "core/plan/planner.h"
#include "core/scene/planner_options_json.h"
#include "core/util/rng.h"
#include "core/scene/scene_loader.h"
#include "core/space/stop_condition.h"
#include "tools/bench/bundled_scenes.h"
#include "tools/bench/cpu_clock_alarm.h"
#include "tools/bench/ompl_rrt_connect.h"
#include "tools/bench/run_statistics.h"

#ifndef NUDGE_BENCH_OMPLAPP_DIR
#define NUDGE_BENCH_OMPLAPP_DIR ""
#endif

namespace nudge::bench {
namespace {

namespace fs = std::filesystem;

/// Result of re-checking a path with nudge's checker.
struct Verification {
  int bad_states = 0;          ///< configurations in contact
  int bad_segments = 0;        ///< segments not free at res
  int bad_segments_fine = 0;   ///< segments not free at res / 10
  std::uint64_t poses_fine = 0;
  int rejected_by_other = 0;   ///< nudge's path configurations OMPL's checker rejects
};

/// `path` re-checked with `checker`, its segments moving the active parts by `interpolation`.
Verification VerifyPath(const std::vector<Configuration>& path, CollisionChecker& checker, double resolution,
                        ObstacleInterpolation interpolation) {
  Verification v;
  for (const Configuration& c : path)
    if (checker.InCollision(c)) ++v.bad_states;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!checker.CheckMotion(path[i], path[i + 1], interpolation, resolution).free) ++v.bad_segments;
    const MotionCheck fine = checker.CheckMotion(path[i], path[i + 1], interpolation, resolution / 10.0);
    v.poses_fine += static_cast<std::uint64_t>(fine.steps);
    if (!fine.free) ++v.bad_segments_fine;
  }
  return v;
}

struct Run {
  std::uint64_t seed = 0;
  bool solved = false;
  double time_s = 0;
  double cpu_s = 0;                ///< CPU time of the run: the process's; with --clock cpu, the planning thread's
  std::uint64_t checks = 0;        ///< state validity checks (OMPL) / collision checks (nudge)
  std::uint64_t motion_checks = 0;
  std::size_t path_states = 0;
  Verification verification;
};

struct PlannerRuns {
  std::string name;
  std::vector<Run> runs;
  bool cpu_clock = false;  ///< the limit and the times are CPU seconds (--clock cpu)

  /// The run's time on the table's clock.
  double Measured(const Run& r) const { return cpu_clock ? r.cpu_s : r.time_s; }
  /// A failure counts as the time limit.
  std::vector<double> Times(double limit) const {
    std::vector<double> t;
    for (const Run& r : runs) t.push_back(r.solved ? Measured(r) : limit);
    return t;
  }
  RunStats Stats(double limit) const {
    std::vector<RunTime> t;
    for (const Run& r : runs) t.push_back({r.solved ? Measured(r) : limit, r.solved});
    return Summarise(t);
  }
  double MedianChecks() const {
    std::vector<double> c;
    for (const Run& r : runs) c.push_back(static_cast<double>(r.checks));
    return Median(c);
  }
  double MedianCpu() const {
    std::vector<double> c;
    for (const Run& r : runs) c.push_back(r.cpu_s);
    return Median(c);
  }
  double UsPerCheck() const {
    double t = 0, c = 0;
    for (const Run& r : runs) {
      t += Measured(r);
      c += static_cast<double>(r.checks);
    }
    return c > 0 ? 1e6 * t / c : 0.0;
  }
  int Failing(bool fine) const {
    int n = 0;
    for (const Run& r : runs)
      if (r.solved && (r.verification.bad_states > 0 ||
                       (fine ? r.verification.bad_segments_fine : r.verification.bad_segments) > 0))
        ++n;
    return n;
  }
  int Solved() const {
    int n = 0;
    for (const Run& r : runs) n += r.solved ? 1 : 0;
    return n;
  }
};

nlohmann::json RunsJson(const PlannerRuns& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const Run& r : p.runs)
    out.push_back({{"seed", r.seed},
                   {"solved", r.solved},
                   {"time_s", r.time_s},
                   {"cpu_s", r.cpu_s},
                   {"checks", r.checks},
                   {"motion_checks", r.motion_checks},
                   {"path_states", r.path_states},
                   {"verify_bad_states", r.verification.bad_states},
                   {"verify_bad_segments", r.verification.bad_segments},
                   {"verify_bad_segments_fine", r.verification.bad_segments_fine}});
  return out;
}

/// "3/5, 1.23 s (0.50-60.0)": solved count, median (">=" when censored), min and max.
std::string TimesCell(const PlannerRuns& p, double limit) {
  const RunStats s = p.Stats(limit);
  const std::vector<double> t = p.Times(limit);
  const double lo = t.empty() ? 0.0 : *std::min_element(t.begin(), t.end());
  const double hi = t.empty() ? 0.0 : *std::max_element(t.begin(), t.end());
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%zu/%zu, %s s (%.2f-%.2f)", s.solved, s.runs,
                FixedText(s.median_s, 2, s.median_is_lower_bound).c_str(), lo, hi);
  return buffer;
}

struct OmplProblem {
  std::string file;
  Scene scene;
  double resolution = 0.0;  ///< the equal table's res, and the verification's in both
  bool active = false;      ///< has active parts: OMPL plans the naive augmented space
};

/// The target ratio median(OMPL) / median(nudge): no slower on the rigid problems, 10x
/// faster on the active-obstacle ones (issue 20), where every nudge run must also succeed.
double TargetRatio(const OmplProblem& problem) { return problem.active ? 10.0 : 1.0; }

struct SceneResult {
  std::string name;
  std::vector<PlannerRuns> planners;
};

enum class Table { kEqual, kDefaults };

/// `base` with the keys of the JSON object `keys` (the planner: block's spelling) applied;
/// empty: `base`. Throws std::exception on bad JSON, an unknown key or a bad value.
PlannerOptions WithKeys(const PlannerOptions& base, const std::string& keys) {
  if (keys.empty()) return base;
  nlohmann::json j = PlannerOptionsJson(base);
  const nlohmann::json given = nlohmann::json::parse(keys);
  if (!given.is_object()) throw std::invalid_argument("'" + keys + "' is not a JSON object");
  for (const auto& [key, value] : given.items()) {
    if (!j.contains(key)) throw std::invalid_argument("unknown key '" + key + "'");
    j[key] = value;
  }
  return PlannerOptionsFromJson(j);
}

/// One table: every problem, `runs` runs of each planner interleaved. Appends to `report`.
void RunTable(Table table, const std::vector<OmplProblem>& problems, const OmplBenchOptions& options,
              const std::vector<std::pair<std::string, PlannerOptions>>& nudges, int runs,
              nlohmann::json& report) {
  const PlannerOptions& nudge = nudges.front().second;
  const bool equal = table == Table::kEqual;
  const char* title = equal ? "equal checking density" : "each planner at its own defaults";
  const std::uint64_t seed_base = equal ? 0 : 100;
  const bool cpu_clock = options.clock == "cpu";
  std::printf("## %s: %d runs per planner, time limit %.1f s %s per run, seeds DeriveSeed(%llu, %llu + run)\n\n",
              title, runs, options.time_limit_s, cpu_clock ? "of CPU" : "(wall clock)",
              static_cast<unsigned long long>(options.seed),
              static_cast<unsigned long long>(seed_base));
  std::printf("| Problem | R (robot radius) | nudge res | OMPL R^3 fraction (segment) | OMPL SO(3) fraction (segment, "
              "= angle/2) | OMPL range | nudge range |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  nlohmann::json js_table;
  js_table["table"] = equal ? "equal" : "defaults";
  js_table["runs"] = runs;
  js_table["scenes"] = nlohmann::json::array();
  std::vector<SceneResult> results;
  for (const OmplProblem& problem : problems) {
    const Scene& scene = problem.scene;
    std::unique_ptr<CollisionChecker> checker = collision::MakeBulletChecker(scene);
    std::unique_ptr<CollisionChecker> verifier = checker->Clone();
    OmplRrtConnect ompl(scene, equal ? std::optional<double>(problem.resolution) : std::nullopt, options.ompl_range);
    const OmplResolution& om = ompl.Resolution();
    PlannerOptions base = nudge;
    base.time_limit_s = options.time_limit_s;
    if (equal) {
      base.resolution = problem.resolution;
      if (!base.range) base.range = DefaultRange(scene);
    }
    const double nudge_res = base.resolution.value_or(DefaultResolution(scene));
    const double nudge_range = base.range.value_or(DefaultRange(scene));
    std::printf("| %s | %.4g | %.4g | %.4g (%.4g) | %.4g (%.4g rad, %.4g x R = %.4g) | %.4g | %.4g |\n",
                scene.name.c_str(), scene.robot.BoundingRadius(), nudge_res, om.position_fraction,
                om.position_segment, om.rotation_fraction, om.rotation_segment, 2 * om.rotation_segment,
                2 * om.rotation_segment * scene.robot.BoundingRadius(), om.range, nudge_range);
    std::fflush(stdout);

    SceneResult sr;
    sr.name = scene.name;
    sr.planners = {{"OMPL RRTConnect+FCL", {}, cpu_clock}};
    for (const auto& [name, o] : nudges) sr.planners.push_back({name, {}, cpu_clock});
    for (int run = 0; run < runs; ++run) {
      const std::uint64_t seed = DeriveSeed(options.seed, seed_base + static_cast<std::uint64_t>(run));
      {
        std::optional<CpuClockAlarm> alarm;
        if (cpu_clock) alarm.emplace(options.time_limit_s);
        const double cpu0 = ProcessCpuSeconds();
        const OmplRunResult o = ompl.Solve(seed, options.time_limit_s, alarm ? &alarm->Flag() : nullptr);
        if (o.invalid_endpoint)
          std::fprintf(stderr, "  %s: OMPL's start or goal (offsets 0) is not valid: counted as a failure\n",
                       scene.name.c_str());
        Run r;
        r.cpu_s = alarm ? alarm->Used() : ProcessCpuSeconds() - cpu0;
        r.seed = seed;
        r.solved = o.solved;
        r.time_s = o.time_s;
        r.checks = o.validity_checks;
        r.motion_checks = o.motion_checks;
        r.path_states = o.path.size();
        if (o.solved) {
          std::vector<Configuration> path;
          for (std::size_t i = 0; i < o.path.size(); ++i) path.push_back(Configuration{o.path[i], o.offsets[i]});
          r.verification = VerifyPath(path, *verifier, problem.resolution, ObstacleInterpolation::kLinear);
        }
        sr.planners[0].runs.push_back(r);
      }
      for (std::size_t p = 1; p < sr.planners.size(); ++p) {
        PlannerOptions po = nudges[p - 1].second;
        po.time_limit_s = base.time_limit_s;
        po.resolution = base.resolution;
        if (equal && !po.range) po.range = base.range;
        po.seed = seed;
        std::optional<CpuClockAlarm> alarm;
        if (cpu_clock) alarm.emplace(options.time_limit_s);
        const StopCondition stop = alarm ? StopCondition(StopSignal(&alarm->Flag(), std::nullopt), std::nullopt)
                                         : StopCondition(options.time_limit_s, std::nullopt);
        const double cpu0 = ProcessCpuSeconds();
        const PlanResult res = Plan(scene, po, *checker, stop);
        Run r;
        r.cpu_s = alarm ? alarm->Used() : ProcessCpuSeconds() - cpu0;
        r.seed = seed;
        r.solved = res.status == PlanStatus::kSolved;
        r.time_s = res.counters.time_s;
        r.checks = res.counters.collision_checks;
        r.motion_checks = res.counters.motion_checks;
        r.path_states = res.path.size();
        if (r.solved) {
          r.verification = VerifyPath(res.path, *verifier, problem.resolution, po.interpolation);
          for (const Configuration& c : res.path)
            if (!ompl.IsValid(c.robot, c.offsets)) ++r.verification.rejected_by_other;
        }
        sr.planners[p].runs.push_back(r);
      }
      if (!options.quiet)
        for (const PlannerRuns& p : sr.planners) {
          const Run& r = p.runs.back();
          std::fprintf(stderr, "  [%s] %s %s run %d: %s %.3f s (CPU %.3f s), %llu checks, path %zu states, bad segments %d (res) %d (res/10), states OMPL rejects %d\n",
                       equal ? "equal" : "defaults", scene.name.c_str(), p.name.c_str(), run,
                       r.solved ? "solved" : "timeout", r.time_s, r.cpu_s, static_cast<unsigned long long>(r.checks),
                       r.path_states, r.verification.bad_segments, r.verification.bad_segments_fine,
                       r.verification.rejected_by_other);
        }
    }

    nlohmann::json js;
    js["scene"] = scene.name;
    js["file"] = problem.file;
    js["resolution"] = nudge_res;
    js["verification_resolution"] = problem.resolution;
    js["robot_radius"] = scene.robot.BoundingRadius();
    js["ompl_position_fraction"] = om.position_fraction;
    js["ompl_rotation_fraction"] = om.rotation_fraction;
    js["ompl_position_segment"] = om.position_segment;
    js["ompl_rotation_segment"] = om.rotation_segment;
    js["ompl_range"] = om.range;
    js["nudge_range"] = nudge_range;
    js["planners"] = nlohmann::json::array();
    for (const PlannerRuns& p : sr.planners) {
      const RunStats s = p.Stats(options.time_limit_s);
      const std::vector<double> t = p.Times(options.time_limit_s);
      js["planners"].push_back({{"planner", p.name},
                                {"solved", s.solved},
                                {"mean_s", s.mean_s},
                                {"median_s", s.median_s},
                                {"min_s", *std::min_element(t.begin(), t.end())},
                                {"max_s", *std::max_element(t.begin(), t.end())},
                                {"stddev_s", s.stddev_s},
                                {"median_is_lower_bound", s.median_is_lower_bound},
                                {"median_cpu_s", p.MedianCpu()},
                                {"paths_failing_at_res", p.Failing(false)},
                                {"paths_failing_at_res_over_10", p.Failing(true)},
                                {"runs", RunsJson(p)}});
    }
    js_table["scenes"].push_back(std::move(js));
    results.push_back(std::move(sr));
  }

  std::printf("\nTimes in s%s: success count, median (min-max) over all runs, a failure counted as the time limit "
              "(\">=\": the median is a failure's).\n\n| Problem |",
              cpu_clock ? " of CPU" : " (wall clock)");
  for (const PlannerRuns& p : results.empty() ? std::vector<PlannerRuns>{} : results.front().planners)
    std::printf(" %s |", p.name.c_str());
  std::printf(" median(OMPL) / median(nudge) | target (>= 1) |\n| --- |");
  for (std::size_t i = 0; i < (results.empty() ? 0 : results.front().planners.size()); ++i) std::printf(" ---: |");
  std::printf(" ---: | --- |\n");
  nlohmann::json targets = nlohmann::json::object();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const SceneResult& sr = results[i];
    const double target = TargetRatio(problems[i]);
    std::printf("| %s |", sr.name.c_str());
    for (const PlannerRuns& p : sr.planners) std::printf(" %s |", TimesCell(p, options.time_limit_s).c_str());
    const Ratio r = MedianRatio(sr.planners[0].Stats(options.time_limit_s), sr.planners[1].Stats(options.time_limit_s));
    const bool all_solved = sr.planners[1].Solved() == static_cast<int>(sr.planners[1].runs.size());
    const bool pass = MeetsAtLeast(r, target) && (!problems[i].active || all_solved);
    // OMPL's median at the limit and nudge's not: the ratio is only a lower bound, so a miss
    // says the limit was too short to show the target, not that nudge is too slow.
    const std::string verdict = !pass && r.kind == RatioKind::kLowerBound && (!problems[i].active || all_solved)
                                    ? "FAIL (undecided: OMPL's median at the time limit)"
                                    : Verdict(r, pass);
    std::printf(" %s | %s%s |\n", RatioText(r, 2).c_str(), verdict.c_str(),
                problems[i].active ? " (>= 10, nudge 100 %)" : "");
    targets[sr.name] = {{"value", r.value}, {"kind", ToString(r.kind)}, {"target", target}, {"pass", pass}};
  }
  std::printf("\nVerification: solved paths re-checked with nudge's Bullet checker, every configuration and every "
              "segment at res and at res/10.\n\n");
  std::printf("| Problem | Planner | median CPU (s) | median checks | us per check | paths failing at res | failing at "
              "res/10 |\n| --- | --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (const SceneResult& sr : results)
    for (const PlannerRuns& p : sr.planners)
      std::printf("| %s | %s | %.3f | %.0f | %.1f | %d/%d | %d/%d |\n", sr.name.c_str(), p.name.c_str(), p.MedianCpu(),
                  p.MedianChecks(), p.UsPerCheck(), p.Failing(false), p.Solved(), p.Failing(true), p.Solved());
  std::printf("\n");
  std::fflush(stdout);
  js_table["targets"] = targets;
  report["tables"].push_back(std::move(js_table));
}

}  // namespace

int RunOmplBenchmark(const OmplBenchOptions& options) {
  if (options.tables != "equal" && options.tables != "defaults" && options.tables != "both") {
    std::cerr << "nudge-bench ompl: --tables: '" << options.tables << "' is not one of equal | defaults | both\n";
    return 2;
  }
  // The nudge rows: "nudge" (PlannerOptions{} with --nudge-options), then each variant.
  std::vector<std::pair<std::string, PlannerOptions>> nudges;
  std::vector<std::string> variants = options.variants;
  if (options.bidirectional) variants.insert(variants.begin(), R"({"bidirectional": true})");
  try {
    nudges.emplace_back("nudge", WithKeys(PlannerOptions{}, options.nudge_options));
    for (const std::string& v : variants) nudges.emplace_back("nudge " + v, WithKeys(nudges.front().second, v));
  } catch (const std::exception& e) {
    std::cerr << "nudge-bench ompl: --nudge-options / --variant: " << e.what() << "\n";
    return 2;
  }
  const PlannerOptions& nudge = nudges.front().second;
  std::vector<std::string> files = options.scenes;
  if (files.empty()) {
    const fs::path dir = options.omplapp_dir.empty() ? fs::path(NUDGE_BENCH_OMPLAPP_DIR) : fs::path(options.omplapp_dir);
    std::vector<std::string> names = options.problems;
    if (names.empty()) names.assign(std::begin(kOmplProblems), std::end(kOmplProblems));
    for (const std::string& name : names) {
      const bool search = std::find(std::begin(kOmplActiveProblems), std::end(kOmplActiveProblems), name) !=
                          std::end(kOmplActiveProblems);
      if (!search && std::find(std::begin(kOmplProblems), std::end(kOmplProblems), name) == std::end(kOmplProblems)) {
        std::cerr << "nudge-bench ompl: --problems: unknown problem '" << name << "' (known:";
        for (const char* k : kOmplProblems) std::cerr << " " << k;
        for (const char* k : kOmplActiveProblems) std::cerr << " " << k;
        std::cerr << ")\n";
        return 2;
      }
      const fs::path f = search ? BundledModelsDir() / name / "scene.yaml" : dir / (name + ".cfg");
      if (fs::exists(f))
        files.push_back(f.string());
      else
        std::printf("skipped %s: %s not found (OMPL.app problems absent; --omplapp-dir sets the folder)\n",
                    name.c_str(), f.string().c_str());
    }
    if (files.empty()) return 0;
  }

  std::vector<OmplProblem> problems;
  for (const std::string& file : files) {
    OmplProblem problem;
    problem.file = file;
    try {
      problem.scene = LoadScene(file);
    } catch (const std::exception& e) {
      std::cerr << "nudge-bench ompl: " << e.what() << "\n";
      return 2;
    }
    problem.active = !problem.scene.ActivePartIndices().empty();
    try {
      PlannerOptions teleport;  // nudge's motions teleport the active parts (its default)
      teleport.interpolation = ObstacleInterpolation::kTeleport;
      teleport.resolution = options.resolution;
      problem.resolution = CheckedResolution(problem.scene, teleport, options.resolution.has_value());
    } catch (const InputError& e) {
      std::cerr << "nudge-bench ompl: " << e.what() << "\n";
      return 2;
    }
    problems.push_back(std::move(problem));
  }

  nlohmann::json report;
  report["benchmark"] = "ompl";
  report["seed"] = options.seed;
  report["time_limit_s"] = options.time_limit_s;
  report["clock"] = options.clock;
  report["nudge_planner"] = PlannerOptionsJson(nudge);
  report["tables"] = nlohmann::json::array();
  std::printf("OMPL comparison, nudge planner options: %s\n\n", PlannerOptionsJson(nudge).dump().c_str());
  if (options.tables != "defaults") RunTable(Table::kEqual, problems, options, nudges, options.runs, report);
  if (options.tables != "equal") RunTable(Table::kDefaults, problems, options, nudges, options.defaults_runs, report);

  if (!options.json.empty()) {
    std::ofstream out(options.json);
    out << report.dump(2) << "\n";
    if (!out) {
      std::cerr << "nudge-bench ompl: cannot write " << options.json << "\n";
      return 2;
    }
  }
  return 0;
}

void OmplCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand(
      "ompl", "nudge's planner vs OMPL RRTConnect + FCL (the OMPL.app problems; with active parts, OMPL on the "
              "naive augmented space SE3 x R^3k)");
  command_->add_option("scenes", options_.scenes, "Scene files (.cfg or .yaml); default: the --problems");
  command_->add_option("--problems", options_.problems,
                       "Problems by name, comma-separated: OMPL.app's (default: alpha-1.5, alpha-1.2, alpha-1.1, "
                       "alpha-1.0, Twistycool, Twistycooler, bugtrap, Home, Apartment, cubicles) or the bundled "
                       "active-obstacle scenes (channel-bends, decoys-16, bugtrap-flap, key-turn, rotate-slot)")
      ->delimiter(',')
      ->allow_extra_args(false);  // one comma-separated value per --option: a scene file after it stays a scene
  command_->add_option("--tables", options_.tables,
                       "equal (same checking density), defaults (each planner's own) or both (default)");
  command_->add_option("--omplapp-dir", options_.omplapp_dir, "Folder of the OMPL.app problems");
  command_->add_option("--runs", options_.runs, "Runs per planner and scene, equal-density table (default 5)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--defaults-runs", options_.defaults_runs,
                       "Runs per planner and scene, own-defaults table (default 3)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--time-limit", options_.time_limit_s, "Time limit of each run, s (default 60)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--clock", options_.clock,
                       "What the time limit and the times count: wall (default) or cpu, the planning thread's "
                       "CPU time, the same work per run on a loaded machine")
      ->check(CLI::IsMember({"wall", "cpu"}));
  command_->add_option("--seed", options_.seed,
                       "Benchmark seed; run i uses DeriveSeed(seed, i) (equal), DeriveSeed(seed, 100 + i) (defaults)");
  command_->add_option("--resolution", resolution_,
                       "Motion check resolution of the equal table (scene units); default per scene")
      ->check(CLI::PositiveNumber);
  command_->add_option("--ompl-range", ompl_range_, "RRTConnect's range; default OMPL's")
      ->check(CLI::PositiveNumber);
  command_->add_flag("--bidirectional", options_.bidirectional,
                     "Also run nudge's bidirectional planner (the variant {\"bidirectional\": true}; on a "
                     "problem without active parts the default already grows two trees, so the row repeats it)");
  command_->add_option("--variant", options_.variants,
                       "More nudge rows: a JSON object of planner keys applied on top of --nudge-options "
                       "(repeatable), e.g. '{\"narrow_sampler\": \"off\"}'");
  command_->add_option("--nudge-options", options_.nudge_options,
                       "nudge's planner options as a JSON object in the planner: block's keys, e.g. "
                       "'{\"bidirectional\": true}' (default: PlannerOptions' defaults)");
  command_->add_option("--json", options_.json, "Write the results as JSON to this file");
  command_->add_flag("--quiet", options_.quiet, "No per-run lines on stderr");
  command_->callback([this] {
    if (resolution_ > 0.0) options_.resolution = resolution_;
    if (ompl_range_ > 0.0) options_.ompl_range = ompl_range_;
  });
}

bool OmplCommand::Chosen() const { return command_ && command_->parsed(); }

}  // namespace nudge::bench
