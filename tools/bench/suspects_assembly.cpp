#include "tools/bench/suspects_assembly.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/scene/scene_loader.h"

namespace nudge::bench {
namespace {

/// The box [centre - half, centre + half], 12 outward-wound triangles.
TriangleMesh Box(const Eigen::Vector3d& half, const Eigen::Vector3d& centre) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                                  (i & 4) ? half.z() : -half.z()));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {0, 1, 4}, {1, 5, 4}, {0, 4, 2}, {2, 4, 6},
                 {1, 3, 5}, {3, 7, 5}, {2, 6, 3}, {3, 6, 7}, {4, 5, 6}, {5, 7, 6}};
  return m;
}

Part BoxPart(std::string name, TriangleMesh mesh) {
  Part p;
  p.name = std::move(name);
  p.mesh = std::move(mesh);
  return p;
}

}  // namespace

Scene SuspectsAssembly(int far_parts, double play) {
  Scene s;
  s.name = "suspects-" + std::to_string(far_parts + 2);
  s.source_file = s.name;
  s.units = Units::kMillimetre;
  s.robot.name = "cube";
  s.robot.mesh = Box(Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero());
  TriangleMesh cup = Box({2.5, 2.5, 0.5}, {0, 0, -2});
  cup.Append(Box({0.5, 2.5, 1.5}, {2, 0, 0}));
  cup.Append(Box({0.5, 2.5, 1.5}, {-2, 0, 0}));
  cup.Append(Box({1.5, 0.5, 1.5}, {0, 2, 0}));
  cup.Append(Box({1.5, 0.5, 1.5}, {0, -2, 0}));
  s.parts.push_back(BoxPart("cup", std::move(cup)));
  s.parts.push_back(BoxPart("lid-east", Box({1.125, 2.5, 0.25}, {1.375, 0, 1.75})));
  s.parts.push_back(BoxPart("lid-west", Box({1.125, 2.5, 0.25}, {-1.375, 0, 1.75})));
  // The grid's rings outwards from the square |x|, |y| < 12, cell by cell.
  int placed = 0;
  for (int ring = 3; placed < far_parts; ++ring)
    for (int i = -ring; i <= ring && placed < far_parts; ++i)
      for (int j = -ring; j <= ring && placed < far_parts; ++j) {
        if (std::max(std::abs(i), std::abs(j)) != ring) continue;
        s.parts.push_back(BoxPart("far-" + std::to_string(placed), Box({0.5, 0.5, 0.5}, {4.0 * i, 4.0 * j, 0})));
        ++placed;
      }
  RemovalGoal goal;
  goal.direction = Eigen::Vector3d::UnitZ();
  s.removal = goal;
  const double inf = std::numeric_limits<double>::infinity();
  s.robot.goal = *RemovalGoalPose(s, Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf));
  s.bounds = DefaultBounds(s);
  s.suspects_except = {"cup"};
  ApplySuspectsAll(s, play);
  return s;
}

}  // namespace nudge::bench
