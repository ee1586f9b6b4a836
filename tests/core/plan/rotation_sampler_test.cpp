// Tests of core/plan/rotation_sampler.h: the 24 cube rotations against their definition (signed
// permutation matrices of determinant 1, a group), the aligned set's size for hand-counted
// references, the mixture's frequencies (binomial bounds, fixed seed), the perturbation's
// size, the small-rotation map against Eigen's angle-axis, determinism and the uniform
// setting's stream.

#include "core/plan/rotation_sampler.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/space/config_space.h"

namespace nudge {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Quaterniond AboutZ(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDeg, Eigen::Vector3d::UnitZ()));
}

/// The angle from q to the nearest rotation of `set`.
double AngleToSet(const Eigen::Quaterniond& q, const std::vector<Eigen::Quaterniond>& set) {
  double best = 10.0;
  for (const Eigen::Quaterniond& a : set) best = std::min(best, ConfigSpace::RotationAngle(q, a));
  return best;
}

TEST(RotationSamplerTest, TheCubeRotationsAreTheSignedPermutationsOfDeterminantOne) {
  const auto& cube = AlignedRotationSampler::CubeRotations();
  EXPECT_EQ(cube[0].coeffs(), Eigen::Quaterniond::Identity().coeffs());
  for (std::size_t i = 0; i < cube.size(); ++i) {
    EXPECT_NEAR(cube[i].norm(), 1.0, 1e-15) << i;
    EXPECT_GE(cube[i].w(), 0.0) << i;
    const Eigen::Matrix3d m = cube[i].toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const double v = std::abs(m(r, c));
        EXPECT_TRUE(v < 1e-12 || std::abs(v - 1.0) < 1e-12) << i << ": entry " << r << c << " = " << m(r, c);
      }
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GT(ConfigSpace::RotationAngle(cube[i], cube[j]), 1.0) << i << " repeats " << j;
  }
  // A group: every product is again one of them (there are 24 signed permutation matrices
  // of determinant 1, so these are all of them).
  for (const auto& a : cube)
    for (const auto& b : cube) {
      double nearest = 10.0;
      for (const auto& c : cube) nearest = std::min(nearest, ConfigSpace::RotationAngle(a * b, c));
      EXPECT_LT(nearest, 1e-7);
    }
}

TEST(RotationSamplerTest, TheAlignedSetHasOneRotationPerCubeRotationAndDistinctReference) {
  const std::vector<Eigen::Quaterniond> identity{Eigen::Quaterniond::Identity()};
  EXPECT_EQ(AlignedRotationSampler(RotationSampler::kAligned, identity).AlignedSet().size(), 24u);
  // A reference that is itself a cube rotation (and -q of one) adds nothing.
  const std::vector<Eigen::Quaterniond> quarter{Eigen::Quaterniond::Identity(), AboutZ(90),
                                                Eigen::Quaterniond(-1, 0, 0, 0)};
  EXPECT_EQ(AlignedRotationSampler(RotationSampler::kAligned, quarter).AlignedSet().size(), 24u);
  // 45 deg about z is not: a second coset of 24.
  const std::vector<Eigen::Quaterniond> eighth{Eigen::Quaterniond::Identity(), AboutZ(45)};
  const AlignedRotationSampler two(RotationSampler::kAligned, eighth);
  ASSERT_EQ(two.AlignedSet().size(), 48u);
  // C R, not R C: 90 deg about the world x axis after the 45 deg turn about z.
  const Eigen::Quaterniond world_x =
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX())) * AboutZ(45);
  EXPECT_LT(AngleToSet(world_x, two.AlignedSet()), 1e-9);
  EXPECT_EQ(AlignedRotationSampler(RotationSampler::kUniform, {}).AlignedSet().size(), 0u);
}

// AlignedRotationSettings::own_axes_references: the first references also give R C, the
// quarter turns about the robot's own axes (an assembly at an angle in the world, the robot
// mounted along it), after every C R; nothing new for a cube rotation.
TEST(RotationSamplerTest, OwnAxesReferencesAddTheTurnsAboutTheRobotsAxes) {
  const std::vector<Eigen::Quaterniond> eighth{AboutZ(45), Eigen::Quaterniond::Identity()};
  const Eigen::Quaterniond own_x =
      AboutZ(45) * Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
  const AlignedRotationSampler world_only(RotationSampler::kAligned, eighth);
  ASSERT_EQ(world_only.AlignedSet().size(), 48u);
  EXPECT_GT(AngleToSet(own_x, world_only.AlignedSet()), 0.1);
  const AlignedRotationSampler own(RotationSampler::kAligned, eighth, AlignedRotationSettings{.own_axes_references = 1});
  EXPECT_EQ(own.AlignedSet().size(), 64u) << "Rz(45) C adds the 16 of its 24 that are neither C nor C Rz(45)";
  EXPECT_LT(AngleToSet(own_x, own.AlignedSet()), 1e-9);
  for (std::size_t i = 0; i < world_only.AlignedSet().size(); ++i)
    EXPECT_LT(AngleToSet(world_only.AlignedSet()[i], own.AlignedSet()), 1e-12) << "C R kept, first";
  // The identity's own turns are the world's.
  const std::vector<Eigen::Quaterniond> identity{Eigen::Quaterniond::Identity()};
  EXPECT_EQ(AlignedRotationSampler(RotationSampler::kAligned, identity, AlignedRotationSettings{.own_axes_references = 1})
                .AlignedSet()
                .size(),
            24u);
}

TEST(RotationSamplerTest, SmallRotationHasTheDocumentedAxisAndAngle) {
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(0, 0, 0.05),
                                   Eigen::Vector3d(-0.4, 0.1, 0.2)}) {
    const Eigen::Quaterniond q = AlignedRotationSampler::SmallRotation(v);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const Eigen::AngleAxisd expected(2.0 * std::atan(v.norm() / 2.0), v.normalized());
    EXPECT_LT(ConfigSpace::RotationAngle(q, Eigen::Quaterniond(expected)), 1e-12);
    EXPECT_NEAR(ConfigSpace::RotationAngle(q, Eigen::Quaterniond::Identity()), v.norm(),
                std::pow(v.norm(), 3) / 12.0 + 1e-15);
  }
  EXPECT_EQ(AlignedRotationSampler::SmallRotation(Eigen::Vector3d::Zero()).coeffs(),
            Eigen::Quaterniond::Identity().coeffs());
}

// With references {I, Rz(45)} (48 aligned rotations): half the draws within 3 deg of the
// set, a quarter exactly on it, each aligned rotation about equally often, and the rest
// spread over SO(3) (uniform draws fall within 3 deg of the set with probability
// 48 * (3 deg)^3 * ... < 0.2 %: counted in the bounds below).
TEST(RotationSamplerTest, TheMixtureHasTheDocumentedFrequencies) {
  const std::vector<Eigen::Quaterniond> refs{Eigen::Quaterniond::Identity(), AboutZ(45)};
  const AlignedRotationSampler sampler(RotationSampler::kAligned, refs);
  const auto& set = sampler.AlignedSet();
  Rng rng(7);
  const int n = 20000;
  int exact = 0, near = 0;
  std::vector<int> per(set.size(), 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond q = sampler.Sample(rng);
    ASSERT_NEAR(q.norm(), 1.0, 1e-12);
    double best = 10.0;
    std::size_t which = 0;
    for (std::size_t k = 0; k < set.size(); ++k) {
      const double a = ConfigSpace::RotationAngle(q, set[k]);
      if (a < best) best = a, which = k;
    }
    if (best < 1e-12) ++exact;
    if (best <= 3.0 * kDeg + 1e-12) {
      ++near;
      ++per[which];
    }
  }
  // Binomial(20000, p): sd = sqrt(n p (1 - p)) <= 71; bounds at about 5 sd.
  EXPECT_NEAR(exact, n / 4, 330);
  EXPECT_GE(near, n / 2 - 360);
  EXPECT_LE(near, n / 2 + 360 + n / 500);
  // Each aligned rotation: about n / 2 / 48 = 208 (sd 14); bounds at about 5 sd.
  for (std::size_t k = 0; k < per.size(); ++k) EXPECT_NEAR(per[k], n / 96, 75) << k;
}

TEST(RotationSamplerTest, UniformIsTheRngsOwnStreamAndAlignedIsDeterministic) {
  const std::vector<Eigen::Quaterniond> refs{AboutZ(30)};
  const AlignedRotationSampler uniform(RotationSampler::kUniform, refs);
  Rng a(3), b(3);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(uniform.Sample(a).coeffs(), b.UniformRotation().coeffs());
  const AlignedRotationSampler aligned(RotationSampler::kAligned, refs);
  Rng c(11), d(11);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(aligned.Sample(c).coeffs(), aligned.Sample(d).coeffs());
}

TEST(RotationSamplerDeathTest, TheAlignedSamplerNeedsAReference) {
  EXPECT_DEATH(AlignedRotationSampler(RotationSampler::kAligned, {}), "reference");
  const std::vector<Eigen::Quaterniond> refs{Eigen::Quaterniond::Identity()};
  AlignedRotationSettings bad;
  bad.aligned_fraction = 1.5;
  EXPECT_DEATH(AlignedRotationSampler(RotationSampler::kAligned, refs, bad), "fractions");
}

}  // namespace
}  // namespace nudge
