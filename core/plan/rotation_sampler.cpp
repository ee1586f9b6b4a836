#include "core/plan/rotation_sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/util/demand.h"

namespace nudge {
namespace {

/// q and -q are the same rotation; unit quaternions compared with a tolerance.
bool SameRotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::abs(a.dot(b)) > 1.0 - 1e-12;
}

/// w >= 0 (and, for w == 0, the first non-zero of x, y, z positive): one sign per rotation.
Eigen::Quaterniond Canonical(Eigen::Quaterniond q) {
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (const double v : c) {
    if (v > 0.0) return q;
    if (v < 0.0) return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
  }
  return q;
}

}  // namespace

const std::array<Eigen::Quaterniond, 24>& AlignedRotationSampler::CubeRotations() {
  static const std::array<Eigen::Quaterniond, 24> kRotations = [] {
    const double h = std::numbers::sqrt2 / 2.0;
    // (w, x, y, z): the identity; quarter turns about x, y, z (both senses); half turns
    // about x, y, z; half turns about the six face diagonals; third turns about the four
    // body diagonals (both senses).
    return std::array<Eigen::Quaterniond, 24>{
        Eigen::Quaterniond(1, 0, 0, 0),
        Eigen::Quaterniond(h, h, 0, 0),     Eigen::Quaterniond(h, -h, 0, 0),
        Eigen::Quaterniond(h, 0, h, 0),     Eigen::Quaterniond(h, 0, -h, 0),
        Eigen::Quaterniond(h, 0, 0, h),     Eigen::Quaterniond(h, 0, 0, -h),
        Eigen::Quaterniond(0, 1, 0, 0),     Eigen::Quaterniond(0, 0, 1, 0),
        Eigen::Quaterniond(0, 0, 0, 1),
        Eigen::Quaterniond(0, h, h, 0),     Eigen::Quaterniond(0, h, -h, 0),
        Eigen::Quaterniond(0, h, 0, h),     Eigen::Quaterniond(0, h, 0, -h),
        Eigen::Quaterniond(0, 0, h, h),     Eigen::Quaterniond(0, 0, h, -h),
        Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5),   Eigen::Quaterniond(0.5, 0.5, 0.5, -0.5),
        Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5),  Eigen::Quaterniond(0.5, 0.5, -0.5, -0.5),
        Eigen::Quaterniond(0.5, -0.5, 0.5, 0.5),  Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5),
        Eigen::Quaterniond(0.5, -0.5, -0.5, 0.5), Eigen::Quaterniond(0.5, -0.5, -0.5, -0.5)};
  }();
  return kRotations;
}

Eigen::Quaterniond AlignedRotationSampler::SmallRotation(const Eigen::Vector3d& v) {
  Eigen::Quaterniond q(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z());
  q.normalize();
  return q;
}

AlignedRotationSampler::AlignedRotationSampler(RotationSampler kind,
                                               std::span<const Eigen::Quaterniond> references,
                                               AlignedRotationSettings settings)
    : kind_(kind), settings_(settings) {
  NUDGE_DEMAND(settings.aligned_fraction >= 0.0 && settings.aligned_fraction <= 1.0 &&
                   settings.exact_fraction >= 0.0 && settings.exact_fraction <= 1.0,
               "AlignedRotationSampler: fractions must be in [0, 1]");
  NUDGE_DEMAND(settings.max_perturbation_deg > 0.0 && std::isfinite(settings.max_perturbation_deg),
               "AlignedRotationSampler: the perturbation radius must be finite and > 0");
  max_perturbation_rad_ = settings.max_perturbation_deg * std::numbers::pi / 180.0;
  if (kind_ == RotationSampler::kUniform) return;
  NUDGE_DEMAND(!references.empty(),
               "AlignedRotationSampler: the aligned sampler needs at least one reference rotation");
  const auto add = [this](Eigen::Quaterniond q) {
    q.normalize();
    q = Canonical(q);
    bool seen = false;
    for (const Eigen::Quaterniond& a : aligned_) seen = seen || SameRotation(a, q);
    if (!seen) aligned_.push_back(q);
  };
  for (const Eigen::Quaterniond& r : references) {
    NUDGE_DEMAND(std::abs(r.norm() - 1.0) <= 1e-9,
                 "AlignedRotationSampler: a reference rotation is not a unit quaternion");
    for (const Eigen::Quaterniond& c : CubeRotations()) add(c * r);
  }
  // Then the quarter turns about the robot's own axes at the first references: nothing new
  // for a reference that is a cube rotation (the identity included).
  for (std::size_t i = 0; i < std::min(settings.own_axes_references, references.size()); ++i)
    for (const Eigen::Quaterniond& c : CubeRotations()) add(references[i] * c);
}

Eigen::Quaterniond AlignedRotationSampler::Sample(Rng& rng) const {
  if (kind_ == RotationSampler::kUniform) return rng.UniformRotation();
  if (!(rng.Uniform01() < settings_.aligned_fraction)) return rng.UniformRotation();
  const Eigen::Quaterniond& base = aligned_[rng.UniformIndex(aligned_.size())];
  if (rng.Uniform01() < settings_.exact_fraction) return base;
  // The rotation vector uniform in the ball, its coordinates drawn in order x, y, z.
  Eigen::Vector3d v;
  for (;;) {
    const double x = 2.0 * rng.Uniform01() - 1.0;
    const double y = 2.0 * rng.Uniform01() - 1.0;
    const double z = 2.0 * rng.Uniform01() - 1.0;
    if (x * x + y * y + z * z <= 1.0) {
      v = Eigen::Vector3d(x, y, z) * max_perturbation_rad_;
      break;
    }
  }
  // World-frame perturbation: the aligned rotation turned a little about the world axes.
  Eigen::Quaterniond q = SmallRotation(v) * base;
  q.normalize();
  return q;
}

}  // namespace nudge
