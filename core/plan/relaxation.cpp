#include "core/plan/relaxation.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <memory>
#include <utility>

#include "core/geometry/mesh_erosion.h"
#include "core/plan/rrt_planner.h"
#include "core/util/rng.h"
#include "core/util/stop_signal.h"

namespace nudge {

std::vector<double> RelaxationErosions(double twice_volume_over_area) {
  std::vector<double> out;
  const double d0 = kFirstErosionShare * twice_volume_over_area;
  if (!(d0 > 0.0)) return out;
  for (int level = 0; level < kRelaxationLevels; ++level)
    out.push_back(d0 * static_cast<double>(kRelaxationLevels - level) / kRelaxationLevels);
  return out;
}

namespace {

/// Random shortcuts of a relaxed path (the thinner robot's checker): kShortcutTries pairs
/// i < j drawn, the configurations between them dropped when the motion i -> j is free.
/// The guide is then the corridor the path needs, not the wanderings of the tree.
constexpr int kShortcutTries = 200;

void Shortcut(std::vector<Configuration>& path, CollisionChecker& checker, const ConfigSpace& space, double resolution,
              Rng& rng, PlanCounters& counters) {
  for (int k = 0; k < kShortcutTries && path.size() > 2; ++k) {
    std::size_t i = rng.UniformIndex(path.size());
    std::size_t j = rng.UniformIndex(path.size());
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    const MotionCheck m = checker.CheckMotion(path[i], path[j], space.InterpolationMode(), resolution);
    ++counters.motion_checks;
    counters.collision_checks += static_cast<std::uint64_t>(m.poses_checked);
    if (m.free) path.erase(path.begin() + static_cast<std::ptrdiff_t>(i + 1), path.begin() + static_cast<std::ptrdiff_t>(j));
  }
}

}  // namespace

RelaxedGuide RunRelaxedSearches(const Scene& scene, const ConfigSpace& space, const PlannerOptions& options,
                                const CollisionChecker& checker, const Configuration& start,
                                const Configuration& goal, double range, double resolution, std::uint64_t seed,
                                const SearchTuning& tuning, const RemovalRegion* region, const StopCondition& stop) {
  const auto began = std::chrono::steady_clock::now();
  RelaxedGuide out;
  PlannerOptions level_options = options;
  level_options.max_iterations = std::min<std::uint64_t>(options.max_iterations.value_or(kLevelIterations),
                                                         kLevelIterations);
  const MeshEroder eroder(scene.robot.mesh);
  const std::vector<double> erosions = RelaxationErosions(eroder.TwiceVolumeOverArea());
  Scene thinner = scene;
  for (std::size_t level = 0; level < erosions.size(); ++level) {
    if (stop.Check(0, 0)) break;
    thinner.robot.mesh = eroder.Eroded(erosions[level]);
    std::unique_ptr<CollisionChecker> eroded;
    try {
      eroded = checker.ForScene(thinner);  // polls the checker's stop while it builds
    } catch (const StopRequested&) {
      break;
    }
    if (!eroded) break;
    RrtPlanner planner(space, level_options, *eroded, start, goal, range, resolution, DeriveSeed(seed, level + 1),
                       tuning);
    if (region) planner.SetGoalRegion(region);
    if (out.guide) planner.SetGuide(&*out.guide, kGuideShare);
    const SearchOutcome o = planner.Run(stop);
    out.counters.iterations += o.counters.iterations;
    out.counters.collision_checks += o.counters.collision_checks;
    out.counters.motion_checks += o.counters.motion_checks;
    if (o.status != PlanStatus::kSolved) continue;
    ++out.solved_levels;
    std::vector<Configuration> path = o.path;
    Rng rng(DeriveSeed(seed, level + 1, 1));
    Shortcut(path, *eroded, space, resolution, rng, out.counters);
    // The next robot is thicker by this step: its passage lies about that far from the path.
    const double next = level + 1 < erosions.size() ? erosions[level + 1] : 0.0;
    const double sigma = kGuideSigmaPerStep * (erosions[level] - next);
    out.guide.emplace(space, path, sigma, sigma / std::max(space.RobotRadius(), 1e-300));
  }
  out.counters.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return out;
}

}  // namespace nudge
