// OMPL RRTConnect + FCL on a nudge scene (see tools/bench/ompl_rrt_connect.h).

#include "tools/bench/ompl_rrt_connect.h"

#include <algorithm>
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
#include <ompl/base/spaces/RealVectorStateSpace.h>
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
using Se3State = ob::SE3StateSpace::StateType;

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

Pose FromState(const Se3State* s) {
  Pose p;
  p.position = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
  const auto& r = s->rotation();
  p.rotation = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized();
  return p;
}

void ToState(const Pose& pose, Se3State* s) {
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
    auto* s = state->as<Se3State>();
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
    const Pose centre = FromState(near->as<Se3State>());
    Pose p;
    for (int i = 0; i < 3; ++i)
      p.position[i] = Clamp(i, rng_.uniformReal(centre.position[i] - distance, centre.position[i] + distance));
    Eigen::Vector3d v;
    do {
      v = Eigen::Vector3d(rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1), rng_.uniformReal(-1, 1));
    } while (v.squaredNorm() > 1.0);
    p.rotation = (centre.rotation * FromRotationVector(distance * v)).normalized();
    ToState(p, state->as<Se3State>());
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    const Pose centre = FromState(mean->as<Se3State>());
    Pose p;
    for (int i = 0; i < 3; ++i) p.position[i] = Clamp(i, rng_.gaussian(centre.position[i], stdDev));
    const Eigen::Vector3d v(rng_.gaussian(0, stdDev), rng_.gaussian(0, stdDev), rng_.gaussian(0, stdDev));
    p.rotation = (centre.rotation * FromRotationVector(v)).normalized();
    ToState(p, state->as<Se3State>());
  }

 private:
  double Clamp(int axis, double x) const { return std::min(std::max(x, bounds_.low[axis]), bounds_.high[axis]); }
  ob::RealVectorBounds bounds_{3};
};

/// An active part's offset (R^3 with box bounds [-play, play]^3) from its own seeded RNG:
/// uniform in the box, near: uniform in the cube of half-side `distance` about `near`,
/// Gaussian: `stdDev` per axis; both clamped to the box.
class SeededBoxSampler : public ob::StateSampler {
 public:
  SeededBoxSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
    bounds_ = space->as<ob::RealVectorStateSpace>()->getBounds();
  }

  void sampleUniform(ob::State* state) override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 3; ++i) v[i] = rng_.uniformReal(bounds_.low[i], bounds_.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 3; ++i) v[i] = Clamp(i, rng_.uniformReal(c[i] - distance, c[i] + distance));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 3; ++i) v[i] = Clamp(i, rng_.gaussian(c[i], stdDev));
  }

 private:
  double Clamp(int axis, double x) const { return std::min(std::max(x, bounds_.low[axis]), bounds_.high[axis]); }
  ob::RealVectorBounds bounds_{3};
};

/// The seed of component `component` (0: the robot) of a run with 32-bit seed `seed`: distinct
/// per component, never 0.
std::uint_fast32_t ComponentSeed(std::uint_fast32_t seed, std::size_t component) {
  const std::uint_fast32_t s = (seed ^ static_cast<std::uint_fast32_t>(0x9e3779b9u * component)) & 0xffffffffu;
  return s == 0 ? 1 : s;
}

struct ActiveObstacle {
  std::shared_ptr<FclModel> model;
  fcl::Transform3d pose;  ///< at offset 0
  double play = 0.0;
};

}  // namespace

struct OmplRrtConnect::Impl {
  const Scene* scene = nullptr;
  std::optional<double> range;
  std::shared_ptr<FclModel> robot;
  std::vector<fcl::CollisionObjectd> parts;  // the passive ones (all when there are no active ones), at their poses
  std::vector<ActiveObstacle> active;        // Scene::ActivePartIndices() order
  std::shared_ptr<ob::SE3StateSpace> se3;    // the robot's space
  ob::StateSpacePtr space;                   // se3, or the compound SE3 x (R^3)^k
  ob::SpaceInformationPtr si;
  std::uint64_t validity_checks = 0;

  Se3State* Robot(ob::State* state) const {
    return active.empty() ? state->as<Se3State>() : state->as<ob::CompoundState>()->as<Se3State>(0);
  }
  const Se3State* Robot(const ob::State* state) const {
    return active.empty() ? state->as<Se3State>() : state->as<ob::CompoundState>()->as<Se3State>(0);
  }
  /// The offset of active part k (0-based) in a compound state.
  static Eigen::Vector3d Offset(const ob::State* state, std::size_t k) {
    const double* v = state->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(k + 1)->values;
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  bool Touches(const fcl::Transform3d& X, const fcl::CollisionGeometryd* part, const fcl::Transform3d& at) const {
    const fcl::CollisionRequestd request(1, false);
    fcl::CollisionResultd result;
    fcl::collide(robot.get(), X, part, at, request, result);
    return result.isCollision();
  }

  bool Valid(const ob::State* state) {
    ++validity_checks;
    for (std::size_t k = 0; k < active.size(); ++k)
      if (Offset(state, k).norm() > active[k].play) return false;
    const fcl::Transform3d X = ToFcl(FromState(Robot(state)));
    for (const fcl::CollisionObjectd& part : parts)
      if (Touches(X, part.collisionGeometry().get(), part.getTransform())) return false;
    for (std::size_t k = 0; k < active.size(); ++k) {
      fcl::Transform3d at = active[k].pose;
      at.translation() += Offset(state, k);
      if (Touches(X, active[k].model.get(), at)) return false;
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
  const std::vector<std::size_t> active = scene.ActivePartIndices();
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& part = scene.parts[i];
    if (part.mesh.Empty() || std::find(active.begin(), active.end(), i) != active.end()) continue;
    m.parts.emplace_back(BuildModel(part.mesh), ToFcl(part.pose));
  }
  for (const std::size_t i : active) {
    NUDGE_DEMAND(!scene.parts[i].mesh.Empty(), "OmplRrtConnect: active part '" + scene.parts[i].name + "' has no mesh");
    m.active.push_back({BuildModel(scene.parts[i].mesh), ToFcl(scene.parts[i].pose), scene.parts[i].play});
  }

  m.se3 = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, scene.bounds.min[i]);
    bounds.setHigh(i, scene.bounds.max[i]);
  }
  m.se3->setBounds(bounds);
  const double diagonal = (scene.bounds.max - scene.bounds.min).norm();
  const double radius = scene.robot.BoundingRadius();
  if (resolution) {
    m.se3->getSubspace(0)->setLongestValidSegmentFraction(std::min(*resolution / diagonal, 0.5));
    m.se3->getSubspace(1)->setLongestValidSegmentFraction(
        radius > 0 ? std::min(*resolution / (M_PI * radius), 0.5) : 0.5);
  }
  resolution_.position_fraction = m.se3->getSubspace(0)->getLongestValidSegmentFraction();
  resolution_.rotation_fraction = m.se3->getSubspace(1)->getLongestValidSegmentFraction();
  m.space = m.se3;
  if (!m.active.empty()) {
    auto compound = std::make_shared<ob::CompoundStateSpace>();
    compound->addSubspace(m.se3, 1.0);
    for (const ActiveObstacle& a : m.active) {
      auto offset = std::make_shared<ob::RealVectorStateSpace>(3);
      offset->setBounds(-a.play, a.play);
      if (resolution) offset->setLongestValidSegmentFraction(std::min(*resolution / (2.0 * std::sqrt(3.0) * a.play), 0.5));
      compound->addSubspace(offset, 1.0);
    }
    compound->lock();
    m.space = compound;
  }

  m.si = std::make_shared<ob::SpaceInformation>(m.space);
  Impl* impl = impl_.get();
  m.si->setStateValidityChecker([impl](const ob::State* s) { return impl->Valid(s); });
  m.si->setup();
  resolution_.position_segment = m.se3->getSubspace(0)->getLongestValidSegmentLength();
  resolution_.rotation_segment = m.se3->getSubspace(1)->getLongestValidSegmentLength();
  resolution_.range = range.value_or(0.2 * m.space->getMaximumExtent());
}

OmplRrtConnect::~OmplRrtConnect() = default;

bool OmplRrtConnect::IsValid(const Pose& robot, const std::vector<Eigen::Vector3d>& offsets) const {
  Impl& m = *impl_;
  NUDGE_DEMAND(offsets.size() == m.active.size(), "OmplRrtConnect::IsValid: wrong offset count");
  ob::ScopedState<> s(m.space);
  ToState(robot, m.Robot(s.get()));
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    double* v = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(k + 1)->values;
    for (int i = 0; i < 3; ++i) v[i] = offsets[k][i];
  }
  const std::uint64_t checks = m.validity_checks;
  const bool valid = m.Valid(s.get());
  m.validity_checks = checks;
  return valid;
}

OmplRunResult OmplRrtConnect::Solve(std::uint64_t seed, double time_limit_s, const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  std::uint_fast32_t seed32 = static_cast<std::uint_fast32_t>((seed ^ (seed >> 32)) & 0xffffffffu);
  if (seed32 == 0) seed32 = 1;
  if (m.active.empty()) {
    m.space->setStateSamplerAllocator(
        [seed32](const ob::StateSpace* s) { return std::make_shared<SeededSe3Sampler>(s, seed32); });
  } else {
    m.space->setStateSamplerAllocator([seed32](const ob::StateSpace* s) {
      const auto* compound = s->as<ob::CompoundStateSpace>();
      auto sampler = std::make_shared<ob::CompoundStateSampler>(s);
      for (unsigned int c = 0; c < compound->getSubspaceCount(); ++c) {
        const ob::StateSpace* sub = compound->getSubspace(c).get();
        const std::uint_fast32_t seed_c = ComponentSeed(seed32, c);
        if (c == 0)
          sampler->addSampler(std::make_shared<SeededSe3Sampler>(sub, seed_c), 1.0);
        else
          sampler->addSampler(std::make_shared<SeededBoxSampler>(sub, seed_c), 1.0);
      }
      return sampler;
    });
  }

  auto pdef = std::make_shared<ob::ProblemDefinition>(m.si);
  ob::ScopedState<> start(m.space), goal(m.space);
  ToState(m.scene->robot.start, m.Robot(start.get()));
  ToState(m.scene->robot.goal, m.Robot(goal.get()));
  for (std::size_t k = 0; k < m.active.size(); ++k)
    for (ob::State* s : {start.get(), goal.get()}) {
      double* v = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(k + 1)->values;
      v[0] = v[1] = v[2] = 0.0;
    }
  OmplRunResult out;
  if (!m.si->isValid(start.get()) || !m.si->isValid(goal.get())) {
    out.invalid_endpoint = true;
    return out;
  }
  pdef->setStartAndGoalStates(start, goal);

  auto planner = std::make_shared<og::RRTConnect>(m.si);
  planner->setProblemDefinition(pdef);
  planner->setRange(resolution_.range);
  m.validity_checks = 0;
  m.si->getMotionValidator()->resetMotionCounter();

  const auto t0 = std::chrono::steady_clock::now();
  planner->setup();
  const ob::PlannerStatus status =
      stop != nullptr
          ? planner->solve(ob::PlannerTerminationCondition([stop] { return stop->load(std::memory_order_relaxed); }))
          : planner->solve(ob::timedPlannerTerminationCondition(time_limit_s));
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  out.validity_checks = m.validity_checks;
  out.motion_checks =
      m.si->getMotionValidator()->getValidMotionCount() + m.si->getMotionValidator()->getInvalidMotionCount();
  if (out.solved) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i) {
      const ob::State* s = path->getState(i);
      out.path.push_back(FromState(m.Robot(s)));
      std::vector<Eigen::Vector3d> offsets;
      for (std::size_t k = 0; k < m.active.size(); ++k) offsets.push_back(Impl::Offset(s, k));
      out.offsets.push_back(std::move(offsets));
    }
  }
  return out;
}

}  // namespace nudge::bench
