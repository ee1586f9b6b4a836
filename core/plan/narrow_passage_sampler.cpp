#include "core/plan/narrow_passage_sampler.h"

#include <cmath>

#include "core/plan/rotation_sampler.h"

namespace nudge {

NarrowPassageSampler::NarrowPassageSampler(const ConfigSpace& space, NarrowSampler kind)
    : space_(space), kind_(kind) {}

bool NarrowPassageSampler::Blocked(CollisionChecker& checker, const Configuration& q,
                                   std::uint64_t& checks) const {
  ++checks;
  // Without active parts every contact is a passive one, and InCollision stops at the first.
  if (space_.PartCount() == 0) return checker.InCollision(q);
  // Passive parts do not depend on the offsets: the query stops at the first passive contact.
  return checker.TouchesPassive(q);
}

Configuration NarrowPassageSampler::Perturbed(Rng& rng, const Configuration& q) const {
  const double radius = space_.RobotRadius() > 0.0 ? space_.RobotRadius() : 1.0;
  Configuration p = q;
  p.robot.position += rng.UniformInBall(kReach * radius);
  const Eigen::Vector3d v = rng.UniformInBall(kReach);
  const double angle = v.norm();
  if (angle > 0.0)
    p.robot.rotation =
        (q.robot.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle))).normalized();
  return space_.Clamp(p);
}

Configuration NarrowPassageSampler::Sample(Rng& rng, StateSampler& base,
                                           std::span<const Configuration> tree,
                                           CollisionChecker& checker,
                                           std::uint64_t& checks) const {
  if (kind_ == NarrowSampler::kOff || !(rng.Uniform01() < kShare)) return base.SampleSpace(rng, tree);
  Configuration q1;
  for (int t = 0; t < kTries; ++t) {
    q1 = base.SampleSpace(rng, tree);
    const Configuration q2 = Perturbed(rng, q1);
    const bool blocked1 = Blocked(checker, q1, checks);
    if (kind_ == NarrowSampler::kGaussian) {
      const bool blocked2 = Blocked(checker, q2, checks);
      if (blocked1 != blocked2) return blocked1 ? q2 : q1;
      continue;
    }
    if (!blocked1 || !Blocked(checker, q2, checks)) continue;
    Configuration mid = q1;
    mid.robot = space_.Interpolate(q1, q2, 0.5).robot;
    if (!Blocked(checker, mid, checks)) return mid;
  }
  return q1;
}

}  // namespace nudge
