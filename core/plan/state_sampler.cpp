#include "core/plan/state_sampler.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/demand.h"

namespace nudge {
namespace {

// The interval [lo, hi] of the tree widened by the margin and cut to [limit_lo, limit_hi].
void Enlarge(double lo, double hi, double limit_lo, double limit_hi,
             const NeighbourhoodSettings& s, double& out_lo, double& out_hi) {
  const double margin = std::max(s.enlarge * (hi - lo), s.min_margin * (limit_hi - limit_lo));
  out_lo = std::clamp(lo - margin, limit_lo, limit_hi);
  out_hi = std::clamp(hi + margin, limit_lo, limit_hi);
  if (out_lo > out_hi) std::swap(out_lo, out_hi);  // only if the tree left the limits
}

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

}  // namespace

StateSampler::StateSampler(const ConfigSpace& space, const PlannerOptions& options,
                           NeighbourhoodSettings neighbourhood,
                           std::span<const Eigen::Quaterniond> reference_rotations,
                           std::size_t own_axes_references)
    : space_(space),
      goal_bias_(options.goal_bias),
      robot_sampler_(options.robot_sampler),
      obstacle_sampler_(options.obstacle_sampler),
      neighbourhood_(neighbourhood),
      rotations_(options.rotation_sampler,
                 reference_rotations.empty() ? std::span<const Eigen::Quaterniond>(&kIdentity, 1)
                                             : reference_rotations,
                 AlignedRotationSettings{.own_axes_references = own_axes_references}) {
  NUDGE_DEMAND(goal_bias_ >= 0.0 && goal_bias_ <= 1.0,
               "StateSampler: goal_bias must be in [0, 1], got " + std::to_string(goal_bias_));
  NUDGE_DEMAND(neighbourhood_.enlarge >= 0.0 && neighbourhood_.min_margin > 0.0 &&
                   std::isfinite(neighbourhood_.enlarge) && std::isfinite(neighbourhood_.min_margin),
               "StateSampler: neighbourhood needs enlarge >= 0 and min_margin > 0");
}

bool StateSampler::UsesTree() const {
  return robot_sampler_ == RobotSampler::kNeighbourhood ||
         (obstacle_sampler_ == ObstacleSampler::kNeighbourhood && space_.PartCount() > 0);
}

void StateSampler::UpdateTreeBox(std::span<const Configuration> tree) {
  NUDGE_DEMAND(!tree.empty(), "StateSampler: the neighbourhood sampler needs a non-empty tree");
  const std::size_t parts = space_.PartCount();
  if (tree.size() < seen_ || seen_ == 0) {
    seen_ = 0;
    tree_position_min_ = tree_position_max_ = tree[0].robot.position;
    tree_offset_min_.assign(parts, Eigen::Vector3d::Zero());
    tree_offset_max_.assign(parts, Eigen::Vector3d::Zero());
    NUDGE_DEMAND(tree[0].offsets.size() == parts,
                 "StateSampler: tree node with " + std::to_string(tree[0].offsets.size()) +
                     " offsets, the space has " + std::to_string(parts));
    for (std::size_t i = 0; i < parts; ++i) tree_offset_min_[i] = tree_offset_max_[i] = tree[0].offsets[i];
  }
  for (std::size_t n = seen_; n < tree.size(); ++n) {
    const Configuration& q = tree[n];
    NUDGE_DEMAND(q.offsets.size() == parts,
                 "StateSampler: tree node with " + std::to_string(q.offsets.size()) +
                     " offsets, the space has " + std::to_string(parts));
    tree_position_min_ = tree_position_min_.cwiseMin(q.robot.position);
    tree_position_max_ = tree_position_max_.cwiseMax(q.robot.position);
    for (std::size_t i = 0; i < parts; ++i) {
      tree_offset_min_[i] = tree_offset_min_[i].cwiseMin(q.offsets[i]);
      tree_offset_max_[i] = tree_offset_max_[i].cwiseMax(q.offsets[i]);
    }
  }
  seen_ = tree.size();
}

NeighbourhoodBox StateSampler::Neighbourhood(std::span<const Configuration> tree) {
  UpdateTreeBox(tree);
  NeighbourhoodBox box;
  for (int a = 0; a < 3; ++a)
    Enlarge(tree_position_min_[a], tree_position_max_[a], space_.BoundsMin()[a],
            space_.BoundsMax()[a], neighbourhood_, box.position_min[a], box.position_max[a]);
  const std::size_t parts = space_.PartCount();
  box.offset_min.resize(parts);
  box.offset_max.resize(parts);
  for (std::size_t i = 0; i < parts; ++i) {
    const double play = space_.Play(i);
    for (int a = 0; a < 3; ++a)
      Enlarge(tree_offset_min_[i][a], tree_offset_max_[i][a], -play, play, neighbourhood_,
              box.offset_min[i][a], box.offset_max[i][a]);
  }
  return box;
}

Configuration StateSampler::Sample(Rng& rng, std::span<const Configuration> tree,
                                   const Configuration& goal) {
  if (rng.Uniform01() < goal_bias_) return goal;
  return SampleSpace(rng, tree);
}

Configuration StateSampler::SampleSpace(Rng& rng, std::span<const Configuration> tree) {
  reach_.Update(tree);
  if (!UsesTree()) return SampleWhole(rng, /*configured_rotation=*/true, /*only_awake=*/true);
  const NeighbourhoodBox box = Neighbourhood(tree);
  Configuration q;
  const bool robot_local = robot_sampler_ == RobotSampler::kNeighbourhood;
  const Eigen::Vector3d& lo = robot_local ? box.position_min : space_.BoundsMin();
  const Eigen::Vector3d& hi = robot_local ? box.position_max : space_.BoundsMax();
  for (int a = 0; a < 3; ++a) q.robot.position[a] = rng.Uniform(lo[a], hi[a]);
  q.robot.rotation = rotations_.Sample(rng);
  q.offsets.assign(space_.PartCount(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < q.offsets.size(); ++i) {
    const double play = space_.Play(i);
    if (!reach_.Awake(i)) continue;  // asleep: offset zero, no draw
    if (obstacle_sampler_ == ObstacleSampler::kUniform) {
      q.offsets[i] = rng.UniformInBall(play);
      continue;
    }
    // Uniform in box ∩ ball by rejection. The box holds every node's offset (inside the
    // ball) widened by at least min_margin * 2 play, so the intersection has a volume
    // bounded below and the loop ends with probability 1.
    // A box that misses the ball means tree nodes outside their balls: an invariant broken.
    for (int attempt = 0;; ++attempt) {
      NUDGE_DEMAND(attempt < 1000000,
                   "StateSampler: offset neighbourhood misses the ball of offset " + std::to_string(i) +
                       " (tree nodes outside their balls?)");
      Eigen::Vector3d o;
      for (int a = 0; a < 3; ++a) o[a] = rng.Uniform(box.offset_min[i][a], box.offset_max[i][a]);
      if (o.norm() <= play) {
        q.offsets[i] = o;
        break;
      }
    }
  }
  return q;
}

Configuration StateSampler::SampleUniform(Rng& rng) const { return SampleWhole(rng, false, false); }

Configuration StateSampler::SampleWhole(Rng& rng, bool configured_rotation, bool only_awake) const {
  Configuration q;
  for (int a = 0; a < 3; ++a)
    q.robot.position[a] = rng.Uniform(space_.BoundsMin()[a], space_.BoundsMax()[a]);
  q.robot.rotation = configured_rotation ? rotations_.Sample(rng) : rng.UniformRotation();
  q.offsets.assign(space_.PartCount(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < q.offsets.size(); ++i)
    if (!only_awake || reach_.Awake(i)) q.offsets[i] = rng.UniformInBall(space_.Play(i));
  return q;
}

}  // namespace nudge
