#include "core/path/push_candidates.h"

#include <string>

#include "core/util/demand.h"

namespace nudge {

using Eigen::Vector3d;

std::size_t SlotOfPart(const ConfigSpace& space, std::size_t part) {
  const std::optional<std::size_t> slot = space.OffsetIndexOfPart(part);
  NUDGE_DEMAND(slot.has_value(), "SlotOfPart: scene part " + std::to_string(part) + " is not active in the space");
  return *slot;
}

std::vector<Vector3d> AxisDirections(const Eigen::Quaterniond& robot_rotation) {
  const Eigen::Matrix3d own = robot_rotation.normalized().toRotationMatrix();
  std::vector<Vector3d> out;
  const auto add = [&out](const Vector3d& u) {
    for (const Vector3d& w : out)
      if ((u - w).norm() < 1e-9) return;
    out.push_back(u);
  };
  for (int axis = 0; axis < 3; ++axis) {
    add(Vector3d::Unit(axis));
    add(-Vector3d::Unit(axis));
  }
  for (int axis = 0; axis < 3; ++axis) {
    add(own.col(axis));
    add(-own.col(axis));
  }
  return out;
}

std::vector<Vector3d> PushCandidates(const ConfigSpace& space, const Path& path, std::size_t i,
                                     const Configuration& contact, const ContactSet& contacts,
                                     const std::vector<Vector3d>& leading, PenetrationDepthAnalyser* analyser) {
  std::vector<Vector3d> out;
  const auto add = [&out](const Vector3d& v) {
    if (!v.allFinite() || !(v.norm() > 0.0)) return;
    const Vector3d u = v.normalized();
    for (const Vector3d& w : out)
      if ((u - w).norm() < 1e-9) return;
    out.push_back(u);
  };
  for (const Vector3d& v : leading) add(v);
  for (const std::size_t part : contacts.active) {
    const std::size_t slot = SlotOfPart(space, part);
    add(contact.offsets[slot]);
    for (std::size_t j = i > 0 ? i - 1 : 0; j <= i + 2 && j < path.size(); ++j) add(path[j].offsets[slot]);
  }
  // Each touched part's own way out: its offset there (the way the path moves it), else the
  // caller's first leading direction (the zeroing's hint: the part's removed offset), else
  // its escape direction (a local measure: at a part's end it can point along the travel).
  Vector3d together = Vector3d::Zero();
  for (const std::size_t part : contacts.active) {
    const std::size_t slot = SlotOfPart(space, part);
    Vector3d escape = Vector3d::Zero();
    if (analyser != nullptr) {
      Configuration shifted = contact;
      shifted.robot.position -= contact.offsets[slot];
      const Vector3d e = analyser->Depth(shifted, part, DepthDetail::kBracket).escape_direction;
      if (e.norm() > 0.5) {
        add(e);
        escape = e;
      }
    }
    Vector3d way = contact.offsets[slot];
    if (!(way.norm() > 0.0) && !leading.empty()) way = leading.front();
    if (!(way.norm() > 0.0)) way = escape;
    if (way.allFinite() && way.norm() > 0.0) together += way.normalized();
  }
  // Two parts or more touched (a stud on either wall of a channel): the sum of their ways
  // out, for the push that clears them all at once where no one direction above does.
  if (contacts.active.size() >= 2) add(together);
  for (const Vector3d& u : AxisDirections(contact.robot.rotation)) add(u);
  return out;
}

}  // namespace nudge
