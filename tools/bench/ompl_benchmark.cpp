// `nudge-bench ompl` (see tools/bench/ompl_benchmark.h).

#include "tools/bench/ompl_benchmark.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "collision/make_checker.h"
#include "core/util/input_error.h"
#include "core/analysis/motion_limits.h"
#include "core/plan/planner.h"
#include "core/util/rng.h"
#include "core/scene/scene_loader.h"
#include "core/space/stop_condition.h"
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
};

Verification VerifyPath(const std::vector<Pose>& poses, CollisionChecker& checker, double resolution) {
  Verification v;
  std::vector<Configuration> path;
  for (const Pose& p : poses) path.push_back(Configuration{p, {}});
  for (const Configuration& c : path)
    if (checker.InCollision(c)) ++v.bad_states;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!checker.CheckMotion(path[i], path[i + 1], ObstacleInterpolation::kTeleport, resolution).free)
      ++v.bad_segments;
    const MotionCheck fine =
        checker.CheckMotion(path[i], path[i + 1], ObstacleInterpolation::kTeleport, resolution / 10.0);
    v.poses_fine += static_cast<std::uint64_t>(fine.steps);
    if (!fine.free) ++v.bad_segments_fine;
  }
  return v;
}

struct Run {
  std::uint64_t seed = 0;
  bool solved = false;
  double time_s = 0;
  double cpu_s = 0;                ///< process CPU time of the run
  std::uint64_t checks = 0;        ///< state validity checks (OMPL) / collision checks (nudge)
  std::uint64_t motion_checks = 0;
  std::size_t path_states = 0;
  Verification verification;
};

struct PlannerRuns {
  std::string name;
  std::vector<Run> runs;

  RunStats Stats() const {
    std::vector<RunTime> t;
    for (const Run& r : runs) t.push_back({r.time_s, r.solved});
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
      t += r.time_s;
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

}  // namespace

int RunOmplBenchmark(const OmplBenchOptions& options) {
  std::vector<std::string> files = options.scenes;
  if (files.empty()) {
    const fs::path dir = options.omplapp_dir.empty() ? fs::path(NUDGE_BENCH_OMPLAPP_DIR) : fs::path(options.omplapp_dir);
    for (const char* name : {"alpha-1.5.cfg", "Twistycool.cfg"}) {
      const fs::path f = dir / name;
      if (fs::exists(f))
        files.push_back(f.string());
      else
        std::printf("skipped %s: %s not found (OMPL.app problems absent; --omplapp-dir sets the folder)\n", name,
                    f.string().c_str());
    }
    if (files.empty()) return 0;
  }

  nlohmann::json report;
  report["benchmark"] = "ompl";
  report["seed"] = options.seed;
  report["runs"] = options.runs;
  report["time_limit_s"] = options.time_limit_s;
  report["scenes"] = nlohmann::json::array();

  struct SceneResult {
    std::string name;
    std::vector<PlannerRuns> planners;
  };
  std::vector<SceneResult> results;

  std::printf("OMPL comparison: %d runs per planner, time limit %.1f s per run, seeds DeriveSeed(%llu, run)\n\n",
              options.runs, options.time_limit_s, static_cast<unsigned long long>(options.seed));
  std::printf("| Problem | R (robot radius) | res | OMPL R^3 fraction (segment) | OMPL SO(3) fraction (segment, "
              "= angle/2) | OMPL range | nudge range |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const std::string& file : files) {
    Scene scene;
    try {
      scene = LoadScene(file);
    } catch (const std::exception& e) {
      std::cerr << "nudge-bench ompl: " << e.what() << "\n";
      return 2;
    }
    if (!scene.ActivePartIndices().empty()) {
      std::cerr << "nudge-bench ompl: " << file << ": the OMPL comparison needs a scene with no active parts\n";
      return 2;
    }
    double resolution = 0.0;
    try {
      PlannerOptions teleport;  // the comparison's motions teleport (there are no active parts)
      teleport.interpolation = ObstacleInterpolation::kTeleport;
      teleport.resolution = options.resolution;
      resolution = CheckedResolution(scene, teleport, options.resolution.has_value());
    } catch (const InputError& e) {
      std::cerr << "nudge-bench ompl: " << e.what() << "\n";
      return 2;
    }
    std::unique_ptr<CollisionChecker> checker = collision::MakeBulletChecker(scene);
    std::unique_ptr<CollisionChecker> verifier = checker->Clone();
    OmplRrtConnect ompl(scene, resolution, options.ompl_range);
    const OmplResolution& om = ompl.Resolution();
    const double our_range = DefaultRange(scene);
    std::printf("| %s | %.4g | %.4g | %.4g (%.4g) | %.4g (%.4g rad, %.4g x R = %.4g) | %.4g | %.4g |\n",
                scene.name.c_str(), scene.robot.BoundingRadius(), resolution, om.position_fraction,
                om.position_segment, om.rotation_fraction, om.rotation_segment, 2 * om.rotation_segment,
                2 * om.rotation_segment * scene.robot.BoundingRadius(), om.range, our_range);
    std::fflush(stdout);

    SceneResult sr;
    sr.name = scene.name;
    sr.planners = {{"OMPL RRTConnect+FCL", {}}, {"nudge default", {}}};
    if (!options.skip_bidirectional) sr.planners.push_back({"nudge bidirectional", {}});
    for (int run = 0; run < options.runs; ++run) {
      const std::uint64_t seed = DeriveSeed(options.seed, static_cast<std::uint64_t>(run));
      {
        const double cpu0 = ProcessCpuSeconds();
        const OmplRunResult o = ompl.Solve(seed, options.time_limit_s);
        Run r;
        r.cpu_s = ProcessCpuSeconds() - cpu0;
        r.seed = seed;
        r.solved = o.solved;
        r.time_s = o.time_s;
        r.checks = o.validity_checks;
        r.motion_checks = o.motion_checks;
        r.path_states = o.path.size();
        if (o.solved) r.verification = VerifyPath(o.path, *verifier, resolution);
        sr.planners[0].runs.push_back(r);
      }
      for (std::size_t p = 1; p < sr.planners.size(); ++p) {
        PlannerOptions po;
        po.bidirectional = p == 2;
        po.seed = seed;
        po.resolution = resolution;
        po.range = our_range;
        po.time_limit_s = options.time_limit_s;
        const StopCondition stop(options.time_limit_s, std::nullopt);
        const double cpu0 = ProcessCpuSeconds();
        const PlanResult res = Plan(scene, po, *checker, stop);
        Run r;
        r.cpu_s = ProcessCpuSeconds() - cpu0;
        r.seed = seed;
        r.solved = res.status == PlanStatus::kSolved;
        r.time_s = res.counters.time_s;
        r.checks = res.counters.collision_checks;
        r.motion_checks = res.counters.motion_checks;
        r.path_states = res.path.size();
        if (r.solved) {
          std::vector<Pose> poses;
          for (const Configuration& c : res.path) poses.push_back(c.robot);
          r.verification = VerifyPath(poses, *verifier, resolution);
        }
        sr.planners[p].runs.push_back(r);
      }
      if (!options.quiet)
        for (const PlannerRuns& p : sr.planners) {
          const Run& r = p.runs.back();
          std::fprintf(stderr, "  %s %s run %d: %s %.3f s (CPU %.3f s), %llu checks, path %zu states, bad segments %d (res) %d (res/10)\n",
                       scene.name.c_str(), p.name.c_str(), run, r.solved ? "solved" : "timeout", r.time_s, r.cpu_s,
                       static_cast<unsigned long long>(r.checks), r.path_states, r.verification.bad_segments,
                       r.verification.bad_segments_fine);
        }
    }

    nlohmann::json js;
    js["scene"] = scene.name;
    js["file"] = file;
    js["resolution"] = resolution;
    js["robot_radius"] = scene.robot.BoundingRadius();
    js["ompl_position_fraction"] = om.position_fraction;
    js["ompl_rotation_fraction"] = om.rotation_fraction;
    js["ompl_position_segment"] = om.position_segment;
    js["ompl_rotation_segment"] = om.rotation_segment;
    js["ompl_range"] = om.range;
    js["nudge_range"] = our_range;
    js["planners"] = nlohmann::json::array();
    for (const PlannerRuns& p : sr.planners) {
      const RunStats s = p.Stats();
      js["planners"].push_back({{"planner", p.name},
                                {"solved", s.solved},
                                {"mean_s", s.mean_s},
                                {"median_s", s.median_s},
                                {"stddev_s", s.stddev_s},
                                {"median_is_lower_bound", s.median_is_lower_bound},
                                {"median_cpu_s", p.MedianCpu()},
                                {"paths_failing_at_res", p.Failing(false)},
                                {"paths_failing_at_res_over_10", p.Failing(true)},
                                {"runs", RunsJson(p)}});
    }
    report["scenes"].push_back(std::move(js));
    results.push_back(std::move(sr));
  }

  std::printf("\nTimes in s over all runs, unsolved runs counted at the time they stopped (\">=\": a lower bound). "
              "Verification: solved paths re-checked with nudge's Bullet checker, every configuration and every "
              "segment at res and at res/10.\n\n");
  std::printf("| Problem | Planner | Success | Mean (s) | Median (s) | Std. Dev. (s) | median CPU (s) | median checks | "
              "us per check | paths failing at res | failing at res/10 |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const SceneResult& sr : results)
    for (const PlannerRuns& p : sr.planners) {
      const RunStats s = p.Stats();
      std::printf("| %s | %s | %zu/%zu | %s | %s | %s | %.3f | %.0f | %.1f | %d/%d | %d/%d |\n", sr.name.c_str(),
                  p.name.c_str(), s.solved, s.runs, FixedText(s.mean_s, 3, s.mean_is_lower_bound).c_str(),
                  FixedText(s.median_s, 3, s.median_is_lower_bound).c_str(), FixedText(s.stddev_s, 3).c_str(),
                  p.MedianCpu(), p.MedianChecks(), p.UsPerCheck(), p.Failing(false), p.Solved(), p.Failing(true), p.Solved());
    }
  std::printf("\n");
  nlohmann::json targets = nlohmann::json::object();
  for (const SceneResult& sr : results)
    for (std::size_t i = 1; i < sr.planners.size(); ++i) {
      const Ratio r = MedianRatio(sr.planners[0].Stats(), sr.planners[i].Stats());
      const bool pass = MeetsAtLeast(r, 1.0);
      std::printf("target %s: median(OMPL) / median(%s) >= 1: %s -> %s\n", sr.name.c_str(),
                  sr.planners[i].name.c_str(), RatioText(r, 2).c_str(), Verdict(r, pass).c_str());
      targets[sr.name + ": ompl_over_" + sr.planners[i].name] = {
          {"value", r.value}, {"kind", ToString(r.kind)}, {"pass", pass}};
    }
  report["targets"] = targets;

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
      "ompl", "nudge's planner vs OMPL RRTConnect + FCL on scenes without active parts (alpha-1.5, Twistycool)");
  command_->add_option("scenes", options_.scenes,
                       "Scene files (.cfg or .yaml, no active parts); default: alpha-1.5 and Twistycool");
  command_->add_option("--omplapp-dir", options_.omplapp_dir, "Folder of the OMPL.app problems");
  command_->add_option("--runs", options_.runs, "Runs per planner and scene")->check(CLI::PositiveNumber);
  command_->add_option("--time-limit", options_.time_limit_s, "Time limit of each run, s")
      ->check(CLI::PositiveNumber);
  command_->add_option("--seed", options_.seed, "Benchmark seed; run i uses DeriveSeed(seed, i)");
  command_->add_option("--resolution", resolution_, "Motion check resolution (scene units); default per scene")
      ->check(CLI::PositiveNumber);
  command_->add_option("--ompl-range", ompl_range_, "RRTConnect's range; default OMPL's")
      ->check(CLI::PositiveNumber);
  command_->add_flag("--no-bidirectional", options_.skip_bidirectional, "Do not run nudge's bidirectional planner");
  command_->add_option("--json", options_.json, "Write the results as JSON to this file");
  command_->add_flag("--quiet", options_.quiet, "No per-run lines on stderr");
  command_->callback([this] {
    if (resolution_ > 0.0) options_.resolution = resolution_;
    if (ompl_range_ > 0.0) options_.ompl_range = ompl_range_;
  });
}

bool OmplCommand::Chosen() const { return command_ && command_->parsed(); }

}  // namespace nudge::bench
