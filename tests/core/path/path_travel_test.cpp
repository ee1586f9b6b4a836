// TravelDirection (core/path/path_travel.h) on hand-built paths of robot positions.

#include "core/path/path_travel.h"

#include <gtest/gtest.h>

#include "tests/core/box_scenes.h"

namespace nudge {
namespace {

using Eigen::Vector3d;
using nudge::testing::At;

void ExpectDirection(const Vector3d& got, const Vector3d& want) {
  EXPECT_NEAR((got - want).norm(), 0.0, 1e-12) << got.transpose() << " vs " << want.transpose();
}

TEST(PathTravel, ALongSegmentIsItsOwnDirection) {
  const Path path = {At(0, 0, 0, {}), At(3, 4, 0, {}), At(3, 4, 10, {})};
  ExpectDirection(TravelDirection(path, 0, 1.0), Vector3d(0.6, 0.8, 0.0));
  ExpectDirection(TravelDirection(path, 1, 1.0), Vector3d(0, 0, 1));
  // A segment index past the last segment means the last one.
  ExpectDirection(TravelDirection(path, 2, 1.0), Vector3d(0, 0, 1));
}

TEST(PathTravel, ShortZigZagsWidenToTheWayThePathGoes) {
  // Steps of 0.1 along x with sideways zig-zags of 0.3: segment 2 alone points mostly
  // sideways. Widened one configuration either way at a time towards a span of 1, it
  // reaches the path's start at [0, 5] and then grows at its end only, up to [0, 8]
  // (0.8 apart): the path's ends, along x.
  Path path;
  for (int k = 0; k <= 8; ++k) path.push_back(At(0.1 * k, (k % 2) * 0.3, 0, {}));
  ExpectDirection(TravelDirection(path, 2, 1.0), Vector3d(1, 0, 0));
  // With a span of 0.4 it stops at [1, 4] (0.424 apart; segment 2 alone is 0.316): from
  // (0.1, 0.3) to (0.4, 0).
  ExpectDirection(TravelDirection(path, 2, 0.4), Vector3d(0.3, -0.3, 0).normalized());
  // With 0.3 segment 2 is long enough by itself.
  ExpectDirection(TravelDirection(path, 2, 0.3), Vector3d(0.1, 0.3, 0).normalized());
}

TEST(PathTravel, NoMotionIsZero) {
  const Path path = {At(1, 2, 3, {}), At(1, 2, 3, {}), At(1, 2, 3, {})};
  EXPECT_EQ(TravelDirection(path, 1, 0.5), Vector3d::Zero());
}

}  // namespace
}  // namespace nudge
