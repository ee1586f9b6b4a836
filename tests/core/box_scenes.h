#pragma once
// Synthetic scenes of boxes with hand-known answers for the path post-processing tests
// (shortcut, displacement minimisation, verification and repair, reports), checked with
// the real collision backends.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/space/configuration.h"
#include "core/space/plan_result.h"
#include "core/scene/scene.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::testing {

/// The closed box [lo, hi] as 12 outward-wound triangles, in world coordinates.
inline TriangleMesh Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {0, 1, 4}, {1, 5, 4}, {0, 4, 2}, {2, 4, 6},
                 {1, 3, 5}, {3, 7, 5}, {2, 6, 3}, {3, 6, 7}, {4, 5, 6}, {5, 7, 6}};
  return m;
}

inline Part BoxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                    double play = 0.0) {
  Part p;
  p.name = name;
  p.mesh = Box(lo, hi);
  p.play = play;
  return p;
}

inline Scene BoxScene(const Eigen::Vector3d& robot_half, std::vector<Part> parts,
                      const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max) {
  Scene s;
  s.name = "boxes";
  s.units = Units::kMillimetre;
  s.robot.name = "robot";
  s.robot.mesh = Box(-robot_half, robot_half);
  s.parts = std::move(parts);
  s.bounds.min = bounds_min;
  s.bounds.max = bounds_max;
  s.bounds.from_file = true;
  return s;
}

inline Configuration At(double x, double y, double z, std::vector<Eigen::Vector3d> offsets) {
  Configuration c;
  c.robot.position = Eigen::Vector3d(x, y, z);
  c.offsets = std::move(offsets);
  return c;
}

/// The robot, the cube [-1, 1]^3, travels along z from z = -10 to z = 10 at x = y = 0.
/// `tab` (active, play 3), the box x in [0.5, 3], y in [-5, 5], z in [-0.5, 0.5], intrudes
/// 0.5 into the robot's x range over the whole travel: with teleportation (offsets fixed
/// along a segment) it must move at least 0.5 along +x (plus the contact tolerance); no
/// offset of length <= 3 along y or z gets it out of the robot's sweep. `bystander`
/// (active, play 2), the box x in [5, 6], y, z in [-1, 1], is never in the way.
inline Scene TabScene() {
  return BoxScene({1, 1, 1},
                  {BoxPart("tab", {0.5, -5, -0.5}, {3, 5, 0.5}, 3.0),
                   BoxPart("bystander", {5, -1, -1}, {6, 1, 1}, 2.0)},
                  {-2, -2, -12}, {2, 2, 12});
}

}  // namespace nudge::testing
