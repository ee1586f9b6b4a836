// OMPL RRTConnect + FCL on a nudge scene (see tools/bench/ompl_rrt_connect.h).

#include "tools/bench/ompl_rrt_connect.h"

#include <chrono>
#include <cmath>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "core/util/demand.h"

namespace nudge::bench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using FclModel = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<FclModel> BuildModel(const TriangleMesh& mesh) {
  auto model = std::make_shared<FclModel>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

fcl::Transform3d ToFcl(const Pose& pose) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = pose.rotation.normalized().toRotationMatrix();
  X.translation() = pose.position;
  return X;
}

Pose FromState(const ob::State* state) {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  Pose p;
  p.position = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
  const auto& r = s->rotation();
  p.rotation = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized();
  return p;
}

void ToState(const Pose& pose, ob::State* state) {
  auto* s = state->as<ob::SE3StateSpace::StateType>();
  s->setXYZ(pose.position.x(), pose.position.y(), pose.position.z());
  const Eigen::Quaterniond q = pose.rotation.normalized();
  auto& r = s->rotation();
  r.w = q.w();
  r.x = q.x();
  r.y = q.y();
  r.z = q.z();
}

/// The rotation exp(v / 2) of a rotation vector v (axis * angle).
Eigen::Quaterniond FromRotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

/// Uniform SE(3) sampling from its own, explicitly seeded ompl::RNG (the planner's only
/// random source), so each run is reproducible from its seed. Near and Gaussian sampling
/// (not used by RRTConnect) perturb the position per axis and the rotation by a rotation
/// vector, uniform in a ball of radius `distance` / Gaussian with `stdDev` per component,
/// positions clamped to the bounds.
class SeededSe3Sampler : public ob::StateSampler {
 public:
  SeededSe3Sampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
    bounds_ = space->as<ob::SE3StateSpace>()->getBounds();
  }

  void sampleUniform(ob::State* state) override {
    auto* s = state->as<ob::SE3StateSpace::StateType>();
    s->setXYZ(rng_.uniformReal(bounds_.low[0], bounds_.high[0]), rng_.uniformReal(bounds_.low[1], bounds_.high[1]),
              rng_.uniformReal(bounds_.low[2], bounds_.high[2]));
    double q[4];  // x, y, z, w
    rng_.quaternion(q);
    auto& r = s->rotation();
    r.x = q[0];
    r.y = q[1];
    r.z = q[2];
    r.w = q[3];
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const Pose centre = FromState(near);
    Pose p;
    for (int i = 0; i < 3; ++i)
      p.position[i] = Clamp(i, rng_.uniformReal(centre.position[i] - distance, centre.position[i] + distance));
    Eigen::Vector3d v;
    do {
      v = Eigen::Vector3d(rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1));
    } while (v.squaredNorm() > 1.0);
    p.rotation = (centre.rotation * FromRotationVector(distance * v)).normalized();
    ToState(p, state);
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    const Pose centre = FromState(mean);
    Pose p;
    for (int i = 0; i < 3; ++i) p.position[i] = Clamp(i, rng_.gaussian(centre.position[i], stdDev));
    const Eigen::Vector3d v(rng_.gaussian(0, stdDev), rng_.gaussian(0, stdDev), rng_.gaussian(0, stdDev));
    p.rotation = (centre.rotation * FromRotationVector(v)).normalized();
    ToState(p, state);
  }

 private:
  double Clamp(int axis, double x) const { return std::min(std::max(x, bounds_.low[axis]), bounds_.high[axis]); }
  ob::RealVectorBounds bounds_{3};
};

}  // namespace

struct OmplRrtConnect::Impl {
  const Scene* scene = nullptr;
  std::optional<double> range;
  std::shared_ptr<FclModel> robot;
  std::vector<fcl::CollisionObjectd> parts;  // at their poses
  std::shared_ptr<ob::SE3StateSpace> space;
  ob::SpaceInformationPtr si;
  std::uint64_t validity_checks = 0;

  bool Valid(const ob::State* state) {
    ++validity_checks;
    const fcl::Transform3d X = ToFcl(FromState(state));
    for (const fcl::CollisionObjectd& part : parts) {
      const fcl::CollisionRequestd request(1, false);
      fcl::CollisionResultd result;
      fcl::collide(robot.get(), X, part.collisionGeometry().get(), part.getTransform(), request, result);
      if (result.isCollision()) return false;
    }
    return true;
  }
};

OmplRrtConnect::OmplRrtConnect(const Scene& scene, std::optional<double> resolution,
                               std::optional<double> range)
    : impl_(std::make_unique<Impl>()) {
  NUDGE_DEMAND(!resolution || *resolution > 0.0, "OmplRrtConnect: resolution must be positive");
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  Impl& m = *impl_;
  m.scene = &scene;
  m.range = range;
  m.robot = BuildModel(scene.robot.mesh);
  for (const Part& part : scene.parts) {
    if (part.mesh.Empty()) continue;
    m.parts.emplace_back(BuildModel(part.mesh), ToFcl(part.pose));
  }

  m.space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, scene.bounds.min[i]);
    bounds.setHigh(i, scene.bounds.max[i]);
  }
  m.space->setBounds(bounds);
  const double diagonal = (scene.bounds.max - scene.bounds.min).norm();
  const double radius = scene.robot.BoundingRadius();
  if (resolution) {
    m.space->getSubspace(0)->setLongestValidSegmentFraction(std::min(*resolution / diagonal, 0.5));
    m.space->getSubspace(1)->setLongestValidSegmentFraction(
        radius > 0 ? std::min(*resolution / (M_PI * radius), 0.5) : 0.5);
  }
  resolution_.position_fraction = m.space->getSubspace(0)->getLongestValidSegmentFraction();
  resolution_.rotation_fraction = m.space->getSubspace(1)->getLongestValidSegmentFraction();

  m.si = std::make_shared<ob::SpaceInformation>(m.space);
  Impl* impl = impl_.get();
  m.si->setStateValidityChecker([impl](const ob::State* s) { return impl->Valid(s); });
  m.si->setup();
  resolution_.position_segment = m.space->getSubspace(0)->getLongestValidSegmentLength();
  resolution_.rotation_segment = m.space->getSubspace(1)->getLongestValidSegmentLength();
  resolution_.range = range.value_or(0.2 * m.space->getMaximumExtent());
}

OmplRrtConnect::~OmplRrtConnect() = default;

OmplRunResult OmplRrtConnect::Solve(std::uint64_t seed, double time_limit_s) {
  Impl& m = *impl_;
  std::uint_fast32_t seed32 = static_cast<std::uint_fast32_t>((seed ^ (seed >> 32)) & 0xffffffffu);
  if (seed32 == 0) seed32 = 1;
  m.space->setStateSamplerAllocator(
      [seed32](const ob::StateSpace* s) { return std::make_shared<SeededSe3Sampler>(s, seed32); });

  auto pdef = std::make_shared<ob::ProblemDefinition>(m.si);
  ob::ScopedState<ob::SE3StateSpace> start(m.space), goal(m.space);
  ToState(m.scene->robot.start, start.get());
  ToState(m.scene->robot.goal, goal.get());
  pdef->setStartAndGoalStates(start, goal);

  auto planner = std::make_shared<og::RRTConnect>(m.si);
  planner->setProblemDefinition(pdef);
  planner->setRange(resolution_.range);
  m.validity_checks = 0;
  m.si->getMotionValidator()->resetMotionCounter();

  OmplRunResult out;
  const auto t0 = std::chrono::steady_clock::now();
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(time_limit_s));
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  out.validity_checks = m.validity_checks;
  out.motion_checks =
      m.si->getMotionValidator()->getValidMotionCount() + m.si->getMotionValidator()->getInvalidMotionCount();
  if (out.solved) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i) out.path.push_back(FromState(path->getState(i)));
  }
  return out;
}

}  // namespace nudge::bench
