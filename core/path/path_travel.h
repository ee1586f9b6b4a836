#pragma once
// The robot's direction of travel about one segment of a path, as the post-processing's
// pushes use it (core/path/displacement_zeroing.h, core/analysis/local_optimiser.h): a push back along the
// way the robot goes only moves the contact a little further on, so those candidates are
// skipped. After pushes a path zig-zags over short segments whose own directions are mostly
// the pushes', so the direction is taken over the configurations around the segment that
// span at least `span` (the callers use a quarter of the robot's bounding radius).

#include <cstddef>

#include <Eigen/Core>

#include "core/space/plan_result.h"

namespace nudge {

/// The unit direction from path[a] to path[b] (robot positions), with [a, b] the segment
/// min(segment, size - 2) widened one configuration either way at a time until its ends
/// are at least `span` apart or it covers the path; zero when the ends coincide. `path`
/// must hold at least two configurations.
Eigen::Vector3d TravelDirection(const Path& path, std::size_t segment, double span);

}  // namespace nudge
