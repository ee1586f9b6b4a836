#include "core/path/region_trim.h"

#include <utility>

#include "core/path/path_verifier.h"

namespace nudge {

RegionTrimStats TrimAtGoalRegion(CollisionChecker& checker, const ConfigSpace& space, const RemovalRegion& region,
                                 Path& path, double resolution) {
  RegionTrimStats stats;
  if (path.size() < 3) return stats;
  std::size_t k = 1;
  while (k + 1 < path.size() && !region.Contains(path[k].robot)) ++k;
  if (k + 1 >= path.size()) return stats;
  Path trimmed(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  Configuration end = path[k];
  end.offsets = path.back().offsets;
  if (end.offsets != path[k].offsets) {
    const Path last_segment{path[k], end};
    ++stats.motion_checks;
    if (!VerifyPath(checker, space, last_segment, resolution).valid) return stats;
    trimmed.push_back(std::move(end));
  }
  const Pose& was = path.back().robot;
  const Pose& now = trimmed.back().robot;
  if (trimmed.size() == path.size() && was.position == now.position && was.rotation.coeffs() == now.rotation.coeffs())
    return stats;  // the same path
  stats.trimmed = true;
  stats.configurations_removed = path.size() - trimmed.size();
  path = std::move(trimmed);
  return stats;
}

}  // namespace nudge
