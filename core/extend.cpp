#include "core/extend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include "core/interpolation.h"

namespace nudge {
namespace {

[[noreturn]] void Abort(const char* message) {
  std::fprintf(stderr, "nudge: internal error: Extender: %s\n", message);
  std::abort();
}

/// out = m(c0, c1, set) (eq. 5), reusing out's storage.
void MergeInto(const Configuration& c0, const Configuration& c1, const ObjectSet& from_c1,
               Configuration& out) {
  out.robot = from_c1.robot ? c1.robot : c0.robot;
  out.offsets.assign(c0.offsets.begin(), c0.offsets.end());
  for (const std::size_t i : from_c1.offsets) out.offsets.at(i) = c1.offsets.at(i);
}

}  // namespace

Extender::Extender(const ConfigSpace& space, CollisionChecker& checker, ExtendKind kind,
                   double range, double resolution, bool translate_when_blocked,
                   std::vector<Eigen::Vector3d> push_centres)
    : space_(space),
      checker_(checker),
      kind_(kind),
      translate_when_blocked_(translate_when_blocked),
      push_centres_(std::move(push_centres)),
      range_(range),
      resolution_(resolution),
      mode_(space.InterpolationMode()) {
  if (!(range > 0.0) || !std::isfinite(range)) Abort("range must be finite and > 0");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) Abort("resolution must be finite and > 0");
  if (checker.ActivePartCount() != space.PartCount())
    Abort("the checker and the space have different numbers of active parts");
  if (!push_centres_.empty() && push_centres_.size() != space.PartCount())
    Abort("push centres must be empty or one per active part");
}

void Extender::Push(SearchTree& tree, const Configuration& aim,
                    const std::vector<std::size_t>& parts, bool with_robot, ExtendResult& result) {
  const std::size_t from = result.last;
  const Configuration& node = tree.At(from);
  pushed_.robot = with_robot ? aim.robot : node.robot;
  pushed_.offsets.assign(node.offsets.begin(), node.offsets.end());
  Eigen::Vector3d motion = aim.robot.position - node.robot.position;
  const double motion_norm = motion.norm();
  if (motion_norm > 0.0) motion /= motion_norm;
  bool changed = false;
  Eigen::Vector3d slide = Eigen::Vector3d::Zero();  // sum of the unit push directions
  for (const std::size_t part : parts) {
    const std::optional<std::size_t> i = space_.OffsetIndexOfPart(part);
    if (!i) Abort("a touched active part has no offset");
    Eigen::Vector3d away = push_centres_[*i] - node.robot.position;
    if (motion_norm > 0.0) {
      const Eigen::Vector3d across = away - away.dot(motion) * motion;
      if (across.norm() > 1e-9 * (1.0 + away.norm())) away = across;
    }
    const double n = away.norm();
    if (!(n > 0.0)) continue;
    pushed_.offsets[*i] = (space_.Play(*i) / n) * away;
    slide += away / n;
    changed = true;
  }
  if (!changed) return;
  const std::optional<MotionCheck> check = Move(tree, from, pushed_, result);
  if (!check || !check->contacts.OnlyActive() || !(slide.norm() > 0.0)) return;
  // Pushed by their whole play, the parts still block: slide the robot away from them
  // (rotation and offsets held: the node reached is free with its own offsets, while the
  // pushed ones still touch the robot there) until something stops it; then onward.
  const std::size_t at = result.last;
  Configuration slid = tree.At(at);
  slid.robot.position -= (space_.RobotRadius() > 0.0 ? space_.RobotRadius() : range_) * slide.normalized();
  slid = space_.Clamp(slid);
  if (!Move(tree, at, slid, result) || result.last == at) return;
  const std::size_t slid_node = result.last;
  // Continue past the parts from the slid node, keeping the lateral offset the slide found
  // (aim's pose shifted by the slide's displacement across the motion), the parts still
  // pushed: aiming back at aim's own position would pull the robot back into them.
  Eigen::Vector3d shift = tree.At(slid_node).robot.position - tree.At(at).robot.position;
  if (motion_norm > 0.0) shift -= shift.dot(motion) * motion;
  // A translation only (rotation held, as in the slide): with a rotation still to come,
  // the slide's offset says nothing about where the turned robot fits.
  if (!(shift.norm() > 0.0) || !with_robot) return;
  Configuration onward;
  onward.robot.position = aim.robot.position + shift;
  onward.robot.rotation = tree.At(slid_node).robot.rotation;
  onward.offsets = pushed_.offsets;
  Move(tree, slid_node, space_.Clamp(onward), result);
}

std::optional<MotionCheck> Extender::Move(SearchTree& tree, std::size_t from,
                                          const Configuration& towards, ExtendResult& result) {
  Steer(tree.At(from), towards, target_);
  if (SameConfiguration(target_, tree.At(from))) return std::nullopt;
  MotionCheck check = CheckSegment(tree.At(from), target_);
  if (const auto added = AddMotion(tree, from, target_, check)) result.last = *added;
  return check;
}

MotionCheck Extender::CheckSegment(const Configuration& from, const Configuration& to) {
  MotionCheck check = checker_.CheckMotion(from, to, mode_, resolution_);
  ++counters_.motion_checks;
  counters_.collision_checks += static_cast<std::uint64_t>(check.poses_checked);
  return check;
}

void Extender::Steer(const Configuration& from, const Configuration& towards,
                     Configuration& out) const {
  const double d = space_.Distance(from, towards);
  if (d <= range_) {
    if (&out != &towards) out = towards;
    return;
  }
  out = space_.Interpolate(from, towards, range_ / d);
}

std::optional<std::size_t> Extender::AddEdge(SearchTree& tree, std::size_t parent,
                                             Configuration child, bool checked_as_edge) {
  if (tree.Direction() == TreeDirection::kForward) {
    if (checked_as_edge) return tree.Add(child, parent);
    for (int cut = 0; cut <= kMaxCuts; ++cut) {
      const MotionCheck check = CheckSegment(tree.At(parent), child);
      if (check.free) return tree.Add(child, parent);
      if (!(check.last_free_fraction > 0.0) || SameConfiguration(check.last_free, tree.At(parent)))
        return std::nullopt;
      child = check.last_free;
    }
    return std::nullopt;
  }
  // Backward: the path runs child -> [via] -> parent. The child's own pose is free (the
  // caller's contract); CheckMotion checks every later pose, the parent included.
  const std::vector<Configuration> segment = BackwardSegment(child, tree.At(parent), mode_);
  const Configuration* from = &child;
  for (const Configuration& to : segment) {
    if (!CheckSegment(*from, to).free) return std::nullopt;
    from = &to;
  }
  return tree.Add(child, parent);
}

std::optional<std::size_t> Extender::AddMotion(SearchTree& tree, std::size_t parent,
                                               const Configuration& target,
                                               const MotionCheck& check) {
  if (check.free) return AddEdge(tree, parent, target, /*checked_as_edge=*/true);
  if (!(check.last_free_fraction > 0.0) || SameConfiguration(check.last_free, tree.At(parent)))
    return std::nullopt;
  return AddEdge(tree, parent, check.last_free, /*checked_as_edge=*/false);
}

ExtendResult Extender::Extend(SearchTree& tree, std::size_t node, const Configuration& shot) {
  ExtendResult result;
  result.last = node;
  const std::size_t size_before = tree.Size();

  if (kind_ == ExtendKind::kStandard) {
    Move(tree, node, shot, result);
    result.added = static_cast<int>(tree.Size() - size_before);
    return result;
  }

  // Algorithm 1, lines 2-7: the robot alone, towards m(node, shot, PT).
  MergeInto(tree.At(node), shot, ObjectSet::Robot(), merged_);
  ContactSet contacts;
  if (std::optional<MotionCheck> check = Move(tree, node, merged_, result); check && !check->free)
    contacts = std::move(check->contacts);

  // SearchTuning::translate_when_blocked: stopped by a passive part, slide at the current
  // rotation towards the shot's position; the obstacle step then aims there too.
  const Configuration* aim = &shot;
  if (translate_when_blocked_ && contacts.TouchesPassive() &&
      !(tree.At(result.last).robot.rotation.coeffs() == shot.robot.rotation.coeffs())) {
    const std::size_t from = result.last;
    held_.robot.position = shot.robot.position;
    held_.robot.rotation = tree.At(from).robot.rotation;
    held_.offsets.assign(shot.offsets.begin(), shot.offsets.end());
    aim = &held_;
    MergeInto(tree.At(from), held_, ObjectSet::Robot(), merged_);
    contacts = ContactSet{};
    if (std::optional<MotionCheck> check = Move(tree, from, merged_, result); check && !check->free)
      contacts = std::move(check->contacts);
  }

  // Lines 8-14: the touched parts (Algorithm 2: with the robot), when every touched part is
  // active, from the node reached, towards m(node, shot, L_C) or m(node, shot, L_C u PT).
  if (contacts.OnlyActive()) {
    const ObjectSet objects =
        space_.ObjectsOfParts(contacts.active, kind_ == ExtendKind::kManhattanWithRobot);
    const std::size_t from = result.last;
    MergeInto(tree.At(from), *aim, objects, merged_);
    const std::optional<MotionCheck> check = Move(tree, from, merged_, result);
    // SearchTuning::push_away: the drawn offsets did not clear the robot.
    if (check && !push_centres_.empty() && check->contacts.OnlyActive()) {
      std::vector<std::size_t> parts = contacts.active;
      for (const std::size_t p : check->contacts.active)
        if (std::find(parts.begin(), parts.end(), p) == parts.end()) parts.push_back(p);
      Push(tree, *aim, parts, objects.robot, result);
    }
  }
  result.added = static_cast<int>(tree.Size() - size_before);
  return result;
}

}  // namespace nudge
