#pragma once
// The gtest face of the FCL judge (tests/support/fcl_path_judge.h) for tests that plan or
// post-process a path in process.

#include <gtest/gtest.h>

#include <optional>

#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "tests/support/fcl_path_judge.h"

namespace nudge::judge {

/// Records a gtest failure naming the first bad pose and part unless the FCL judge finds
/// every pose of the path free at resolution / 10; contact_tolerance: the planner's
/// (CollisionChecker::ContactTolerance()), nullopt: the scene format's default.
inline void ExpectJudgedFree(const Path& path, const Scene& scene, ObstacleInterpolation mode, double resolution,
                             std::optional<double> contact_tolerance = std::nullopt) {
  const FclPathJudge judge(scene, contact_tolerance);
  const PathVerdict verdict = judge.Judge(path, mode, resolution);
  EXPECT_TRUE(verdict.free) << "the FCL judge: " << verdict.failure;
}

}  // namespace nudge::judge
