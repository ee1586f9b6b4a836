#pragma once
// Small scenes built from boxes for the collision tests, and pose sampling helpers.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/space/configuration.h"
#include "core/scene/scene.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::collision::testing {

/// Axis-aligned box [centre - half, centre + half] as 12 outward-wound triangles; with
/// open_top the +z face is left out (10 triangles, an open mesh).
inline TriangleMesh BoxMesh(const Eigen::Vector3d& half,
                            const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                            bool open_top = false) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + Eigen::Vector3d((i & 1) ? half.x() : -half.x(),
                                                  (i & 2) ? half.y() : -half.y(),
                                                  (i & 4) ? half.z() : -half.z()));
  const std::vector<std::array<std::uint32_t, 3>> faces = {
      {0, 2, 1}, {1, 2, 3},   // -z
      {0, 1, 4}, {1, 5, 4},   // -y
      {0, 4, 2}, {2, 4, 6},   // -x
      {1, 3, 5}, {3, 7, 5},   // +x
      {2, 6, 3}, {3, 6, 7},   // +y
      {4, 5, 6}, {5, 7, 6}};  // +z
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (!(open_top && f >= 10)) m.triangles.push_back(faces[f]);
  return m;
}

inline Part MakePart(const std::string& name, const TriangleMesh& mesh, const Pose& pose,
                     double play = 0.0) {
  Part p;
  p.name = name;
  p.mesh = mesh;
  p.pose = pose;
  p.play = play;
  return p;
}

inline Scene MakeScene(const TriangleMesh& robot, std::vector<Part> parts) {
  Scene s;
  s.name = "test";
  s.robot.name = "robot";
  s.robot.mesh = robot;
  s.parts = std::move(parts);
  s.bounds = DefaultBounds(s);
  return s;
}

inline Pose At(double x, double y, double z,
               const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Pose p;
  p.position = Eigen::Vector3d(x, y, z);
  p.rotation = q;
  return p;
}

inline Configuration Config(const Pose& robot, std::vector<Eigen::Vector3d> offsets = {}) {
  Configuration c;
  c.robot = robot;
  c.offsets = std::move(offsets);
  return c;
}

inline Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

/// A rotation of angle at most max_angle about a random axis.
inline Eigen::Quaterniond SmallRotation(std::mt19937_64& rng, double max_angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, max_angle);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), axis));
}

/// Uniform robot pose in the scene's bounds, offsets uniform in each play ball.
inline Configuration UniformConfiguration(const Scene& scene, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Configuration c;
  for (int k = 0; k < 3; ++k)
    c.robot.position[k] = scene.bounds.min[k] + u(rng) * (scene.bounds.max[k] - scene.bounds.min[k]);
  c.robot.rotation = RandomRotation(rng);
  for (std::size_t i : scene.ActivePartIndices()) {
    Eigen::Vector3d d;
    do d = Eigen::Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
    while (d.squaredNorm() > 1.0);
    c.offsets.push_back(scene.parts[i].play * d);
  }
  return c;
}

/// A pose near the start-goal line: a uniform point on it, perturbed by up to `spread`
/// (scene units) and a rotation of up to `angle` about the interpolated start-goal rotation.
inline Configuration NearPassageConfiguration(const Scene& scene, std::mt19937_64& rng,
                                              double spread, double angle) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Configuration c = UniformConfiguration(scene, rng);
  const double t = u(rng);
  c.robot.position = scene.robot.start.position + t * (scene.robot.goal.position - scene.robot.start.position) +
                     spread * u(rng) * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  c.robot.rotation = (scene.robot.start.rotation.slerp(t, scene.robot.goal.rotation) *
                      SmallRotation(rng, angle)).normalized();
  return c;
}

}  // namespace nudge::collision::testing
