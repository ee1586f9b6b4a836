#include "core/plan/extend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/space/interpolation.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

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
                   std::vector<Eigen::Vector3d> push_centres, bool slide_when_blocked)
    : space_(space),
      checker_(checker),
      kind_(kind),
      translate_when_blocked_(translate_when_blocked),
      slide_when_blocked_(slide_when_blocked),
      push_centres_(std::move(push_centres)),
      range_(range),
      resolution_(resolution),
      mode_(space.InterpolationMode()) {
  NUDGE_DEMAND(range > 0.0 && std::isfinite(range), "Extender: range must be finite and > 0");
  NUDGE_DEMAND(resolution > 0.0 && std::isfinite(resolution),
               "Extender: resolution must be finite and > 0");
  NUDGE_DEMAND(checker.ActivePartCount() == space.PartCount(),
               "Extender: the checker and the space have different numbers of active parts");
  NUDGE_DEMAND(push_centres_.empty() || push_centres_.size() == space.PartCount(),
               "Extender: push centres must be empty or one per active part");
}

std::optional<Eigen::Vector3d> Extender::AwayFrom(std::size_t offset_index,
                                                 const Eigen::Vector3d& robot_position,
                                                 const Eigen::Vector3d& motion) const {
  Eigen::Vector3d away = push_centres_[offset_index] - robot_position;
  const Eigen::Vector3d across = away - away.dot(motion) * motion;
  if (across.norm() > 1e-9 * (1.0 + away.norm())) away = across;
  const double n = away.norm();
  if (!(n > 0.0)) return std::nullopt;
  return Eigen::Vector3d(away / n);
}

void Extender::Push(SearchTree& tree, const Configuration& aim,
                    const std::vector<std::size_t>& touched, bool with_robot, ExtendResult& result) {
  // The motion's direction, from the node the push starts at towards aim's position: pushes
  // and slides act across it, the onward motion along it.
  Eigen::Vector3d motion = aim.robot.position - tree.At(result.last).robot.position;
  const double motion_norm = motion.norm();
  motion = motion_norm > 0.0 ? Eigen::Vector3d(motion / motion_norm) : Eigen::Vector3d::Zero();
  pushed_.offsets.assign(tree.At(result.last).offsets.begin(), tree.At(result.last).offsets.end());
  std::vector<bool> is_pushed(space_.PartCount(), false);
  std::vector<std::size_t> blocking = touched;  // scene indices of the parts that stopped the last motion
  // Each round pushes at least one part not pushed before (so at most PartCount() rounds),
  // until a motion is free or touches a passive part, or the parts that stop it were all
  // pushed already: then the robot slides once and goes onward, and the push ends (the
  // next extend starts again with the paper's step from where it got to).
  for (;;) {
    const std::size_t from = result.last;
    const Eigen::Vector3d at = tree.At(from).robot.position;
    bool pushed_new = false;
    Eigen::Vector3d slide = Eigen::Vector3d::Zero();  // sum of the blocking parts' push directions
    for (const std::size_t part : blocking) {
      const std::optional<std::size_t> i = space_.OffsetIndexOfPart(part);
      NUDGE_DEMAND(i.has_value(), "Extender: a touched active part has no offset");
      const std::optional<Eigen::Vector3d> away = AwayFrom(*i, at, motion);
      if (is_pushed[*i]) {
        if (away) slide += *away;
        continue;
      }
      is_pushed[*i] = true;
      if (!away) continue;
      pushed_.offsets[*i] = space_.Play(*i) * *away;
      pushed_new = true;
    }
    if (pushed_new) {
      // Push: the newly touched parts away by their whole play, the robot towards aim.
      pushed_.robot = with_robot ? aim.robot : tree.At(from).robot;
      const std::optional<MotionCheck> check = Move(tree, from, pushed_, result);
      if (!check || check->free || !check->contacts.OnlyActive()) return;
      blocking = check->contacts.active;
      continue;
    }
    // Pushed by their whole play, the parts still block: slide the robot away from them
    // (rotation and offsets held: the node is free with its own offsets, while the pushed
    // ones may still touch the robot there) until something stops it.
    if (!(slide.norm() > 0.0)) return;
    Configuration slid = tree.At(from);
    slid.robot.position -=
        (space_.RobotRadius() > 0.0 ? space_.RobotRadius() : range_) * slide.normalized();
    slid = space_.Clamp(slid);
    if (!Move(tree, from, slid, result) || result.last == from) return;
    // A translation only (rotation held, as in the slide): with a rotation still to come,
    // the slide's offset says nothing about where the turned robot fits.
    if (!with_robot) return;
    // Onward from the slid node along the motion, the parts pushed, keeping the lateral
    // position the slide found: aiming back at aim's own position would pull the robot
    // back into the parts.
    const std::size_t slid_node = result.last;
    const Eigen::Vector3d p = tree.At(slid_node).robot.position;
    Configuration onward;
    onward.robot.position = p + (aim.robot.position - p).dot(motion) * motion;
    onward.robot.rotation = tree.At(slid_node).robot.rotation;
    onward.offsets = pushed_.offsets;
    Move(tree, slid_node, space_.Clamp(onward), result);
    return;
  }
}

ContactSet Extender::Slide(SearchTree& tree, const Configuration& aim, ExtendResult& result,
                           Configuration& axis_aim) {
  const Eigen::Matrix3d axes = (tree.At(result.last).robot.rotation * slide_frame_).toRotationMatrix();
  const Eigen::Vector3d local =
      axes.transpose() * (aim.robot.position - tree.At(result.last).robot.position);
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(local[a]) > std::abs(local[b]); });
  for (const int k : order) {
    const Configuration& at = tree.At(result.last);
    // What is left of this axis's share (an earlier axis motion may have moved along it
    // too, up to rounding: the frame is the node's, held).
    const double left = (axes.col(k)).dot(aim.robot.position - at.robot.position);
    if (!(std::abs(left) > resolution_)) continue;
    axis_aim = at;
    axis_aim.robot.position += left * axes.col(k);
    axis_aim = space_.Clamp(axis_aim);
    const std::size_t from = result.last;
    const std::optional<MotionCheck> check = Move(tree, from, axis_aim, result);
    if (!check || check->free) continue;
    if (check->contacts.OnlyActive()) {
      axis_aim.offsets.assign(aim.offsets.begin(), aim.offsets.end());
      return check->contacts;
    }
  }
  return ContactSet{};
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
  // The last free pose is pose m = last_free_fraction * steps of the check. When the edge
  // parent -> last_free has m steps of its own (MotionSteps), its poses are the check's
  // poses 1..m (the interpolation restricted to [0, m / steps]: linear positions and
  // offsets, the slerp along the same arc, teleported offsets fixed from the same jump
  // pose on), up to rounding, and were all answered free: the edge was checked as it is.
  const std::int64_t m = std::llround(check.last_free_fraction * static_cast<double>(check.steps));
  const bool same_poses =
      m >= 1 && MotionSteps(tree.At(parent), check.last_free, checker_.RobotRadius(), resolution_,
                            mode_) == m;
  return AddEdge(tree, parent, check.last_free, /*checked_as_edge=*/same_poses);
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

  // SearchTuning::slide_when_blocked: still stopped by a passive part, move along the
  // robot's own axes, one at a time, towards aim's position; the obstacle step then aims
  // at the axis motion that active parts stopped.
  if (slide_when_blocked_ && contacts.TouchesPassive()) {
    contacts = Slide(tree, *aim, result, axis_aim_);
    if (!contacts.active.empty()) aim = &axis_aim_;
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
