#include "core/space/depth_query.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/util/demand.h"

namespace nudge {

PenetrationDepthAnalyser::PenetrationDepthAnalyser(const Scene& scene)
    : active_parts_(scene.ActivePartIndices()), part_count_(scene.parts.size()) {}

std::size_t PenetrationDepthAnalyser::CheckedSlot(const Configuration& c, std::size_t part_index,
                                                  const char* what) const {
  const auto where = [what] { return std::string("PenetrationDepthAnalyser::") + what + ": "; };
  NUDGE_DEMAND(c.offsets.size() == active_parts_.size(),
               where() + std::to_string(c.offsets.size()) + " offsets for " +
                   std::to_string(active_parts_.size()) + " active parts");
  const auto it = std::find(active_parts_.begin(), active_parts_.end(), part_index);
  NUDGE_DEMAND(part_index < part_count_ && it != active_parts_.end(),
               where() + "part " + std::to_string(part_index) + " is not an active part");
  NUDGE_DEMAND(!(std::abs(c.robot.rotation.norm() - 1.0) > 1e-9), where() + "non-unit quaternion");
  return static_cast<std::size_t>(it - active_parts_.begin());
}

PartDepth PenetrationDepthAnalyser::Depth(const Configuration& c, std::size_t part_index,
                                          DepthDetail detail) {
  return DoDepth(c, part_index, CheckedSlot(c, part_index, "Depth"), detail);
}

double PenetrationDepthAnalyser::ClearingAlong(const Configuration& c, std::size_t part_index,
                                               const Eigen::Vector3d& u, double cap) {
  const std::size_t slot = CheckedSlot(c, part_index, "ClearingAlong");
  NUDGE_DEMAND(std::abs(u.norm() - 1.0) < 1e-9 && cap >= 0.0,
               "PenetrationDepthAnalyser::ClearingAlong: u must be a unit vector, cap >= 0");
  return DoClearingAlong(c, part_index, slot, u, cap);
}

}  // namespace nudge
