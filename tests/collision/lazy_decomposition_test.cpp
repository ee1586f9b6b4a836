// The depth pass decomposes a body only when a query first brings the robot's box into the
// part's (collision/depth_post_pass.h): a part far from every query is never decomposed,
// parts of one mesh share one decomposition, and a stop reached before a decomposition
// answers "nothing known" instead of throwing.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <string>

#include "collision/depth_post_pass.h"
#include "collision/make_checker.h"
#include "tests/collision/test_scenes.h"

namespace nudge::collision {
namespace {

using Eigen::Vector3d;
using testing::At;
using testing::BoxMesh;
using testing::MakePart;
using testing::MakeScene;

/// A cube robot and three active cubes of one mesh: `near` at x = 0 (where the queries
/// are), `twin` at x = 3 and `far` at x = 100.
Scene ThreeCubes() {
  const TriangleMesh cube = BoxMesh(Vector3d(0.5, 0.5, 0.5));
  return MakeScene(cube, {MakePart("near", cube, At(0, 0, 0), 1.0), MakePart("twin", cube, At(3, 0, 0), 1.0),
                          MakePart("far", BoxMesh(Vector3d(0.5, 0.5, 0.6)), At(100, 0, 0), 1.0)});
}

Configuration RobotAt(const Scene& scene, const Vector3d& p) {
  Configuration c;
  c.robot.position = p;
  c.offsets.assign(scene.ActivePartIndices().size(), Vector3d::Zero());
  return c;
}

TEST(LazyDecomposition, OnlyTheBodiesAQueryComesNearAreDecomposed) {
  const Scene scene = ThreeCubes();
  const auto checker = MakeChecker(scene, Backend::kBullet);
  std::map<std::string, std::size_t> decomposed;
  PostPassOptions options;
  options.on_decompose = [&](const std::string& body, std::size_t triangles) { decomposed[body] += triangles; };
  const auto analyser = MakePenetrationAnalyser(scene, *checker, options);
  EXPECT_TRUE(decomposed.empty()) << "nothing is decomposed before a query needs it";
  // Every part is asked at a pose near `near` only: the robot overlaps it by 0.25 along x.
  const Configuration c = RobotAt(scene, Vector3d(0.75, 0, 0));
  const PartDepth d = analyser->Depth(c, 0);
  EXPECT_NEAR(d.lower, 0.25, 1e-12);
  EXPECT_EQ(analyser->Depth(c, 2).penetrating_pairs, 0);
  EXPECT_EQ(analyser->ClearingAlong(c, 2, Vector3d::UnitX(), 10.0), 0.0);
  EXPECT_EQ(decomposed.size(), 2u);
  EXPECT_EQ(decomposed.count("robot"), 1u);
  EXPECT_EQ(decomposed.count("near"), 1u);
  EXPECT_EQ(decomposed.count("far"), 0u) << "a far part is never decomposed";
  // `twin` has near's mesh: its query uses near's pieces, decomposed once.
  const PartDepth twin = analyser->Depth(RobotAt(scene, Vector3d(3.6, 0, 0)), 1);
  EXPECT_NEAR(twin.lower, 0.4, 1e-12);
  EXPECT_EQ(decomposed.size(), 2u);
  EXPECT_EQ(decomposed["near"], 12u);
}

TEST(LazyDecomposition, AStopBeforeTheDecompositionAnswersNothingKnown) {
  const Scene scene = ThreeCubes();
  std::atomic<bool> interrupted{false};
  CheckerOptions checker_options;
  checker_options.stop = StopSignal(&interrupted, std::nullopt);
  const auto checker = MakeChecker(scene, Backend::kBullet, checker_options);
  int decompositions = 0;
  PostPassOptions options;
  options.on_decompose = [&](const std::string&, std::size_t) { ++decompositions; };
  const auto analyser = MakePenetrationAnalyser(scene, *checker, options);
  interrupted = true;
  const Configuration c = RobotAt(scene, Vector3d(0.75, 0, 0));
  const PartDepth d = analyser->Depth(c, 0);
  EXPECT_EQ(d.lower, 0.0);
  EXPECT_TRUE(std::isinf(d.upper));
  EXPECT_FALSE(d.confirmed);
  EXPECT_EQ(analyser->ClearingAlong(c, 0, Vector3d::UnitX(), 7.0), 7.0);
  // Once the stop is lifted the same query decomposes and answers.
  interrupted = false;
  EXPECT_NEAR(analyser->Depth(c, 0).lower, 0.25, 1e-12);
  EXPECT_GE(decompositions, 2);
}

}  // namespace
}  // namespace nudge::collision
