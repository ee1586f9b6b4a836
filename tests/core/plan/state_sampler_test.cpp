// Tests of the Shoot step (core/plan/state_sampler.h): every sample inside bounds and balls,
// uniformity of the uniform samplers (chi-square with a fixed seed, stated thresholds),
// goal bias frequency, the enlarged neighbourhood against hand-computed boxes and its
// growth, and determinism.

#include "core/plan/state_sampler.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace nudge {
namespace {

ConfigSpace Space(std::vector<double> plays = {0.5, 0.25}) {
  ConfigSpaceParams p;
  p.bounds_min = Eigen::Vector3d(-1.0, 0.0, 10.0);
  p.bounds_max = Eigen::Vector3d(1.0, 4.0, 30.0);
  p.robot_radius = 1.0;
  p.plays = std::move(plays);
  return ConfigSpace(p);
}

PlannerOptions Options(RobotSampler robot, ObstacleSampler obstacle, double goal_bias = 0.0) {
  PlannerOptions o;
  o.robot_sampler = robot;
  o.obstacle_sampler = obstacle;
  o.goal_bias = goal_bias;
  return o;
}

double ChiSquare(const std::vector<int>& counts, int total) {
  const double expected = static_cast<double>(total) / static_cast<double>(counts.size());
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

Configuration Node(const ConfigSpace& space, const Eigen::Vector3d& p,
                   std::vector<Eigen::Vector3d> offsets = {}) {
  Configuration c = space.AtRest(Pose{p, Eigen::Quaterniond::Identity()});
  for (std::size_t i = 0; i < offsets.size(); ++i) c.offsets[i] = offsets[i];
  return c;
}

TEST(StateSamplerTest, EverySampleIsInsideBoundsAndBalls) {
  const ConfigSpace space = Space();
  for (auto robot : {RobotSampler::kUniform, RobotSampler::kNeighbourhood})
    for (auto obstacle : {ObstacleSampler::kUniform, ObstacleSampler::kNeighbourhood}) {
      StateSampler sampler(space, Options(robot, obstacle, 0.1));
      Rng rng(1);
      // A tree that grows from the start with the samples themselves (as if every extend
      // succeeded), which drives the neighbourhood to the limits.
      std::vector<Configuration> tree{Node(space, {0.9, 3.9, 29.9}, {{0, 0, 0.5}, {0, 0, 0}})};
      const Configuration goal = Node(space, {-1, 0, 10});
      for (int i = 0; i < 20000; ++i) {
        const Configuration q = sampler.Sample(rng, tree, goal);
        ASSERT_TRUE(space.Satisfies(q)) << "sample " << i;
        ASSERT_NEAR(q.robot.rotation.norm(), 1.0, 1e-15);
        if (i % 4 == 0) tree.push_back(q);
      }
    }
}

TEST(StateSamplerTest, UniformPositionAndOffsetsAreUniform) {
  const ConfigSpace space = Space();
  StateSampler sampler(space, Options(RobotSampler::kUniform, ObstacleSampler::kUniform));
  Rng rng(2);
  const int n = 40000;
  std::vector<std::vector<int>> axis(3, std::vector<int>(10, 0));
  std::vector<int> radial(10, 0);
  Eigen::Vector3d offset_mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Configuration q = sampler.SampleUniform(rng);
    for (int a = 0; a < 3; ++a) {
      const double u = (q.robot.position[a] - space.BoundsMin()[a]) / (space.BoundsMax()[a] - space.BoundsMin()[a]);
      ++axis[a][std::min(9, static_cast<int>(u * 10))];
    }
    // (|o| / play)^3 is uniform in [0, 1] for a uniform point in the ball.
    ++radial[std::min(9, static_cast<int>(std::pow(q.offsets[1].norm() / 0.25, 3) * 10))];
    offset_mean += q.offsets[0];
  }
  for (int a = 0; a < 3; ++a) EXPECT_LT(ChiSquare(axis[a], n), 27.88) << "axis " << a;  // 9 dof, p = 0.001
  EXPECT_LT(ChiSquare(radial, n), 27.88);
  // Standard error of a mean coordinate: sqrt(0.5^2 / 5 / n) = 0.0011; allow 5.
  EXPECT_LT((offset_mean / n).cwiseAbs().maxCoeff(), 0.0056);
}

TEST(StateSamplerTest, RotationIsUniformOverSO3) {
  // Haar: the angle's CDF is (theta - sin theta) / pi; a rotated unit vector has mean 0.
  const ConfigSpace space = Space({});
  StateSampler sampler(space, Options(RobotSampler::kUniform, ObstacleSampler::kUniform));
  Rng rng(3);
  const int n = 40000;
  std::vector<int> counts(20, 0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond r = sampler.SampleUniform(rng).robot.rotation;
    const double theta = ConfigSpace::RotationAngle(Eigen::Quaterniond::Identity(), r);
    ++counts[std::min(19, static_cast<int>((theta - std::sin(theta)) / M_PI * 20))];
    mean += r * Eigen::Vector3d::UnitX();
  }
  EXPECT_LT(ChiSquare(counts, n), 43.82);  // 19 dof, p = 0.001
  EXPECT_LT((mean / n).cwiseAbs().maxCoeff(), 5 * std::sqrt(1.0 / 3.0 / n));
}

TEST(StateSamplerTest, GoalBiasReturnsTheGoalAtItsRate) {
  const ConfigSpace space = Space();
  StateSampler sampler(space, Options(RobotSampler::kUniform, ObstacleSampler::kUniform, 0.05));
  Rng rng(4);
  const Configuration goal = Node(space, {0.25, 1.5, 12.0}, {{0.1, 0, 0}, {0, 0.1, 0}});
  const int n = 40000;
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    const Configuration q = sampler.Sample(rng, {}, goal);
    if (q.robot.position == goal.robot.position) {
      EXPECT_EQ(q.offsets, goal.offsets);
      ++hits;
    }
  }
  // Binomial(40000, 0.05): mean 2000, standard deviation 43.6; allow 5.
  EXPECT_NEAR(hits, 2000, 218);
  StateSampler never(space, Options(RobotSampler::kUniform, ObstacleSampler::kUniform, 0.0));
  StateSampler always(space, Options(RobotSampler::kUniform, ObstacleSampler::kUniform, 1.0));
  for (int i = 0; i < 1000; ++i) {
    EXPECT_NE(never.Sample(rng, {}, goal).robot.position, goal.robot.position);
    EXPECT_EQ(always.Sample(rng, {}, goal).robot.position, goal.robot.position);
  }
}

TEST(StateSamplerTest, NeighbourhoodOfOneNodeIsTheMinimalMargin) {
  // One node at (0, 1, 20) with offsets (0.1, 0, 0) and 0: the tree's box is a point, the
  // margin min_margin * range: 0.05 * (2, 4, 20) = (0.1, 0.2, 1) for the position,
  // 0.05 * 2 * play for the offsets (0.05 and 0.025).
  const ConfigSpace space = Space();
  StateSampler sampler(space, Options(RobotSampler::kNeighbourhood, ObstacleSampler::kNeighbourhood));
  const std::vector<Configuration> tree{Node(space, {0, 1, 20}, {{0.1, 0, 0}, {0, 0, 0}})};
  const NeighbourhoodBox box = sampler.Neighbourhood(tree);
  EXPECT_NEAR((box.position_min - Eigen::Vector3d(-0.1, 0.8, 19)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((box.position_max - Eigen::Vector3d(0.1, 1.2, 21)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((box.offset_min[0] - Eigen::Vector3d(0.05, -0.05, -0.05)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((box.offset_max[0] - Eigen::Vector3d(0.15, 0.05, 0.05)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((box.offset_max[1] - Eigen::Vector3d(0.025, 0.025, 0.025)).norm(), 0.0, 1e-15);
  Rng rng(5);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int i = 0; i < 5000; ++i) {
    const Configuration q = sampler.SampleSpace(rng, tree);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(q.robot.position[a], box.position_min[a]);
      EXPECT_LE(q.robot.position[a], box.position_max[a]);
      EXPECT_GE(q.offsets[0][a], box.offset_min[0][a]);
      EXPECT_LE(q.offsets[0][a], box.offset_max[0][a]);
      EXPECT_LE(std::abs(q.offsets[1][a]), 0.025);
    }
    lo = lo.cwiseMin(q.robot.position);
    hi = hi.cwiseMax(q.robot.position);
  }
  // And it fills the box (5000 samples come within 1% of each face).
  EXPECT_LT((lo - box.position_min).cwiseQuotient(box.position_max - box.position_min).maxCoeff(), 0.01);
  EXPECT_LT((box.position_max - hi).cwiseQuotient(box.position_max - box.position_min).maxCoeff(), 0.01);
}

TEST(StateSamplerTest, NeighbourhoodGrowsWithTheTreeAndStopsAtTheLimits) {
  const ConfigSpace space = Space({0.5});
  StateSampler sampler(space, Options(RobotSampler::kNeighbourhood, ObstacleSampler::kNeighbourhood));
  std::vector<Configuration> tree{Node(space, {0, 1, 20}, {{0, 0, 0}})};
  const double width0 = sampler.Neighbourhood(tree).position_max.x() - sampler.Neighbourhood(tree).position_min.x();
  EXPECT_NEAR(width0, 0.2, 1e-12);
  // A node at x = 0.1: the tree spans [0, 0.1], margin max(0.5 * 0.1, 0.1) = 0.1: [-0.1, 0.2].
  tree.push_back(Node(space, {0.1, 1, 20}, {{0.05, 0, 0}}));
  NeighbourhoodBox box = sampler.Neighbourhood(tree);
  EXPECT_NEAR(box.position_min.x(), -0.1, 1e-12);
  EXPECT_NEAR(box.position_max.x(), 0.2, 1e-12);
  // A node at x = 0.8: span [0, 0.8], margin 0.4: [-0.4, 1] (cut at the bound 1).
  tree.push_back(Node(space, {0.8, 1, 20}, {{0.4, 0, 0}}));
  box = sampler.Neighbourhood(tree);
  EXPECT_NEAR(box.position_min.x(), -0.4, 1e-12);
  EXPECT_EQ(box.position_max.x(), 1.0);
  // Offsets: span [0, 0.4] in x, margin 0.2: [-0.2, 0.5] (cut at the play).
  EXPECT_NEAR(box.offset_min[0].x(), -0.2, 1e-15);
  EXPECT_EQ(box.offset_max[0].x(), 0.5);
  // A shorter tree is a new tree: the box is recomputed from it.
  const std::vector<Configuration> other{Node(space, {-0.5, 2, 15}, {{0, 0, 0}})};
  box = sampler.Neighbourhood(other);
  EXPECT_NEAR(box.position_min.x(), -0.6, 1e-12);
  EXPECT_NEAR(box.position_max.x(), -0.4, 1e-12);
}

TEST(StateSamplerTest, SaturatedNeighbourhoodIsUniform) {
  // A tree touching opposite corners of the bounds and of the ball: the neighbourhood is
  // the whole space, so the positions are uniform and the offsets uniform in the ball.
  const ConfigSpace space = Space({0.5});
  StateSampler sampler(space, Options(RobotSampler::kNeighbourhood, ObstacleSampler::kNeighbourhood));
  const double c = 0.5 / std::sqrt(3.0);
  const std::vector<Configuration> tree{Node(space, {-1, 0, 10}, {{-c, -c, -c}}),
                                        Node(space, {1, 4, 30}, {{c, c, c}})};
  Rng rng(6);
  const int n = 40000;
  std::vector<int> xs(10, 0), radial(10, 0);
  for (int i = 0; i < n; ++i) {
    const Configuration q = sampler.SampleSpace(rng, tree);
    ++xs[std::min(9, static_cast<int>((q.robot.position.x() + 1) / 2 * 10))];
    ++radial[std::min(9, static_cast<int>(std::pow(q.offsets[0].norm() / 0.5, 3) * 10))];
  }
  EXPECT_LT(ChiSquare(xs, n), 27.88);
  EXPECT_LT(ChiSquare(radial, n), 27.88);
}

TEST(StateSamplerTest, SameSeedSameSamples) {
  const ConfigSpace space = Space();
  for (auto robot : {RobotSampler::kUniform, RobotSampler::kNeighbourhood}) {
    StateSampler a(space, Options(robot, ObstacleSampler::kNeighbourhood, 0.05));
    StateSampler b(space, Options(robot, ObstacleSampler::kNeighbourhood, 0.05));
    Rng ra(8), rb(8), rc(9);
    std::vector<Configuration> ta{Node(space, {0, 1, 20})}, tb = ta;
    const Configuration goal = Node(space, {0.5, 0.5, 11});
    bool differs = false;
    for (int i = 0; i < 2000; ++i) {
      const Configuration qa = a.Sample(ra, ta, goal), qb = b.Sample(rb, tb, goal);
      ASSERT_EQ(qa.robot.position, qb.robot.position);
      ASSERT_EQ(qa.robot.rotation.coeffs(), qb.robot.rotation.coeffs());
      ASSERT_EQ(qa.offsets, qb.offsets);
      differs = differs || qa.robot.position != a.Sample(rc, ta, goal).robot.position;
      if (i % 3 == 0) {
        ta.push_back(qa);
        tb.push_back(qb);
      }
    }
    EXPECT_TRUE(differs);
  }
}

TEST(StateSamplerDeathTest, NeighbourhoodNeedsATree) {
  const ConfigSpace space = Space();
  StateSampler sampler(space, Options(RobotSampler::kNeighbourhood, ObstacleSampler::kUniform));
  Rng rng(1);
  EXPECT_DEATH(sampler.SampleSpace(rng, {}), "non-empty tree");
  PlannerOptions bad;
  bad.goal_bias = 1.5;
  EXPECT_DEATH(StateSampler(space, bad), "goal_bias");
}

// PlannerOptions::rotation_sampler: kAligned draws the aligned rotations of the references
// given (here 30 deg about z: the 24 cube rotations composed with it), exactly in a quarter
// of the shots (core/plan/rotation_sampler.h: half aligned, half of those exact); kUniform never
// (a uniform rotation equals one of 24 with probability 0).
TEST(StateSamplerTest, TheAlignedRotationSamplerUsesTheReferences) {
  const ConfigSpace space = Space();
  const Eigen::Quaterniond ref(Eigen::AngleAxisd(30.0 * std::acos(-1.0) / 180.0, Eigen::Vector3d::UnitZ()));
  const std::vector<Eigen::Quaterniond> refs{ref};
  for (const RotationSampler kind : {RotationSampler::kUniform, RotationSampler::kAligned}) {
    PlannerOptions o = Options(RobotSampler::kUniform, ObstacleSampler::kUniform);
    o.rotation_sampler = kind;
    StateSampler sampler(space, o, {}, refs);
    ASSERT_EQ(sampler.Rotations().AlignedSet().size(), kind == RotationSampler::kAligned ? 24u : 0u);
    const AlignedRotationSampler aligned(RotationSampler::kAligned, refs);
    Rng rng(5);
    std::vector<Configuration> tree{Node(space, {0, 1, 20})};
    int exact = 0;
    const int n = 8000;
    for (int i = 0; i < n; ++i) {
      const Configuration q = sampler.SampleSpace(rng, tree);
      ASSERT_TRUE(space.Satisfies(q));
      for (const Eigen::Quaterniond& a : aligned.AlignedSet())
        if (ConfigSpace::RotationAngle(q.robot.rotation, a) < 1e-12) ++exact;
    }
    if (kind == RotationSampler::kUniform)
      EXPECT_EQ(exact, 0);
    else
      EXPECT_NEAR(exact, n / 4, 200);  // sd 39
  }
}

}  // namespace
}  // namespace nudge
