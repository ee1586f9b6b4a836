#pragma once
// Whether some displacement within an active part's play moves it clear of the robot at a
// fixed robot pose (SCENE-FORMAT.md: touching an active part at start or goal is allowed
// only if some displacement within its play clears it).
//
// A deterministic search, not a proof of absence: offsets are tried in a fixed order
// (first along the direction from the robot's reference point to the part's centre, then
// `directions` directions spread evenly over the sphere (a Fibonacci lattice), at radii
// play, 3/4, 1/2, 1/4 of play), each with the checker's exact query. `cleared` true is
// certain; false means none of the tried offsets clears it.

#include <cstddef>

#include <Eigen/Core>

#include "core/space/collision_checker.h"
#include "core/space/configuration.h"
#include "core/scene/scene.h"

namespace nudge {

struct PlayClearance {
  bool cleared = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< a clearing offset when cleared
  int offsets_tried = 0;
};

/// Searches an offset for active part `part_index` (index into scene.parts; must be
/// active) that clears it from the robot, other offsets as in `c`. The checker must have
/// been built from `scene`.
PlayClearance FindClearingOffset(CollisionChecker& checker, const Scene& scene,
                                 const Configuration& c, std::size_t part_index,
                                 int directions = 256);

}  // namespace nudge
