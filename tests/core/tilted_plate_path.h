#pragma once
// Test fixture: a path through rotate-slot (models/rotate-slot/README.md) that holds a tilt.
// The plate is turned 90 deg about z and tilted by theta about y, and slides along its own
// long axis through the slot, 0.1 from the slot's -x face, the tab offset along +x by 0.2
// more than the tilt makes it need. Hand-computed: a plate tilted by theta about y has its
// sections by the planes z in [-5, 5] (the wall and the tab) spread over
// 6 / cos(theta) + 10 tan(theta) along x, so at that tilt the tab must move at least
// 6 / cos(theta) + 10 tan(theta) - 5 (1.353 at 2 deg) however the robot translates;
// untilted it needs 1.0 (the README).

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "core/space/plan_result.h"
#include "core/plan/planner.h"
#include "core/geometry/pose.h"
#include "core/scene/scene.h"
#include "core/scene/scene_file.h"
#include "planner_test_scenes.h"

namespace nudge::planner_testing {

struct TiltedPlatePath {
  Scene scene;
  PlannerOptions options;   ///< seed 1, the scene's default resolution and range
  std::size_t tab = 0;      ///< the tab's offset slot
  double needed = 0.0;      ///< what the tab needs at the tilt, translation alone
  Path path;
};

inline TiltedPlatePath TiltedPlateThroughRotateSlot(double theta_deg) {
  TiltedPlatePath t;
  t.scene = LoadSceneFile(ModelsDir() / "rotate-slot" / "scene.yaml");
  t.options.seed = 1;
  t.options.resolution = DefaultResolution(t.scene);
  t.options.range = DefaultRange(t.scene);
  const std::vector<std::size_t> active = t.scene.ActivePartIndices();
  t.tab = active.size();
  for (std::size_t q = 0; q < active.size(); ++q)
    if (t.scene.parts[active[q]].name == "tab") t.tab = q;
  const double theta = theta_deg * M_PI / 180.0;
  const Eigen::Quaterniond turned = RotationFromAxisAngle(Eigen::Vector3d::UnitY(), theta) *
                                    RotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.5 * M_PI);
  const Eigen::Vector3d axis(std::sin(theta), 0.0, std::cos(theta));  // the plate's long axis
  // 0.1 from the slot's -x face: x_c - 5 tan - 3 / cos = -3.9.
  const Eigen::Vector3d centre(-3.9 + 5.0 * std::tan(theta) + 3.0 / std::cos(theta), 0.0, 0.0);
  t.needed = 6.0 / std::cos(theta) + 10.0 * std::tan(theta) - 5.0;
  std::vector<Eigen::Vector3d> offsets(active.size(), Eigen::Vector3d::Zero());
  if (t.tab < active.size()) offsets[t.tab] = Eigen::Vector3d(t.needed + 0.2, 0.0, 0.0);
  const auto at = [&](const Eigen::Vector3d& p, const Eigen::Quaterniond& r) {
    Configuration c;
    c.robot.position = p;
    c.robot.rotation = r;
    c.offsets = offsets;
    return c;
  };
  t.path = {at(t.scene.robot.start.position, t.scene.robot.start.rotation),
            at(t.scene.robot.start.position, turned),
            at(centre - 60.0 * axis, turned),
            at(centre + 60.0 * axis, turned),
            at(t.scene.robot.goal.position, turned),
            at(t.scene.robot.goal.position, t.scene.robot.goal.rotation)};
  t.path.front().offsets.assign(active.size(), Eigen::Vector3d::Zero());
  t.path.back().offsets.assign(active.size(), Eigen::Vector3d::Zero());
  return t;
}

}  // namespace nudge::planner_testing
