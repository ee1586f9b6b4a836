#include "tools/bench/decoy_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "core/plan/planner.h"
#include "core/scene/scene_loader.h"
#include "core/solve/solve_and_analyse.h"
#include "core/space/stop_condition.h"
#include "core/util/input_error.h"
#include "tools/bench/bundled_scenes.h"
#include "tools/bench/expected_outcome.h"
#include "tools/bench/run_statistics.h"
#include "tools/bench/turn_option.h"

namespace nudge::bench {

int RunDecoyBenchmark(const DecoyBenchOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<std::string> files = o.scenes.empty() ? BundledSceneFiles() : o.scenes;
  std::cout << "## Decoys over seeds 1 .. " << o.seeds << " (`nudge plan` defaults)\n\n"
            << "| scene | decoys | solved | decoy moved (runs) | largest decoy displacement | upright attempts kept | median time (s) |\n"
            << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const std::string& file : files) {
    Scene scene;
    try {
      scene = TurnedScene(LoadScene(file), o.turn);
    } catch (const InputError& e) {
      std::cerr << "nudge-bench decoys: " << e.what() << "\n";
      return 2;
    }
    std::vector<std::string> decoys;
    for (const ExpectedPart& row : ReadExpectedOutcome(fs::path(file).parent_path() / "README.md"))
      if (!row.must_move) decoys.push_back(row.name);
    PlannerOptions options = scene.planner;
    options.resolution = DefaultResolution(scene);
    options.range = DefaultRange(scene);
    const auto checker = collision::MakeChecker(scene, collision::Backend::kBullet);
    const auto analyser = collision::MakePenetrationAnalyser(scene, *checker);
    int solved = 0, moved = 0;
    std::size_t upright = 0;
    double largest = 0.0;
    std::vector<double> times;
    for (int seed = 1; seed <= o.seeds; ++seed) {
      options.seed = static_cast<std::uint64_t>(seed);
      const auto began = std::chrono::steady_clock::now();
      SolveSettings settings;
      settings.depth_pass = DepthPass::kReportedPath;
      settings.analyser = [&analyser]() { return analyser.get(); };
      const PlanReport report = MakePlanReport(
          scene, options, "bullet",
          SolveAndAnalyse(scene, options, *checker, StopCondition(options.time_limit_s, std::nullopt), settings));
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
      if (report.status != PlanStatus::kSolved) continue;
      ++solved;
      if (report.postprocess) upright += report.postprocess->zeroing.upright_zeroed;
      double worst = 0.0;
      for (const PartDisplacement& d : report.parts)
        if (std::find(decoys.begin(), decoys.end(), d.name) != decoys.end()) worst = std::max(worst, d.max_displacement);
      if (worst > 0.0) ++moved;
      largest = std::max(largest, worst);
      if (!o.quiet) std::fprintf(stderr, "  %s seed %d: %.2f s, largest decoy displacement %.4g\n", scene.name.c_str(), seed, times.back(), worst);
    }
    std::string names;
    for (const std::string& d : decoys) names += (names.empty() ? "" : ", ") + d;
    std::cout << "| " << scene.name << " | " << (names.empty() ? "-" : names) << " | " << solved << "/" << o.seeds
              << " | " << (decoys.empty() ? "-" : std::to_string(moved)) << " | "
              << (decoys.empty() ? "-" : FixedText(largest, 4)) << " | " << upright << " | " << FixedText(Median(times), 2)
              << " |\n";
  }
  return 0;
}

void DecoyCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("decoys", "Whether parts that need not move end unmoved, over many seeds");
  command_->add_option("scenes", options_.scenes, "Scene files (default: every bundled scene)");
  command_->add_option("--seeds", options_.seeds, "Seeds 1 .. N per scene")->check(CLI::Range(1, 10000));
  command_->add_flag("--quiet", options_.quiet, "No per-run lines on stderr");
  AddTurnOption(command_, options_.turn);
}

}  // namespace nudge::bench
