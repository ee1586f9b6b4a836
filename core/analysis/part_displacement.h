#pragma once
// What a path asks of each active part: its largest displacement over the path, where it
// points, and whether the part moved at all. The answer nudge gives the designer (report
// "parts", the summary line "screw-B moved 1.62 mm towards +x").
//
// The displacement of part p along a path is the largest |offset| over its configurations
// (with linear interpolation the offsets between two configurations are convex
// combinations, never longer; with teleportation a segment holds its end's offsets). A
// part moved when that maximum is not zero (the post-processing sets the offsets of a
// part it finds not needed to exactly zero): "moved" is never compared with the
// resolution, so a path that uses 0.83 of a play never says the part did not move. A
// displacement at most the resolution is flagged (below_resolution): the path's checks
// cannot tell it from zero, and the summary says so next to the number.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/space/plan_result.h"
#include "core/scene/scene.h"

namespace nudge {

struct PartDisplacement {
  std::string name;
  std::size_t part_index = 0;     ///< index into Scene::parts
  double play = 0.0;
  double max_displacement = 0.0;  ///< max over the path of |offset|
  Eigen::Vector3d displacement_at_max = Eigen::Vector3d::Zero();  ///< the offset there
  std::size_t configuration_at_max = 0;  ///< its configuration index (0 on an empty path)
  bool moved = false;             ///< max_displacement > 0
  bool below_resolution = false;  ///< moved, but max_displacement <= the resolution
};

/// One entry per active part of `scene`, in Scene::ActivePartIndices() order (the order
/// of Configuration::offsets). Every configuration of `path` must have that many offsets
/// (else it aborts). An empty path gives zero displacements. Ties keep the first
/// configuration.
std::vector<PartDisplacement> SummariseDisplacements(const Scene& scene, const Path& path,
                                                     double resolution);

/// The direction of a displacement in words: "+x", "-y", ... when one axis holds at least
/// 0.9 of the unit vector (within about 26 deg of the axis), else the unit vector
/// "[0.707, 0.707, 0]". "none" for a zero vector.
std::string DescribeDirection(const Eigen::Vector3d& displacement);

}  // namespace nudge
