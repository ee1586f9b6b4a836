// Which active parts a search can touch yet (core/plan/part_reach.h), against distances
// worked out by hand, and the state sampler holding the asleep parts' offsets at zero.

#include "core/plan/part_reach.h"

#include <vector>

#include <gtest/gtest.h>

#include "core/plan/state_sampler.h"
#include "core/space/config_space.h"

namespace nudge {
namespace {

Aabb Cube(const Eigen::Vector3d& centre, double half) {
  Aabb box;
  box.Extend(centre - Eigen::Vector3d::Constant(half));
  box.Extend(centre + Eigen::Vector3d::Constant(half));
  return box;
}

Configuration At(const Eigen::Vector3d& p, std::size_t parts) {
  Configuration c;
  c.robot.position = p;
  c.offsets.assign(parts, Eigen::Vector3d::Zero());
  return c;
}

// near: [-1, 1]^3, far: [99, 101] x [-1, 1]^2, beside-far: [102.5, 104.5] x [-1, 1]^2 (its
// box grown by play 1 overlaps far's grown box: 101 + 1 >= 102.5 - 1); plays 1; reach 5.
PartReach ThreeParts() {
  return PartReach({Cube({0, 0, 0}, 1), Cube({100, 0, 0}, 1), Cube({103.5, 0, 0}, 1)}, {1.0, 1.0, 1.0}, 5.0);
}

TEST(PartReach, WakesPartsWithinReachOfANodeAndTheirNeighbours) {
  PartReach reach = ThreeParts();
  std::vector<Configuration> tree{At({0, 0, 7}, 3)};  // 5 above near's grown box [-2, 2]
  reach.Update(tree);
  EXPECT_TRUE(reach.Awake(0));
  EXPECT_FALSE(reach.Awake(1));
  EXPECT_FALSE(reach.Awake(2));
  tree.push_back(At({92.9, 0, 0}, 3));  // 5.1 short of far's grown box [98, 102]: still asleep
  reach.Update(tree);
  EXPECT_FALSE(reach.Awake(1));
  tree.push_back(At({93.0, 0, 0}, 3));  // exactly 5: awake, and beside-far with it
  reach.Update(tree);
  EXPECT_TRUE(reach.Awake(1));
  EXPECT_TRUE(reach.Awake(2));
  EXPECT_EQ(reach.AwakeCount(), 3u);
  // A shorter span is a new tree: asleep again but for what its nodes reach.
  reach.Update(std::vector<Configuration>{At({0, 0, 8}, 3)});  // 6 from near's grown box
  EXPECT_EQ(reach.AwakeCount(), 0u);
}

TEST(PartReach, WithoutPartsEveryPartIsAwake) {
  const PartReach reach;
  EXPECT_TRUE(reach.Awake(0));
  EXPECT_TRUE(reach.Awake(41));
}

TEST(PartReach, SamplerHoldsAsleepOffsetsAtZero) {
  ConfigSpaceParams p;
  p.bounds_min = Eigen::Vector3d(-10, -10, -10);
  p.bounds_max = Eigen::Vector3d(110, 10, 10);
  p.robot_radius = 1.0;
  p.plays = {1.0, 1.0, 1.0};
  const ConfigSpace space(p);
  for (const ObstacleSampler obstacles : {ObstacleSampler::kUniform, ObstacleSampler::kNeighbourhood}) {
    PlannerOptions o;
    o.obstacle_sampler = obstacles;
    o.goal_bias = 0.0;
    StateSampler sampler(space, o);
    sampler.SetPartReach(ThreeParts());
    const std::vector<Configuration> tree{At({0, 0, 0}, 3)};
    Rng rng(5);
    int near_moved = 0;
    for (int k = 0; k < 200; ++k) {
      const Configuration q = sampler.SampleSpace(rng, tree);
      near_moved += q.offsets[0].norm() > 0.0;
      EXPECT_EQ(q.offsets[1], Eigen::Vector3d::Zero());
      EXPECT_EQ(q.offsets[2], Eigen::Vector3d::Zero());
      EXPECT_LE(q.offsets[0].norm(), 1.0);
    }
    EXPECT_EQ(near_moved, 200);
    // SampleUniform is uniform over the whole space: every part drawn.
    EXPECT_GT(sampler.SampleUniform(rng).offsets[1].norm(), 0.0);
  }
}

}  // namespace
}  // namespace nudge
