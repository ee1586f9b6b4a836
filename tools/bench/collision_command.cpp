#include "tools/bench/collision_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "collision/make_checker.h"
#include "core/util/demand.h"
#include "core/util/input_error.h"
#include "core/analysis/motion_limits.h"
#include "core/scene/scene_loader.h"
#include "tools/bench/pose_sets.h"
#include "tools/bench/run_statistics.h"

namespace nudge::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Variant {
  std::string name;
  collision::Backend backend;
  bool skip;
};

const std::vector<Variant>& Variants() {
  static const std::vector<Variant> v{{"bullet", collision::Backend::kBullet, false},
                                      {"bullet-skip", collision::Backend::kBullet, true},
                                      {"fcl", collision::Backend::kFcl, false}};
  return v;
}

struct RateSeries {
  std::string set;      // uniform | near-passage | motions
  std::string variant;
  std::vector<double> rates;  // per second, one per run
  long positives = 0;         // colliding poses or motions, for a consistency check
  long queries = 0;           // poses actually queried (motions: summed poses_checked)
};

}  // namespace

void CollisionCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("collision", "Race the collision backends (Bullet, FCL) on the same pose sets");
  command_->add_option("scenes", scenes_, "Scene files (.yaml or OMPL.app .cfg)")->required();
  command_->add_option("--active", active_, "Mark a part active: NAME:PLAY (repeatable)");
  command_->add_option("--poses", poses_, "Poses per set")->check(CLI::PositiveNumber);
  command_->add_option("--motions", motions_, "Short motions")->check(CLI::PositiveNumber);
  command_->add_option("--runs", runs_, "Timed runs of every figure")->check(CLI::PositiveNumber);
  command_->add_option("--seed", seed_, "Seed of the pose sets");
  command_->add_option("--range-fraction", range_fraction_, "Motion length, as a fraction of the scene size");
  command_->add_option("--resolution-fraction", resolution_fraction_,
                       "Motion check resolution, as a fraction of the scene size");
  command_->add_option("--json", json_, "Write the results as JSON to this file");
}

bool CollisionCommand::Chosen() const { return command_ && command_->parsed(); }

int CollisionCommand::Run() {
  nlohmann::json report;
  report["benchmark"] = "collision";
  report["seed"] = seed_;
  report["runs"] = runs_;
  report["poses_per_set"] = poses_;
  report["motions"] = motions_;
  report["range_fraction"] = range_fraction_;
  report["resolution_fraction"] = resolution_fraction_;
  report["scenes"] = nlohmann::json::array();

  std::printf("%-16s %-13s %-14s %12s %12s %12s %9s\n", "scene", "set", "backend", "min/s",
              "median/s", "max/s", "vs fcl");
  for (const std::string& file : scenes_) {
    Scene scene;
    try {
      scene = LoadScene(file);
      std::vector<ActiveOverride> overrides;
      for (const auto& a : active_) overrides.push_back(ParseActiveOverride(a));
      ApplyActiveOverrides(scene, overrides);
    } catch (const InputError& e) {
      std::cerr << "nudge-bench: " << e.what() << "\n";
      return 2;
    }
    const double size = SceneSize(scene);
    const double range = range_fraction_ * size;
    const double resolution = resolution_fraction_ * size;
    try {
      char how[96];
      std::snprintf(how, sizeof how, "%g x the scene's size %g", resolution_fraction_, size);
      CheckResolution(scene, ObstacleInterpolation::kTeleport, resolution,
                      {"", std::nullopt, "--resolution-fraction", how});
    } catch (const InputError& e) {
      std::cerr << "nudge-bench: " << e.what() << "\n";
      return 2;
    }

    std::vector<std::unique_ptr<CollisionChecker>> checkers;
    for (const auto& v : Variants()) {
      CheckerOptions options;
      options.skip_free_poses = v.skip;
      checkers.push_back(collision::MakeChecker(scene, v.backend, options));
    }
    const auto uniform = UniformPoses(scene, poses_, seed_);
    const auto near = NearPassagePoses(scene, poses_, seed_ + 1);
    const auto motions = ShortMotions(scene, motions_, range, *checkers.back(), seed_ + 2);

    std::vector<RateSeries> series;
    for (const char* set : {"uniform", "near-passage", "motions"})
      for (const auto& v : Variants()) {
        if (std::string(set) != "motions" && v.name == "bullet-skip") continue;
        series.push_back(RateSeries{set, v.name, {}, 0, 0});
      }
    const auto checker_of = [&](const std::string& name) -> CollisionChecker& {
      std::size_t i = 0;
      while (i < Variants().size() && Variants()[i].name != name) ++i;
      NUDGE_DEMAND(i < Variants().size(), "nudge-bench collision: no checker variant " + name);
      return *checkers[i];
    };
    for (int run = -1; run < runs_; ++run) {  // run -1 warms the caches, untimed
      for (std::size_t s = 0; s < series.size(); ++s) {
        // Alternate the order of the variants from run to run.
        RateSeries& x = series[run % 2 ? s : series.size() - 1 - s];
        CollisionChecker& checker = checker_of(x.variant);
        long positives = 0, queries = 0;
        const auto start = Clock::now();
        double count = 0;
        if (x.set == "motions") {
          for (const auto& [from, to] : motions) {
            const MotionCheck m = checker.CheckMotion(from, to, ObstacleInterpolation::kTeleport, resolution);
            positives += !m.free;
            queries += m.poses_checked;
          }
          count = static_cast<double>(motions.size());
        } else {
          const auto& poses = x.set == "uniform" ? uniform : near;
          for (const auto& c : poses) positives += checker.InCollision(c);
          queries = static_cast<long>(poses.size());
          count = static_cast<double>(poses.size());
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        if (run >= 0) x.rates.push_back(count / seconds);
        x.positives = positives;
        x.queries = queries;
      }
    }

    nlohmann::json js;
    js["name"] = scene.name;
    js["file"] = file;
    js["size"] = size;
    js["range"] = range;
    js["resolution"] = resolution;
    js["robot_triangles"] = scene.robot.mesh.TriangleCount();
    std::size_t part_triangles = 0;
    for (const auto& p : scene.parts) part_triangles += p.mesh.TriangleCount();
    js["part_triangles"] = part_triangles;
    js["parts"] = scene.parts.size();
    js["motions_drawn"] = motions.size();
    js["results"] = nlohmann::json::array();
    for (const RateSeries& x : series) {
      double fcl_median = 0;
      for (const RateSeries& y : series)
        if (y.set == x.set && y.variant == "fcl") fcl_median = Median(y.rates);
      const double lo = *std::min_element(x.rates.begin(), x.rates.end());
      const double hi = *std::max_element(x.rates.begin(), x.rates.end());
      const double mid = Median(x.rates);
      std::printf("%-16.16s %-13s %-14s %12.0f %12.0f %12.0f %9.2f\n", scene.name.c_str(),
                  x.set.c_str(), x.variant.c_str(), lo, mid, hi, fcl_median > 0 ? mid / fcl_median : 0.0);
      js["results"].push_back({{"set", x.set},
                               {"backend", x.variant},
                               {"unit", x.set == "motions" ? "motions/s" : "queries/s"},
                               {"min", lo},
                               {"median", mid},
                               {"max", hi},
                               {"rates", x.rates},
                               {"ratio_vs_fcl_median", fcl_median > 0 ? mid / fcl_median : 0.0},
                               {"in_collision", x.positives},
                               {"poses_queried", x.queries}});
    }
    // The backends must agree on what they counted.
    for (const RateSeries& x : series)
      for (const RateSeries& y : series)
        if (x.set == y.set && x.positives != y.positives)
          std::printf("  note: %s %s: %s counts %ld in collision, %s %ld\n", scene.name.c_str(),
                      x.set.c_str(), x.variant.c_str(), x.positives, y.variant.c_str(), y.positives);
    report["scenes"].push_back(js);
  }
  if (!json_.empty()) {
    std::ofstream out(json_);
    out << report.dump(2) << "\n";
    if (!out) {
      std::cerr << "nudge-bench: cannot write " << json_ << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace nudge::bench
