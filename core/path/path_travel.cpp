#include "core/path/path_travel.h"

#include <algorithm>

namespace nudge {

Eigen::Vector3d TravelDirection(const Path& path, std::size_t segment, double span) {
  std::size_t a = std::min(segment, path.size() - 2), b = a + 1;
  while ((path[b].robot.position - path[a].robot.position).norm() < span && (a > 0 || b + 1 < path.size())) {
    if (a > 0) --a;
    if (b + 1 < path.size()) ++b;
  }
  const Eigen::Vector3d d = path[b].robot.position - path[a].robot.position;
  return d.norm() > 0.0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
}

}  // namespace nudge
