// Contract tests of the configuration space (STYLE.md habit 12): the metric of eq. (2)
// against hand-computed values, symmetry, identity and the triangle inequality on random
// samples, Satisfies/Clamp, the paper's m() (eq. 5), and the interpolation
// (core/space/interpolation.h) seen through the space: endpoints, teleport semantics, constant
// speed of the robot.

#include "core/space/config_space.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/space/interpolation.h"
#include "core/util/rng.h"

namespace nudge {
namespace {

ConfigSpaceParams Params(double radius, std::vector<double> plays, double weight,
                         ObstacleInterpolation mode = ObstacleInterpolation::kTeleport) {
  ConfigSpaceParams p;
  p.bounds_min = Eigen::Vector3d(-1.0, -2.0, 0.0);
  p.bounds_max = Eigen::Vector3d(3.0, 2.0, 5.0);
  p.robot_radius = radius;
  p.plays = std::move(plays);
  p.obstacle_weight = weight;
  p.interpolation = mode;
  return p;
}

Configuration Make(const Eigen::Vector3d& p, const Eigen::Quaterniond& r,
                   std::vector<Eigen::Vector3d> offsets) {
  Configuration c;
  c.robot.position = p;
  c.robot.rotation = r;
  c.offsets = std::move(offsets);
  return c;
}

// A random point of the space, drawn here without StateSampler (which is tested on its own).
Configuration Random(const ConfigSpace& space, Rng& rng) {
  Configuration c;
  for (int a = 0; a < 3; ++a) c.robot.position[a] = rng.Uniform(space.BoundsMin()[a], space.BoundsMax()[a]);
  c.robot.rotation = rng.UniformRotation();
  for (std::size_t i = 0; i < space.PartCount(); ++i) c.offsets.push_back(rng.UniformInBall(space.Play(i)));
  return c;
}

// A point near c: small moves, to test the triangle inequality where it is tight.
Configuration Near(const ConfigSpace& space, const Configuration& c, Rng& rng, double scale) {
  Configuration out = c;
  out.robot.position += rng.UniformInBall(scale);
  const Eigen::Vector3d axis = rng.UniformInBall(1.0);
  if (axis.norm() > 0) out.robot.rotation = (c.robot.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(scale, axis.normalized()))).normalized();
  for (std::size_t i = 0; i < out.offsets.size(); ++i) out.offsets[i] += rng.UniformInBall(scale * space.Play(i));
  return space.Clamp(out);
}

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

Eigen::Quaterniond AboutAxis(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

TEST(ConfigSpaceTest, DistanceMatchesHandComputedValues) {
  const ConfigSpace space(Params(2.0, {0.5, 0.25}, 1e-3));
  const std::vector<Eigen::Vector3d> zero(2, Eigen::Vector3d::Zero());
  const Configuration a = Make({0, 0, 0}, kIdentity, zero);
  // Pure translation (3, 4, 0): 5.
  EXPECT_DOUBLE_EQ(space.Distance(a, Make({3, 4, 0}, kIdentity, zero)), 5.0);
  // Rotation by 0.3 rad: the arc at radius 2 is 0.6.
  EXPECT_NEAR(space.Distance(a, Make({0, 0, 0}, AboutAxis({1, 2, 3}, 0.3), zero)), 0.6, 1e-15);
  // Rotation by 3 pi / 2 about z is a rotation by pi / 2 the other way: arc 2 * pi / 2.
  EXPECT_NEAR(space.Distance(a, Make({0, 0, 0}, AboutAxis({0, 0, 1}, 1.5 * M_PI), zero)), M_PI, 1e-14);
  // Half turn: the largest angle, pi.
  EXPECT_NEAR(space.Distance(a, Make({0, 0, 0}, AboutAxis({0, 1, 0}, M_PI), zero)), 2 * M_PI, 1e-14);
  // q and -q are the same rotation.
  const Eigen::Quaterniond q = AboutAxis({1, -1, 0.5}, 1.1);
  const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_NEAR(space.Distance(Make({1, 1, 1}, q, zero), Make({1, 1, 1}, minus_q, zero)), 0.0, 1e-15);
  // Offsets (0, 0, 0.4) and (0.3, 0, 0) (lengths 0.4 and 0.3) weighted by 1e-3: 1e-3 * 0.5.
  EXPECT_NEAR(space.Distance(a, Make({0, 0, 0}, kIdentity, {{0, 0, 0.4}, {0.3, 0, 0}})), 5e-4, 1e-18);
  // Everything at once: sqrt(5^2 + 0.6^2 + (1e-3 * 0.5)^2).
  const Configuration b = Make({3, 4, 0}, AboutAxis({1, 2, 3}, 0.3), {{0, 0, 0.4}, {0.3, 0, 0}});
  EXPECT_NEAR(space.Distance(a, b), std::sqrt(25.0 + 0.36 + 2.5e-7), 1e-14);
  EXPECT_NEAR(space.RobotDistance(a, b), std::sqrt(25.36), 1e-14);
  // The weight of the naive planner, 1: the offsets count like the robot's translation.
  const ConfigSpace naive(Params(2.0, {0.5, 0.25}, 1.0));
  EXPECT_NEAR(naive.Distance(a, Make({0, 0, 0}, kIdentity, {{0, 0, 0.4}, {0.3, 0, 0}})), 0.5, 1e-15);
}

TEST(ConfigSpaceTest, RotationAngleIsGeodesicAndAccurateNearZeroAndPi) {
  EXPECT_NEAR(ConfigSpace::RotationAngle(kIdentity, AboutAxis({0, 0, 1}, 1e-9)), 1e-9, 1e-22);
  EXPECT_NEAR(ConfigSpace::RotationAngle(kIdentity, AboutAxis({0, 0, 1}, M_PI - 1e-9)), M_PI - 1e-9, 1e-15);
  const Eigen::Quaterniond a = AboutAxis({1, 0, 0}, 0.4);
  EXPECT_NEAR(ConfigSpace::RotationAngle(a, a * AboutAxis({0, 1, 1}, 0.7)), 0.7, 1e-15);
  EXPECT_NEAR(ConfigSpace::RotationAngle(a, AboutAxis({0, 1, 1}, 0.7) * a), 0.7, 1e-15);
  EXPECT_EQ(ConfigSpace::RotationAngle(a, a), 0.0);
}

class MetricContract : public ::testing::TestWithParam<double> {};

TEST_P(MetricContract, SymmetricZeroOnIdenticalTriangleInequality) {
  const ConfigSpace space(Params(1.7, {0.5, 0.25, 2.0}, GetParam()));
  Rng rng(2024);
  for (int i = 0; i < 3000; ++i) {
    const Configuration a = Random(space, rng);
    // Mix far and near triples: near triples are where rounding could break the inequality.
    const double scale = (i % 3 == 0) ? 1e-6 : (i % 3 == 1 ? 0.05 : 10.0);
    const Configuration b = scale < 1.0 ? Near(space, a, rng, scale) : Random(space, rng);
    const Configuration c = scale < 1.0 ? Near(space, b, rng, scale) : Random(space, rng);
    EXPECT_EQ(space.Distance(a, a), 0.0);
    const double ab = space.Distance(a, b), ba = space.Distance(b, a);
    EXPECT_NEAR(ab, ba, 1e-14 * (1 + ab));
    EXPECT_GE(ab, 0.0);
    const double ac = space.Distance(a, c), bc = space.Distance(b, c);
    EXPECT_LE(ac, ab + bc + 1e-12 * (1 + ac)) << "i = " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Weights, MetricContract, ::testing::Values(1e-3, 1.0, 0.0));

TEST(ConfigSpaceTest, SatisfiesChecksBoundsBallsAndQuaternion) {
  const ConfigSpace space(Params(1.0, {0.5, 0.25}, 1e-3));
  const Configuration ok = Make({3, 2, 5}, kIdentity, {{0, 0, 0.5}, {0.25, 0, 0}});  // on the limits
  EXPECT_TRUE(space.Satisfies(ok));
  auto changed = [&](auto edit) {
    Configuration c = ok;
    edit(c);
    return space.Satisfies(c);
  };
  // Bounds diagonal is sqrt(16 + 16 + 25) = 7.55: tolerance 7.55e-9.
  EXPECT_TRUE(changed([](Configuration& c) { c.robot.position.z() = 5 + 5e-9; }));
  EXPECT_FALSE(changed([](Configuration& c) { c.robot.position.z() = 5 + 1e-8; }));
  EXPECT_FALSE(changed([](Configuration& c) { c.robot.position.x() = -1.001; }));
  EXPECT_TRUE(changed([](Configuration& c) { c.offsets[0].z() = 0.5 * (1 + 1e-10); }));
  EXPECT_FALSE(changed([](Configuration& c) { c.offsets[0].z() = 0.5 * (1 + 1e-8); }));
  EXPECT_FALSE(changed([](Configuration& c) { c.offsets[1] = {0.2, 0.2, 0.0}; }));  // 0.283 > 0.25
  EXPECT_FALSE(changed([](Configuration& c) { c.offsets.pop_back(); }));
  EXPECT_FALSE(changed([](Configuration& c) { c.robot.rotation.coeffs() *= 1.001; }));
  EXPECT_FALSE(changed([](Configuration& c) { c.robot.position.y() = std::nan(""); }));
  EXPECT_FALSE(changed([](Configuration& c) { c.offsets[0].x() = std::nan(""); }));
}

TEST(ConfigSpaceTest, ClampProjectsOntoTheSpace) {
  const ConfigSpace space(Params(1.0, {0.5, 0.25}, 1e-3));
  Configuration c = Make({10, -3, 2}, Eigen::Quaterniond(2, 0, 0, 0), {{0, 3, 4}, {0.1, 0, 0}});
  const Configuration clamped = space.Clamp(c);
  EXPECT_TRUE(space.Satisfies(clamped));
  EXPECT_EQ(clamped.robot.position, Eigen::Vector3d(3, -2, 2));
  EXPECT_NEAR(clamped.robot.rotation.w(), 1.0, 1e-15);
  EXPECT_NEAR((clamped.offsets[0] - Eigen::Vector3d(0, 0.3, 0.4)).norm(), 0.0, 1e-15);
  EXPECT_EQ(clamped.offsets[1], Eigen::Vector3d(0.1, 0, 0));  // inside: unchanged
  Rng rng(5);
  for (int i = 0; i < 100; ++i) {
    const Configuration q = Random(space, rng);
    const Configuration same = space.Clamp(q);
    EXPECT_EQ(same.robot.position, q.robot.position);
    for (std::size_t k = 0; k < q.offsets.size(); ++k) EXPECT_EQ(same.offsets[k], q.offsets[k]);
  }
}

TEST(ConfigSpaceTest, MergeIsThePapersM) {
  const Configuration c0 = Make({1, 1, 1}, AboutAxis({1, 0, 0}, 0.1), {{0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}});
  const Configuration c1 = Make({2, 2, 2}, AboutAxis({0, 1, 0}, 0.2), {{0, 0.1, 0}, {0, 0.2, 0}, {0, 0.3, 0}});
  // m(c0, c1, PT): robot from c1, obstacles from c0 (Algorithm 1, line 2).
  const Configuration robot = Merge(c0, c1, ObjectSet::Robot());
  EXPECT_EQ(robot.robot.position, c1.robot.position);
  EXPECT_EQ(robot.robot.rotation.coeffs(), c1.robot.rotation.coeffs());
  EXPECT_EQ(robot.offsets, c0.offsets);
  // m(c0, c1, L_C) with L_C = {part 2}: only that offset from c1 (line 9).
  const Configuration part = Merge(c0, c1, ObjectSet::Offsets({2}));
  EXPECT_EQ(part.robot.position, c0.robot.position);
  EXPECT_EQ(part.robot.rotation.coeffs(), c0.robot.rotation.coeffs());
  EXPECT_EQ(part.offsets[0], c0.offsets[0]);
  EXPECT_EQ(part.offsets[1], c0.offsets[1]);
  EXPECT_EQ(part.offsets[2], c1.offsets[2]);
  // m(c0, c1, L_C ∪ PT) (Algorithm 2).
  const Configuration both = Merge(c0, c1, ObjectSet::RobotAnd({0, 2}));
  EXPECT_EQ(both.robot.position, c1.robot.position);
  EXPECT_EQ(both.offsets[0], c1.offsets[0]);
  EXPECT_EQ(both.offsets[1], c0.offsets[1]);
  EXPECT_EQ(both.offsets[2], c1.offsets[2]);
  // The empty set gives c0, everything gives c1.
  EXPECT_EQ(Merge(c0, c1, ObjectSet{}).offsets, c0.offsets);
  EXPECT_EQ(Merge(c0, c1, ObjectSet::RobotAnd({0, 1, 2})).offsets, c1.offsets);
}

TEST(ConfigSpaceDeathTest, MergeRejectsABadIndex) {
  const Configuration c = Make({0, 0, 0}, kIdentity, {{0, 0, 0}});
  EXPECT_DEATH(Merge(c, c, ObjectSet::Offsets({1})), "offset index 1 of 1");
}

TEST(ConfigSpaceDeathTest, ConstructorRejectsBadParameters) {
  EXPECT_DEATH(ConfigSpace(Params(1.0, {0.0}, 1e-3)), "play");
  EXPECT_DEATH(ConfigSpace(Params(-1.0, {}, 1e-3)), "radius");
  EXPECT_DEATH(ConfigSpace(Params(1.0, {}, -1.0)), "weight");
  ConfigSpaceParams p = Params(1.0, {}, 1e-3);
  p.bounds_min.x() = 4.0;
  EXPECT_DEATH(ConfigSpace{p}, "bounds");
}

Scene HandMadeScene() {
  Scene scene;
  // Robot: one triangle whose farthest vertex is 2 from the origin.
  scene.robot.mesh.vertices = {{2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  scene.robot.mesh.triangles = {{0, 1, 2}};
  scene.bounds.min = Eigen::Vector3d(-5, -5, -5);
  scene.bounds.max = Eigen::Vector3d(5, 6, 7);
  for (double play : {0.0, 0.5, 0.0, 0.25}) {
    Part part;
    part.name = "p";  // "p" + std::to_string(...) trips GCC 12's -Wrestrict false positive
    part.name += std::to_string(scene.parts.size());
    part.play = play;
    scene.parts.push_back(part);
  }
  return scene;
}

TEST(ConfigSpaceTest, FromSceneTakesRadiusBoundsAndActivePlays) {
  const Scene scene = HandMadeScene();
  PlannerOptions options;
  options.obstacle_weight = 0.01;
  options.interpolation = ObstacleInterpolation::kLinear;
  const ConfigSpace space = ConfigSpace::FromScene(scene, options);
  EXPECT_DOUBLE_EQ(space.RobotRadius(), 2.0);
  EXPECT_EQ(space.BoundsMin(), scene.bounds.min);
  EXPECT_EQ(space.BoundsMax(), scene.bounds.max);
  ASSERT_EQ(space.PartCount(), 2u);
  EXPECT_EQ(space.Play(0), 0.5);
  EXPECT_EQ(space.Play(1), 0.25);
  EXPECT_EQ(space.ObstacleWeight(), 0.01);
  EXPECT_EQ(space.InterpolationMode(), ObstacleInterpolation::kLinear);
  EXPECT_EQ(space.OffsetIndexOfPart(1), 0u);
  EXPECT_EQ(space.OffsetIndexOfPart(3), 1u);
  EXPECT_EQ(space.OffsetIndexOfPart(0), std::nullopt);
  const ObjectSet set = space.ObjectsOfParts({3}, true);
  EXPECT_TRUE(set.robot);
  EXPECT_EQ(set.offsets, std::vector<std::size_t>{1});
  const Configuration rest = space.AtRest(Pose::Identity());
  EXPECT_EQ(rest.offsets.size(), 2u);
  EXPECT_TRUE(space.Satisfies(rest));
  // The default weight is the PlannerOptions default.
  EXPECT_EQ(ConfigSpace::FromScene(scene, PlannerOptions{}).ObstacleWeight(), 1e-3);
}

class InterpolationContract : public ::testing::TestWithParam<ObstacleInterpolation> {};

TEST_P(InterpolationContract, EndpointsSpaceAndConstantRobotSpeed) {
  const ObstacleInterpolation mode = GetParam();
  const ConfigSpace space(Params(1.3, {0.5, 0.25}, 1e-3, mode));
  Rng rng(77);
  for (int i = 0; i < 300; ++i) {
    const Configuration a = Random(space, rng), b = Random(space, rng);
    // Endpoints are hit exactly.
    const Configuration h0 = space.Interpolate(a, b, 0.0), h1 = space.Interpolate(a, b, 1.0);
    EXPECT_EQ(space.Distance(h0, a), 0.0);
    EXPECT_EQ(space.Distance(h1, b), 0.0);
    EXPECT_EQ(h0.offsets, a.offsets);
    EXPECT_EQ(h1.offsets, b.offsets);
    const double robot_ab = space.RobotDistance(a, b);
    for (double t : {1e-9, 0.25, 0.5, 0.9}) {
      const Configuration h = space.Interpolate(a, b, t);
      // Every intermediate configuration is in the space (bounds and balls are convex).
      EXPECT_TRUE(space.Satisfies(h));
      // The robot moves at constant speed along a geodesic: linear in position, slerp on
      // the shorter arc, so the robot distances add up.
      EXPECT_NEAR(space.RobotDistance(a, h), t * robot_ab, 1e-9 * (1 + robot_ab));
      EXPECT_NEAR(space.RobotDistance(h, b), (1 - t) * robot_ab, 1e-9 * (1 + robot_ab));
      for (std::size_t k = 0; k < a.offsets.size(); ++k) {
        if (mode == ObstacleInterpolation::kTeleport) {
          EXPECT_EQ(h.offsets[k], b.offsets[k]) << "eq. (4): offsets jump for t > 0";
        } else {
          EXPECT_NEAR((h.offsets[k] - (a.offsets[k] + t * (b.offsets[k] - a.offsets[k]))).norm(), 0.0, 1e-15);
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, InterpolationContract,
                         ::testing::Values(ObstacleInterpolation::kTeleport, ObstacleInterpolation::kLinear));

TEST(ConfigSpaceTest, InterpolateForwardsToCoreInterpolation) {
  const ConfigSpace space(Params(1.0, {0.5}, 1e-3, ObstacleInterpolation::kLinear));
  const Configuration a = Make({0, 0, 0}, kIdentity, {{0, 0, 0}});
  const Configuration b = Make({2, 0, 0}, AboutAxis({0, 0, 1}, 1.0), {{0.4, 0, 0}});
  const Configuration h = space.Interpolate(a, b, 0.5);
  const Configuration expected = nudge::Interpolate(a, b, 0.5, ObstacleInterpolation::kLinear);
  EXPECT_EQ(h.robot.position, expected.robot.position);
  EXPECT_EQ(h.offsets, expected.offsets);
  EXPECT_EQ(h.robot.position, Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(ConfigSpace::RotationAngle(kIdentity, h.robot.rotation), 0.5, 1e-15);
}

}  // namespace
}  // namespace nudge
