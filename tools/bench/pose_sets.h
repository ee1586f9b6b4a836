#pragma once
// The benchmark's query sets, drawn from one seeded generator: uniform poses in the scene
// bounds, poses near the start-goal line (a uniform point on it perturbed by up to 5% of
// the robot's radius, rotated up to 0.1 rad), and RRT-like short motions from free poses.

#include <cstdint>
#include <utility>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/configuration.h"
#include "core/scene/scene.h"

namespace nudge::bench {

std::vector<Configuration> UniformPoses(const Scene& scene, int count, std::uint64_t seed);
std::vector<Configuration> NearPassagePoses(const Scene& scene, int count, std::uint64_t seed);

/// `count` motions of length `range` (translation; rotation up to range / robot radius)
/// from poses that `oracle` finds free, half drawn uniformly, half near the passage.
std::vector<std::pair<Configuration, Configuration>> ShortMotions(const Scene& scene, int count,
                                                                  double range,
                                                                  CollisionChecker& oracle,
                                                                  std::uint64_t seed);

}  // namespace nudge::bench
