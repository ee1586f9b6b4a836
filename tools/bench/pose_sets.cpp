#include "tools/bench/pose_sets.h"

#include <algorithm>
#include <random>

namespace nudge::bench {
namespace {

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Eigen::Quaterniond SmallRotation(std::mt19937_64& rng, double max_angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, max_angle);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), axis));
}

Configuration Uniform(const Scene& scene, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Configuration c;
  for (int k = 0; k < 3; ++k)
    c.robot.position[k] = scene.bounds.min[k] + u(rng) * (scene.bounds.max[k] - scene.bounds.min[k]);
  c.robot.rotation = RandomRotation(rng);
  for (std::size_t i : scene.ActivePartIndices()) {
    Eigen::Vector3d d;
    do d = Eigen::Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
    while (d.squaredNorm() > 1.0);
    c.offsets.push_back(scene.parts[i].play * d);
  }
  return c;
}

Configuration NearPassage(const Scene& scene, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Configuration c = Uniform(scene, rng);
  const double t = u(rng);
  const double spread = 0.05 * scene.robot.BoundingRadius();
  c.robot.position = scene.robot.start.position +
                     t * (scene.robot.goal.position - scene.robot.start.position) +
                     spread * u(rng) * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  c.robot.rotation =
      (scene.robot.start.rotation.slerp(t, scene.robot.goal.rotation) * SmallRotation(rng, 0.1)).normalized();
  return c;
}

}  // namespace

std::vector<Configuration> UniformPoses(const Scene& scene, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Configuration> out;
  for (int i = 0; i < count; ++i) out.push_back(Uniform(scene, rng));
  return out;
}

std::vector<Configuration> NearPassagePoses(const Scene& scene, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Configuration> out;
  for (int i = 0; i < count; ++i) out.push_back(NearPassage(scene, rng));
  return out;
}

std::vector<std::pair<Configuration, Configuration>> ShortMotions(const Scene& scene, int count,
                                                                  double range,
                                                                  CollisionChecker& oracle,
                                                                  std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<std::pair<Configuration, Configuration>> out;
  const double max_angle = range / std::max(scene.robot.BoundingRadius(), 1e-12);
  long attempts = 0;
  while (static_cast<int>(out.size()) < count && attempts < 1000L * count + 1000) {
    ++attempts;
    Configuration from = out.size() % 2 ? Uniform(scene, rng) : NearPassage(scene, rng);
    if (oracle.InCollision(from)) continue;
    Configuration to = Uniform(scene, rng);  // fresh offsets, as the planner's shots have
    to.robot.position = from.robot.position + range * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    to.robot.rotation = (from.robot.rotation * SmallRotation(rng, max_angle)).normalized();
    out.emplace_back(std::move(from), std::move(to));
  }
  return out;
}

}  // namespace nudge::bench
