#include "tools/bench/study_benchmark.h"

#include "tools/bench/bundled_scenes.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/scene/scene_loader.h"
#include "core/study/study_session.h"

namespace nudge::bench {
namespace {

namespace fs = std::filesystem;

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

StudyBackend Bullet() {
  StudyBackend b;
  b.make_checker = [](const Scene& s) { return collision::MakeBulletChecker(s); };
  b.make_analyser = [](const Scene& s, const CollisionChecker& c) { return collision::MakePenetrationAnalyser(s, c); };
  return b;
}

StudySessionResult RunInto(const Scene& scene, const StudySpec& spec, int jobs, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("nudge_bench_study_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  StudySessionOptions o;
  o.dir = dir;
  o.jobs = jobs;
  StudySessionResult r = RunStudy(scene, spec, o, Bullet());
  fs::remove_all(dir);
  return r;
}

}  // namespace

int RunStudyBenchmark(const StudyBenchOptions& options) {
  const std::string file = options.scene.empty()
                               ? (BundledModelsDir() / "slot-tab" / "scene.yaml")
                                     .string()
                               : options.scene;
  Scene scene;
  try {
    scene = LoadScene(file);
  } catch (const std::exception& e) {
    std::cerr << "nudge-bench study: " << e.what() << "\n";
    return 2;
  }
  StudySpec spec;
  spec.scene_file = file;
  spec.scene_name = scene.name;
  spec.units = UnitsName(scene.units);
  for (const std::size_t i : scene.ActivePartIndices()) spec.parts.push_back({scene.parts[i].name, scene.parts[i].play});
  double play = 1.0;
  for (const StudyPart& p : spec.parts) play = std::max(play, p.play);
  spec.grid.plays = {play, 0.8 * play};
  spec.grid.variants = {"configured"};
  spec.grid.runs = std::max(1, options.trials / 2);
  spec.grid.seed = options.seed;
  spec.planner = scene.planner;
  spec.planner.time_limit_s = 0.0;
  spec.planner.max_iterations = options.max_iterations;
  const std::size_t trials = TrialCount(spec.grid);

  const std::string load_before = LoadAverage();
  std::printf("nudge-bench study: %s, %zu trials of at most %llu iterations, %u hardware threads\n",
              scene.name.c_str(), trials, static_cast<unsigned long long>(options.max_iterations),
              std::thread::hardware_concurrency());
  std::printf("load average before: %s\n", load_before.c_str());

  const StudySessionResult one = RunInto(scene, spec, 1, "jobs1");
  const double overhead = (one.wall_s - one.run.trials_s) / one.wall_s;
  std::printf("overhead, 1 job: wall %.3f s, trials %.3f s (%.2f ms each): overhead %.2f %% (target < 2 %%)\n",
              one.wall_s, one.run.trials_s, 1e3 * one.run.trials_s / static_cast<double>(trials), 100.0 * overhead);
  std::printf("  of which: per-play-level checkers %.3f s, summaries %.3f s, journal+scheduling+setup %.3f s\n",
              one.run.setup_s, one.outputs_s, one.wall_s - one.run.trials_s - one.run.setup_s - one.outputs_s);

  const StudySessionResult two = RunInto(scene, spec, 2, "jobs2");
  const double t1 = static_cast<double>(one.run.finished) / one.run.wall_s;
  const double t2 = static_cast<double>(two.run.finished) / two.run.wall_s;
  const std::string load_after = LoadAverage();
  std::printf("throughput: 1 job %.2f trials/s, 2 jobs %.2f trials/s: %.2fx (target >= 1.8x on 2 free cores)\n", t1,
              t2, t2 / t1);
  std::printf("load average after: %s\n", load_after.c_str());

  if (!options.json.empty()) {
    nlohmann::json j;
    j["benchmark"] = "study";
    j["scene"] = scene.name;
    j["trials"] = trials;
    j["max_iterations"] = options.max_iterations;
    j["overhead"] = {{"wall_s", one.wall_s},
                     {"trials_s", one.run.trials_s},
                     {"setup_s", one.run.setup_s},
                     {"outputs_s", one.outputs_s},
                     {"fraction", overhead}};
    j["jobs"] = {{"jobs1_trials_per_s", t1}, {"jobs2_trials_per_s", t2}, {"speedup", t2 / t1}};
    j["load_average_before"] = load_before;
    j["load_average_after"] = load_after;
    j["hardware_threads"] = std::thread::hardware_concurrency();
    std::ofstream out(options.json);
    out << j.dump(2) << "\n";
  }
  return 0;
}

void StudyBenchCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("study", "Overhead of `nudge study` over its trials, and --jobs 2 throughput");
  command_->add_option("--scene", options_.scene, "Scene file (default: the bundled slot-tab)");
  command_->add_option("--trials", options_.trials, "Trials per measurement")->check(CLI::PositiveNumber);
  command_->add_option("--max-iterations", options_.max_iterations, "Iteration budget of each trial")
      ->check(CLI::PositiveNumber);
  command_->add_option("--seed", options_.seed, "Study seed");
  command_->add_option("--json", options_.json, "Write the numbers as JSON to this file");
}

}  // namespace nudge::bench
