#include "core/space/depth_query.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace nudge {

PenetrationDepthAnalyser::PenetrationDepthAnalyser(const Scene& scene)
    : active_parts_(scene.ActivePartIndices()), part_count_(scene.parts.size()) {}

std::size_t PenetrationDepthAnalyser::CheckedSlot(const Configuration& c, std::size_t part_index,
                                                  const char* what) const {
  if (c.offsets.size() != active_parts_.size()) {
    std::fprintf(stderr, "PenetrationDepthAnalyser::%s: %zu offsets for %zu active parts\n", what,
                 c.offsets.size(), active_parts_.size());
    std::abort();
  }
  const auto it = std::find(active_parts_.begin(), active_parts_.end(), part_index);
  if (part_index >= part_count_ || it == active_parts_.end()) {
    std::fprintf(stderr, "PenetrationDepthAnalyser::%s: part %zu is not an active part\n", what, part_index);
    std::abort();
  }
  if (std::abs(c.robot.rotation.norm() - 1.0) > 1e-9) {
    std::fprintf(stderr, "PenetrationDepthAnalyser::%s: non-unit quaternion\n", what);
    std::abort();
  }
  return static_cast<std::size_t>(it - active_parts_.begin());
}

PartDepth PenetrationDepthAnalyser::Depth(const Configuration& c, std::size_t part_index,
                                          DepthDetail detail) {
  return DoDepth(c, part_index, CheckedSlot(c, part_index, "Depth"), detail);
}

double PenetrationDepthAnalyser::ClearingAlong(const Configuration& c, std::size_t part_index,
                                               const Eigen::Vector3d& u, double cap) {
  const std::size_t slot = CheckedSlot(c, part_index, "ClearingAlong");
  if (!(std::abs(u.norm() - 1.0) < 1e-9) || !(cap >= 0.0)) {
    std::fprintf(stderr, "PenetrationDepthAnalyser::ClearingAlong: u must be a unit vector, cap >= 0\n");
    std::abort();
  }
  return DoClearingAlong(c, part_index, slot, u, cap);
}

}  // namespace nudge
