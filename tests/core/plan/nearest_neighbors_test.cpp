// Oracle tests of core/plan/nearest_neighbors.h (STYLE.md habit 13): nearest, k-nearest and
// radius queries against a brute-force scan with the same tie rule, on random sets of 10^3
// to 10^5 nodes, uniform and RRT-like (each node a small step from an earlier one),
// including duplicates and exact ties, in spaces with 0 to 8 active parts, small and unit
// obstacle weights and a zero robot radius. The 10^5 case prints its timings (never
// asserted: tests do not depend on wall-clock time).

#include "core/plan/nearest_neighbors.h"

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/space/interpolation.h"
#include "core/util/rng.h"
#include "tests/support/sanitized_build.h"

namespace nudge {
namespace {

ConfigSpace Space(double radius, std::size_t parts, double weight) {
  ConfigSpaceParams p;
  p.bounds_min = Eigen::Vector3d(-2.0, -1.0, 0.0);
  p.bounds_max = Eigen::Vector3d(3.0, 1.0, 4.0);
  p.robot_radius = radius;
  for (std::size_t i = 0; i < parts; ++i) p.plays.push_back(0.2 + 0.1 * static_cast<double>(i));
  p.obstacle_weight = weight;
  return ConfigSpace(p);
}

Configuration Random(const ConfigSpace& space, Rng& rng) {
  Configuration c;
  for (int a = 0; a < 3; ++a) c.robot.position[a] = rng.Uniform(space.BoundsMin()[a], space.BoundsMax()[a]);
  c.robot.rotation = rng.UniformRotation();
  // Both signs of the quaternion occur: the structure must treat q and -q alike.
  if (rng.Bernoulli(0.5)) c.robot.rotation.coeffs() *= -1.0;
  for (std::size_t i = 0; i < space.PartCount(); ++i) c.offsets.push_back(rng.UniformInBall(space.Play(i)));
  return c;
}

// RRT-like growth: a step of at most `step` from a random earlier node.
std::vector<Configuration> Walk(const ConfigSpace& space, Rng& rng, std::size_t n, double step) {
  std::vector<Configuration> out{Random(space, rng)};
  while (out.size() < n) {
    Configuration c = out[rng.UniformIndex(out.size())];
    c.robot.position += rng.UniformInBall(step);
    const Eigen::Vector3d axis = rng.UniformInBall(1.0);
    if (axis.norm() > 1e-9)
      c.robot.rotation = c.robot.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(step, axis.normalized()));
    for (std::size_t i = 0; i < c.offsets.size(); ++i) c.offsets[i] += rng.UniformInBall(step * space.Play(i));
    out.push_back(space.Clamp(c));
  }
  return out;
}

// An RRT in free space: each node a step of `step` (in the metric) from the nearest node
// towards a uniform sample. Built with the structure under test, which is checked
// against brute force afterwards.
std::vector<Configuration> RrtLike(const ConfigSpace& space, Rng& rng, std::size_t n, double step) {
  NearestNeighbors nn(space);
  std::vector<Configuration> out{Random(space, rng)};
  nn.Add(out[0]);
  while (out.size() < n) {
    const Configuration shot = Random(space, rng);
    const Neighbor near = nn.Nearest(shot);
    const double t = near.distance > step ? step / near.distance : 1.0;
    out.push_back(nudge::Interpolate(out[near.index], shot, t, ObstacleInterpolation::kLinear));
    nn.Add(out.back());
  }
  return out;
}

// Like RrtLike but cheap enough for 10^5 nodes: the node stepped from is the nearest of
// 32 random earlier nodes, so the tree spreads over the space as an RRT does without
// needing a nearest-neighbour structure to build it.
std::vector<Configuration> RrtLikeApprox(const ConfigSpace& space, Rng& rng, std::size_t n, double step) {
  std::vector<Configuration> out{Random(space, rng)};
  while (out.size() < n) {
    const Configuration shot = Random(space, rng);
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 32; ++k) {
      const std::size_t i = rng.UniformIndex(out.size());
      const double d = space.Distance(shot, out[i]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    const double t = best_d > step ? step / best_d : 1.0;
    out.push_back(nudge::Interpolate(out[best], shot, t, ObstacleInterpolation::kLinear));
  }
  return out;
}

std::vector<Configuration> Uniform(const ConfigSpace& space, Rng& rng, std::size_t n) {
  std::vector<Configuration> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(Random(space, rng));
  return out;
}

// The oracle: every node, sorted by (distance, index).
std::vector<Neighbor> BruteForce(const ConfigSpace& space, const std::vector<Configuration>& nodes,
                                 std::size_t count, const Configuration& q) {
  std::vector<Neighbor> all;
  for (std::size_t i = 0; i < count; ++i) all.push_back({i, space.Distance(q, nodes[i])});
  std::sort(all.begin(), all.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
  });
  return all;
}

Neighbor BruteNearest(const ConfigSpace& space, const std::vector<Configuration>& nodes,
                      std::size_t count, const Configuration& q) {
  Neighbor best{0, space.Distance(q, nodes[0])};
  for (std::size_t i = 1; i < count; ++i) {
    const double d = space.Distance(q, nodes[i]);
    if (d < best.distance) best = {i, d};
  }
  return best;
}

NearestNeighbors Build(const ConfigSpace& space, const std::vector<Configuration>& nodes) {
  NearestNeighbors nn(space);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_EQ(nn.Add(nodes[i]), i);
  return nn;
}

// Queries: random points, tree nodes themselves (distance 0) and points near tree nodes.
std::vector<Configuration> Queries(const ConfigSpace& space, const std::vector<Configuration>& nodes,
                                   Rng& rng, std::size_t n) {
  std::vector<Configuration> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 3 == 0) {
      out.push_back(Random(space, rng));
    } else if (i % 3 == 1) {
      out.push_back(nodes[rng.UniformIndex(nodes.size())]);
    } else {
      Configuration c = nodes[rng.UniformIndex(nodes.size())];
      c.robot.position += rng.UniformInBall(0.01);
      out.push_back(c);
    }
  }
  return out;
}

struct Case {
  const char* name;
  double radius;
  std::size_t parts;
  double weight;
  bool walk;
};

class NearestNeighborsOracle : public ::testing::TestWithParam<Case> {};

TEST_P(NearestNeighborsOracle, MatchesBruteForceOnAThousandNodes) {
  const Case c = GetParam();
  const ConfigSpace space = Space(c.radius, c.parts, c.weight);
  Rng rng(100 + c.parts);
  const std::vector<Configuration> nodes = c.walk ? Walk(space, rng, 1000, 0.05) : Uniform(space, rng, 1000);
  const NearestNeighbors nn = Build(space, nodes);
  ASSERT_EQ(nn.Size(), 1000u);
  for (const Configuration& q : Queries(space, nodes, rng, 300)) {
    const std::vector<Neighbor> oracle = BruteForce(space, nodes, nodes.size(), q);
    EXPECT_EQ(nn.Nearest(q), oracle[0]);
    for (std::size_t k : {1u, 5u, 40u}) {
      const std::vector<Neighbor> got = nn.KNearest(q, k);
      ASSERT_EQ(got.size(), k);
      EXPECT_TRUE(std::equal(got.begin(), got.end(), oracle.begin())) << "k = " << k;
    }
    // A radius holding about 20 nodes.
    const double r = oracle[19].distance;
    const std::vector<Neighbor> within = nn.WithinRadius(q, r);
    const auto end = std::find_if(oracle.begin(), oracle.end(), [&](const Neighbor& n) { return n.distance > r; });
    ASSERT_EQ(within.size(), static_cast<std::size_t>(end - oracle.begin()));
    EXPECT_TRUE(std::equal(within.begin(), within.end(), oracle.begin()));
  }
  EXPECT_EQ(nn.KNearest(nodes[0], 5000).size(), 1000u);
  EXPECT_TRUE(nn.KNearest(nodes[0], 0).empty());
  EXPECT_TRUE(nn.WithinRadius(nodes[0], -1.0).empty());
}

INSTANTIATE_TEST_SUITE_P(
    Spaces, NearestNeighborsOracle,
    ::testing::Values(Case{"RobotOnlyUniform", 1.0, 0, 1e-3, false},
                      Case{"RobotOnlyWalk", 1.0, 0, 1e-3, true},
                      Case{"ThreePartsSmallWeightUniform", 1.5, 3, 1e-3, false},
                      Case{"ThreePartsSmallWeightWalk", 1.5, 3, 1e-3, true},
                      Case{"EightPartsUnitWeightUniform", 1.5, 8, 1.0, false},
                      Case{"EightPartsUnitWeightWalk", 1.5, 8, 1.0, true},
                      Case{"ZeroWeight", 1.5, 2, 0.0, true},
                      Case{"PointRobot", 0.0, 2, 1e-3, false},
                      Case{"LargeRobot", 20.0, 1, 1e-3, true}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(NearestNeighborsTest, IncrementalInsertionMatchesBruteForceAtEveryStep) {
  // The RRT pattern: query, then insert; checked after every insertion so that every
  // buffer and tree-merge state is visited.
  const ConfigSpace space = Space(1.2, 2, 1e-3);
  Rng rng(7);
  const std::vector<Configuration> nodes = Walk(space, rng, 3000, 0.1);
  NearestNeighbors nn(space);
  nn.Add(nodes[0]);
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const Configuration q = Random(space, rng);
    ASSERT_EQ(nn.Nearest(q), BruteNearest(space, nodes, i, q)) << "after " << i << " nodes";
    ASSERT_EQ(nn.Nearest(nodes[i]), BruteNearest(space, nodes, i, nodes[i]));
    nn.Add(nodes[i]);
  }
  EXPECT_EQ(nn.Configurations().size(), nodes.size());
  EXPECT_EQ(nn.At(17).robot.position, nodes[17].robot.position);
}

TEST(NearestNeighborsTest, TiesGoToTheEarliestNode) {
  const ConfigSpace space = Space(1.0, 1, 1e-3);
  Rng rng(8);
  std::vector<Configuration> nodes = Uniform(space, rng, 500);
  // Every node three times: the nearest of a node is its first copy.
  const std::size_t n = nodes.size();
  for (int copy = 0; copy < 2; ++copy)
    for (std::size_t i = 0; i < n; ++i) nodes.push_back(nodes[i]);
  // Exact ties at distance 1 from the origin pose, inserted out of order.
  Configuration centre = space.AtRest(Pose::Identity());
  Configuration east = centre, west = centre;
  east.robot.position = Eigen::Vector3d(1.0, 0.0, 0.0);
  west.robot.position = Eigen::Vector3d(-1.0, 0.0, 0.0);
  // Remove every node closer than 1 to the centre so the tie is the answer.
  std::erase_if(nodes, [&](const Configuration& c) { return space.Distance(centre, c) <= 1.0; });
  const std::size_t east_index = nodes.size();
  nodes.push_back(east);
  nodes.push_back(west);
  nodes.push_back(east);
  const NearestNeighbors nn = Build(space, nodes);
  for (std::size_t i = 0; i < n; i += 7) {
    if (space.Distance(centre, nodes[i]) <= 1.0) continue;
    const Neighbor got = nn.Nearest(nodes[i]);
    EXPECT_EQ(got.distance, 0.0);
    EXPECT_EQ(got, BruteNearest(space, nodes, nodes.size(), nodes[i]));
  }
  const Neighbor tie = nn.Nearest(centre);
  EXPECT_EQ(tie.index, east_index);
  EXPECT_EQ(tie.distance, 1.0);
  const std::vector<Neighbor> three = nn.KNearest(centre, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[0].index, east_index);
  EXPECT_EQ(three[1].index, east_index + 1);
  EXPECT_EQ(three[2].index, east_index + 2);
  EXPECT_EQ(nn.WithinRadius(centre, 1.0).size(), 3u);
}

TEST(NearestNeighborsTest, AllNodesEqual) {
  const ConfigSpace space = Space(1.0, 1, 1e-3);
  Rng rng(9);
  const Configuration c = Random(space, rng);
  NearestNeighbors nn(space);
  for (int i = 0; i < 200; ++i) nn.Add(c);
  EXPECT_EQ(nn.Nearest(c), (Neighbor{0, 0.0}));
  EXPECT_EQ(nn.WithinRadius(c, 0.0).size(), 200u);
  const Configuration q = Random(space, rng);
  EXPECT_EQ(nn.Nearest(q).index, 0u);
  nn.Clear();
  EXPECT_TRUE(nn.Empty());
  nn.Add(q);
  EXPECT_EQ(nn.Nearest(c).index, 0u);
}

// Processor time of this process, in seconds: on a shared machine it measures the work
// done better than wall-clock time. Printed only, never asserted.
double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

enum class Data { kUniform, kRrt, kRrtApprox, kCluster };

// Times inserting every node and `timed` nearest queries (uniform samples, as an RRT
// asks), checks the first `checked` of them against brute force and times that too.
void LargeCase(const ConfigSpace& space, Data data, std::size_t n, std::size_t timed,
               std::size_t checked, const char* label) {
  // A tenth of the nodes in the sanitized build (tests/support/sanitized_build.h): the same
  // merges of the logarithmic method, down to fewer levels, at a tenth of the cost.
  n = static_cast<std::size_t>(test::SampleCount(static_cast<int>(n)));
  Rng rng(10);
  double start = CpuSeconds();
  const std::vector<Configuration> nodes = data == Data::kUniform     ? Uniform(space, rng, n)
                                           : data == Data::kRrt       ? RrtLike(space, rng, n, 0.05)
                                           : data == Data::kRrtApprox ? RrtLikeApprox(space, rng, n, 0.05)
                                                                      : Walk(space, rng, n, 0.02);
  const double generate_s = CpuSeconds() - start;
  std::vector<Configuration> qs;
  for (std::size_t i = 0; i < timed; ++i) qs.push_back(Random(space, rng));

  start = CpuSeconds();
  NearestNeighbors nn(space);
  for (const Configuration& c : nodes) nn.Add(c);
  const double insert_s = CpuSeconds() - start;
  start = CpuSeconds();
  std::vector<Neighbor> got;
  for (const Configuration& q : qs) got.push_back(nn.Nearest(q));
  const double query_s = CpuSeconds() - start;
  start = CpuSeconds();
  std::vector<Neighbor> oracle;
  for (std::size_t i = 0; i < checked; ++i) oracle.push_back(BruteNearest(space, nodes, nodes.size(), qs[i]));
  const double brute_s = CpuSeconds() - start;
  for (std::size_t i = 0; i < checked; ++i) ASSERT_EQ(got[i], oracle[i]) << "query " << i;
  std::printf("[ timing ] %s, %zu nodes (cpu time): insert all %.3f s; %zu nearest queries %.3f s "
              "(%.1f us each); brute force %.0f us per query\n",
              label, n, insert_s, timed, query_s, 1e6 * query_s / timed, 1e6 * brute_s / checked);
  if (data == Data::kRrt)
    std::printf("[ timing ] %s: growing the RRT itself (query + insert per node) %.3f s\n", label, generate_s);
}

TEST(NearestNeighborsTest, HundredThousandRrtLikeNodesRobotOnly) {
  LargeCase(Space(1.0, 0, 1e-3), Data::kRrtApprox, 100000, 1000, 100, "rrt-like, 0 parts");
}

TEST(NearestNeighborsTest, HundredThousandRrtLikeNodesFourPartsSmallWeight) {
  LargeCase(Space(1.0, 4, 1e-3), Data::kRrtApprox, 100000, 1000, 100, "rrt-like, 4 parts, w 1e-3");
}

TEST(NearestNeighborsTest, HundredThousandUniformNodesFourPartsSmallWeight) {
  LargeCase(Space(1.0, 4, 1e-3), Data::kUniform, 100000, 1000, 100, "uniform, 4 parts, w 1e-3");
}

TEST(NearestNeighborsTest, HundredThousandClusteredNodes) {
  // A dense cluster queried from far away: a hard case for any metric tree.
  LargeCase(Space(1.0, 4, 1e-3), Data::kCluster, 100000, 1000, 100, "cluster, 4 parts, w 1e-3");
}

TEST(NearestNeighborsTest, GrowingAnRrtOfTwentyThousandNodes) {
  // The planner's pattern, one query and one insertion per node, then checked.
  LargeCase(Space(1.0, 4, 1e-3), Data::kRrt, 20000, 1000, 300, "rrt, 4 parts, w 1e-3");
}

TEST(NearestNeighborsTest, TenThousandUniformNodesEightPartsUnitWeight) {
  // The naive planner's metric: 31 effective dimensions, where no exact structure prunes
  // much; it must still be exact.
  LargeCase(Space(1.0, 8, 1.0), Data::kUniform, 10000, 300, 300, "uniform, 8 parts, w 1");
}

}  // namespace
}  // namespace nudge
