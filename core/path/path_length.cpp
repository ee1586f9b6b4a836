#include "core/path/path_length.h"

namespace nudge {

double RobotPathLength(const ConfigSpace& space, const Path& path) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += space.RobotDistance(path[i], path[i + 1]);
  return length;
}

}  // namespace nudge
