#include "core/path/displacement_zeroing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/space/interpolation.h"
#include "core/path/path_travel.h"
#include "core/path/push_candidates.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

using Eigen::Vector3d;

double MaxNorm(const Path& path, std::size_t slot) {
  double m = 0.0;
  for (const Configuration& c : path) m = std::max(m, c.offsets[slot].norm());
  return m;
}

/// One attempt at zeroing one part's offsets (see the header comment). Works on copies;
/// Run() says whether they are to be kept.
class Zeroer {
 public:
  Zeroer(CollisionChecker& checker, const ConfigSpace& space, const Path& path, const Path& ceiling,
         std::size_t slot, double resolution, double fine, const ZeroingOptions& options,
         PenetrationDepthAnalyser* analyser, const WorkBudget& budget, ZeroingStats& stats,
         std::vector<char> robot_changed = {})
      : checker_(checker),
        space_(space),
        original_(path),
        trial_(path),
        base_(path),
        ceiling_(ceiling),
        slot_(slot),
        part_(checker.ActiveParts()[slot]),
        resolution_(resolution),
        fine_(fine),
        options_(options),
        analyser_(analyser),
        budget_(budget),
        stats_(stats),
        teleport_(space.InterpolationMode() == ObstacleInterpolation::kTeleport),
        robot_changed_(std::move(robot_changed)) {
    const std::size_t n = path.size();
    max_pushes_ = options.max_pushes > 0 ? static_cast<std::size_t>(options.max_pushes) : 2 * n + 64;
    max_size_ = 4 * n + 256;
  }

  bool Run() {
    const std::size_t n = trial_.size();
    if (n < 2) return false;
    // 1. Every offset of the part to 0; the segments that used them change.
    removed_.resize(n);
    double largest = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      removed_[j] = trial_[j].offsets[slot_];
      trial_[j].offsets[slot_].setZero();
      largest = std::max(largest, removed_[j].norm());
    }
    if (!(largest > 0.0)) return false;
    cap_ = options_.reach * largest + 8.0 * fine_;
    dirty_.assign(n - 1, 0);
    changed_.assign(n - 1, 0);
    for (std::size_t j = 0; j < n; ++j) {
      if (removed_[j].isZero(0.0)) continue;
      if (j > 0) Mark(j - 1);
      if (!teleport_ && j + 1 < n) Mark(j);
    }
    // Configurations whose robot pose changed before the attempt: both their segments.
    for (std::size_t j = 0; j < robot_changed_.size() && j < n; ++j)
      if (robot_changed_[j]) {
        if (j > 0) Mark(j - 1);
        Mark(j);
      }
    if (!removed_[0].isZero(0.0) && Touches(trial_[0], part_)) return false;
    if (!removed_[n - 1].isZero(0.0) && Touches(trial_[n - 1], part_)) return false;

    // 2. Configurations touching the part by themselves, largest removed offset first.
    std::vector<std::size_t> order;
    for (std::size_t k = 1; k + 1 < n; ++k)
      if (!removed_[k].isZero(0.0)) order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return removed_[a].norm() > removed_[b].norm();
    });
    for (const std::size_t k : order) {
      if (Stop()) return false;
      if (!Touches(trial_[k], part_)) continue;
      ContactSet contacts;
      contacts.active = {part_};
      if (!PushInPlace(k, contacts)) return false;
    }

    // 3. The walk over the changed segments, first at the resolution (a part that must
    // move fails there, at a tenth of the cost), then at the fine resolution.
    if (!Walk(resolution_)) return false;
    dirty_ = changed_;
    if (!Walk(fine_)) return false;

    // 4. The changed segments at the resolution too; no other part moves further.
    const ObstacleInterpolation mode = space_.InterpolationMode();
    for (std::size_t i = 0; i < changed_.size(); ++i) {
      if (!changed_[i]) continue;
      if (Stop()) return false;
      ++stats_.motion_checks;
      if (!checker_.CheckMotion(trial_[i], trial_[i + 1], mode, resolution_).free) return false;
    }
    for (std::size_t q = 0; q < space_.PartCount(); ++q) {
      if (q == slot_) continue;
      const double before = MaxNorm(original_, q);
      if (MaxNorm(trial_, q) > before + 1e-12 * (1.0 + before)) return false;
    }
    return true;
  }

  /// Step 3 at resolution `check`: walks the dirty segments, lowest first, until none is
  /// left; false when a contact cannot be pushed off.
  bool Walk(double check) {
    const ObstacleInterpolation mode = space_.InterpolationMode();
    while (true) {
      const auto next = std::find(dirty_.begin(), dirty_.end(), 1);
      if (next == dirty_.end()) break;
      const std::size_t i = static_cast<std::size_t>(next - dirty_.begin());
      if (Stop()) return false;
      ++stats_.motion_checks;
      const MotionCheck m = checker_.CheckMotion(trial_[i], trial_[i + 1], mode, check);
      if (m.free) {
        dirty_[i] = 0;
        continue;
      }
      // A passive part touched inside the segment: the motion the attempt changed cuts a
      // wall's edge (its end pushed); the pose there is inserted and pushed off it as off an
      // active part. At an end, where nothing can be inserted, the attempt ends.
      if (!m.contacts.OnlyActive()) {
        if (m.contact_fraction > 0.0 && m.contact_fraction < 1.0 && InsertAndPush(i, m.contact_fraction, m.contacts))
          continue;
        return false;
      }
      const bool end_is_goal = i + 2 == trial_.size();
      if (m.contact_fraction >= 1.0 && end_is_goal) return false;
      if (!end_is_goal) {
        ++stats_.pose_queries;
        const ContactSet end = checker_.Contacts(trial_[i + 1]);
        if (!end.Empty()) {
          if (!end.OnlyActive() || !PushInPlace(i + 1, end)) return false;
          continue;
        }
      }
      const double t = m.contact_fraction;
      if (t <= 0.0) {
        if (i > 0 && PushJump(i, m.contacts)) continue;
        if (Carry(i, m.contacts)) continue;
        return false;
      }
      if (t >= 1.0 || !InsertAndPush(i, t, m.contacts)) return false;
    }
    return true;
  }

  Path& TrialPath() { return trial_; }
  Path& TrialCeiling() { return ceiling_; }
  std::size_t Pushes() const { return pushes_; }
  std::size_t RotationPushes() const { return rotation_pushes_; }
  std::size_t Inserted() const { return inserted_; }

 private:
  bool Stop() {
    if (budget_.Exhausted(stats_.motion_checks)) {
      stats_.ended_early = true;
      return true;
    }
    return false;
  }

  bool Touches(const Configuration& c, std::size_t part) {
    ++stats_.pose_queries;
    return checker_.TouchesPart(c, part);
  }

  bool Collides(const Configuration& c) {
    ++stats_.pose_queries;
    return checker_.InCollision(c);
  }

  void Mark(std::size_t segment) {
    if (segment < dirty_.size()) dirty_[segment] = changed_[segment] = 1;
  }

  /// Segment i's own direction when it is at least a quarter of the bounding radius long.
  Vector3d Step(std::size_t i) const {
    const std::size_t a = std::min(i, trial_.size() - 2);
    const Vector3d d = trial_[a + 1].robot.position - trial_[a].robot.position;
    return d.norm() >= 0.25 * space_.RobotRadius() && d.norm() > 0.0 ? Vector3d(d.normalized())
                                                                       : Vector3d::Zero();
  }

  /// The push margin: fine / 4; for an insertion, doubled with each insertion of its streak
  /// (in-place and jump pushes keep fine / 4 whatever streak the insertions are in).
  double Margin(int streak = 0) const {
    return std::min(cap_, 0.25 * fine_ * std::ldexp(1.0, std::min(streak, 30)));
  }

  /// Whether none of `parts` touches the robot at `pose` (offsets of c).
  bool Clear(const Configuration& c, const std::vector<std::size_t>& parts, const Pose& pose) {
    Configuration x = c;
    x.robot = pose;
    for (const std::size_t q : parts)
      if (Touches(x, q)) return false;
    return true;
  }

  /// The smallest length s (to fine / 8) at which the robot at move(s) clears `parts`,
  /// by doubling from fine / 2 up to the cap, then bisection; nullopt when not below `limit`.
  template <typename Move>
  std::optional<double> ClearingLength(const Configuration& c, const std::vector<std::size_t>& parts,
                                       const Move& move, double limit) {
    double lo = 0.0;
    double hi = std::min(0.5 * fine_, cap_);
    while (true) {
      if (hi >= limit) return std::nullopt;
      if (Clear(c, parts, move(hi))) break;
      lo = hi;
      if (hi >= cap_) return std::nullopt;
      hi = std::min(2.0 * hi, cap_);
    }
    while (hi - lo > fine_ / 8.0) {
      const double mid = 0.5 * (lo + hi);
      if (Clear(c, parts, move(mid))) hi = mid;
      else lo = mid;
    }
    return hi;
  }

  /// The pushed robot pose for c (touching the active parts `contacts`, at c's offsets),
  /// about segment i; `also`: offsets the moved pose must be clear with too (a jump pose's
  /// own configuration); `margin` added to the clearing length. See the header comment, Push.
  std::optional<Pose> PushPose(const Configuration& c, const Configuration* also, const ContactSet& contacts,
                               std::size_t i, const Vector3d& hint, double margin, bool at_configuration = false) {
    // The hint and p's removed offsets about segment i lead (the way p moved there).
    const auto build_candidates = [&]() {
      std::vector<Vector3d> leading{hint};
      for (std::size_t j = i > 0 ? i - 1 : 0; j <= i + 2 && j < removed_.size(); ++j) leading.push_back(removed_[j]);
      return PushCandidates(space_, trial_, i, c, contacts, leading, analyser_);
    };
    const double span = 0.25 * space_.RobotRadius();
    const Vector3d travel = TravelDirection(trial_, i, span);
    const Vector3d step = Step(i);
    // At configuration i + 1 the robot arrives along segment i and leaves along i + 1: a
    // push back along one of them is across the other where the path turns (a corner
    // pushed back along the leg it came up shifts the leg it leaves by), so a direction is
    // skipped only when it runs along the travel on both sides.
    const bool corner = at_configuration && i + 2 < trial_.size();
    const Vector3d travel_after = corner ? TravelDirection(trial_, i + 1, span) : travel;
    const Vector3d step_after = corner ? Step(i + 1) : step;
    const auto along_travel = [&](const Vector3d& u) {
      return (std::abs(u.dot(travel)) >= 0.5 || std::abs(u.dot(step)) >= 0.5) &&
             (std::abs(u.dot(travel_after)) >= 0.5 || std::abs(u.dot(step_after)) >= 0.5);
    };
    double best = std::numeric_limits<double>::infinity();
    std::optional<Pose> chosen;
    bool rotated = false;
    // Every part touched, passive ones too (a segment whose end a push moved can cut a
    // wall's edge on the way there).
    std::vector<std::size_t> touched = contacts.active;
    touched.insert(touched.end(), contacts.passive.begin(), contacts.passive.end());
    auto consider = [&](const auto& move, bool rotation) {
      const std::optional<double> s = ClearingLength(c, touched, move, best - margin);
      if (!s) return;
      // The margin halved down to fine / 4 while the pose beyond it touches something: a
      // margin doubled by a creeping streak must not carry the robot across a gap narrower
      // than itself (a pin standing opposite a wall).
      std::optional<Pose> found;
      double length = 0.0;
      for (double m = margin;; m *= 0.5) {
        length = *s + m;
        const Pose pose = move(length);
        Configuration moved = c;
        moved.robot = pose;
        bool ok = space_.Satisfies(moved) && !Collides(moved);
        if (ok && also != nullptr) {
          Configuration other = *also;
          other.robot = pose;
          ok = !Collides(other);
        }
        if (ok) {
          found = pose;
          break;
        }
        if (m <= 0.25 * fine_) break;
      }
      if (!found) return;
      const Pose pose = *found;
      best = length;
      chosen = pose;
      rotated = rotation;
    };
    auto translate = [&](const Vector3d& u) {
      return [&c, u](double s) {
        Pose p = c.robot;
        p.position -= s * u;
        return p;
      };
    };
    // The direction of the attempt's first translation push first, alone: pushes along one
    // direction interpolate into each other, pushes along different ones cut corners.
    if (preferred_ && !along_travel(*preferred_))
      consider(translate(*preferred_), false);
    Vector3d chosen_direction = chosen ? *preferred_ : Vector3d::Zero();
    // Off a corner, a candidate's part along the travel is taken out: it would clear a
    // contact at a part's end by moving the robot back along its way, which only moves the
    // contact further on (and, kept as the preferred direction, carries every later push
    // back too); what is left moves the robot across its way.
    const Vector3d across_of = !corner ? (travel.norm() > 0.5 ? travel : step) : Vector3d::Zero();
    const auto across = [&](const Vector3d& u) -> Vector3d {
      if (across_of.norm() < 0.5) return u;
      const Vector3d v = u - u.dot(across_of) * across_of;
      return v.norm() > 0.5 ? Vector3d(v.normalized()) : u;
    };
    if (!chosen) {
      for (const Vector3d& candidate : build_candidates()) {
        if (along_travel(candidate)) continue;
        const Vector3d u = across(candidate);
        const bool before = chosen.has_value();
        const double best_before = best;
        consider(translate(u), false);
        if (chosen && (!before || best < best_before)) chosen_direction = u;
      }
      if (chosen && !preferred_) preferred_ = chosen_direction;
    }
    const double radius = space_.RobotRadius();
    if (!chosen && options_.rotations && radius > 0.0) {
      for (const Vector3d& w : AxisDirections(c.robot.rotation))
        consider([&](double s) {
          Pose p = c.robot;
          p.rotation = (Eigen::AngleAxisd(s / radius, w) * c.robot.rotation).normalized();
          return p;
        }, true);
    }
    if (chosen) {
      ++pushes_;
      if (rotated) ++rotation_pushes_;
    }
    return chosen;
  }

  void SetRobot(std::size_t k, const Pose& pose) {
    trial_[k].robot = pose;
    ceiling_[k].robot = pose;
  }

  /// Configuration k (not start or goal) pushed in place.
  bool PushInPlace(std::size_t k, const ContactSet& contacts) {
    if (k == 0 || k + 1 >= trial_.size() || pushes_ >= max_pushes_) return false;
    const std::optional<Pose> pose = PushPose(trial_[k], nullptr, contacts, k - 1, removed_[k], Margin(), true);
    if (!pose) return false;
    SetRobot(k, *pose);
    Mark(k - 1);
    Mark(k);
    return true;
  }

  /// Segment i's jump pose touches: path[i] (not the start) pushed, clear with its own
  /// offsets and path[i + 1]'s.
  bool PushJump(std::size_t i, const ContactSet& contacts) {
    if (i == 0 || pushes_ >= max_pushes_) return false;
    const Configuration contact = JumpPose(trial_[i], trial_[i + 1]);
    const Configuration own = trial_[i];
    const std::optional<Pose> pose = PushPose(contact, &own, contacts, i, removed_[i + 1], Margin());
    if (!pose) return false;
    SetRobot(i, *pose);
    Mark(i - 1);
    Mark(i);
    return true;
  }

  /// Segment i's jump pose touches: the touched parts keep path[i]'s offsets on into
  /// path[i + 1] (values the path has; the robot at path[i] is clear with them).
  bool Carry(std::size_t i, const ContactSet& contacts) {
    if (pushes_ >= max_pushes_) return false;
    Configuration carried = trial_[i + 1];
    for (const std::size_t q : contacts.active) carried.offsets[SlotOfPart(space_, q)] = trial_[i].offsets[SlotOfPart(space_, q)];
    if (carried.offsets == trial_[i + 1].offsets || Collides(JumpPose(trial_[i], carried))) return false;
    ++pushes_;
    trial_[i + 1].offsets = std::move(carried.offsets);
    Mark(i);
    Mark(i + 1);
    return true;
  }

  /// The pose at `contact` (on segment i at fraction t, base pose `base`) shifted as
  /// configuration k (i or i + 1) is from its base pose, when that clears it: the segment
  /// between them then repeats the unpushed motion, shifted.
  std::optional<Pose> ShiftLike(const Configuration& contact, const Pose& base, std::size_t k,
                                const ContactSet& contacts) {
    const Vector3d shift = trial_[k].robot.position - base_[k].robot.position;
    if (!(shift.norm() > 0.0)) return std::nullopt;
    Pose pose = contact.robot;
    pose.position = base.position + shift + Margin(streak_) * shift.normalized();
    if ((pose.position - contact.robot.position).norm() <= 0.25 * fine_) return std::nullopt;
    Configuration moved = contact;
    moved.robot = pose;
    if (!space_.Satisfies(moved) || !Clear(contact, contacts.active, pose) || Collides(moved)) return std::nullopt;
    ++pushes_;
    return pose;
  }

  /// A configuration inserted at fraction t of segment i and pushed: shifted as one of the
  /// segment's ends is when that clears it, else by Push.
  bool InsertAndPush(std::size_t i, double t, const ContactSet& contacts) {
    if (trial_.size() >= max_size_ || pushes_ >= max_pushes_) return false;
    Configuration c = space_.Interpolate(trial_[i], trial_[i + 1], t);
    const Vector3d hint = teleport_ ? removed_[i + 1] : Vector3d((1.0 - t) * removed_[i] + t * removed_[i + 1]);
    Configuration base = space_.Interpolate(base_[i], base_[i + 1], t);
    streak_ = inserted_ > 0 && i == last_inserted_ ? streak_ + 1 : 0;
    // A contact again on the segment just before the pose the last insertion placed: that
    // pose's shift, copied with the margin on top, would only grow by the margin per
    // insertion at the same place (a turned decoys-16 ran out of pushes so, 0.12 to 0.56 mm
    // over about 100 insertions), so the segment's start leads, then a push.
    const bool behind = inserted_ > 0 && i + 1 == last_inserted_;
    std::optional<Pose> pose = behind ? std::nullopt : ShiftLike(c, base.robot, i + 1, contacts);
    if (!pose) pose = ShiftLike(c, base.robot, i, contacts);
    if (!pose) pose = PushPose(c, nullptr, contacts, i, hint, Margin(streak_));
    if (!pose) return false;
    Configuration ce = space_.Interpolate(ceiling_[i], ceiling_[i + 1], t);
    c.robot = *pose;
    ce.robot = *pose;
    const auto at = static_cast<std::ptrdiff_t>(i + 1);
    last_inserted_ = i + 1;
    trial_.insert(trial_.begin() + at, std::move(c));
    base_.insert(base_.begin() + at, std::move(base));
    ceiling_.insert(ceiling_.begin() + at, std::move(ce));
    removed_.insert(removed_.begin() + at, hint);
    dirty_.insert(dirty_.begin() + at, 0);
    changed_.insert(changed_.begin() + at, 0);
    Mark(i);
    Mark(i + 1);
    ++inserted_;
    return true;
  }

  CollisionChecker& checker_;
  const ConfigSpace& space_;
  const Path& original_;
  Path trial_;
  Path base_;      ///< the robot poses before the pushes (inserted: interpolated), parallel
  Path ceiling_;
  std::size_t slot_;
  std::size_t part_;
  double resolution_;
  double fine_;
  const ZeroingOptions& options_;
  PenetrationDepthAnalyser* analyser_;
  const WorkBudget& budget_;
  ZeroingStats& stats_;
  bool teleport_;
  std::vector<char> robot_changed_;  ///< per configuration: its robot pose changed before the attempt
  std::vector<Vector3d> removed_;  ///< the part's offsets before step 1, parallel to trial_
  std::vector<char> dirty_;        ///< per segment: still to walk
  std::vector<char> changed_;      ///< per segment: changed by the attempt
  double cap_ = 0.0;
  std::size_t max_pushes_ = 0;
  std::size_t max_size_ = 0;
  std::size_t pushes_ = 0;
  std::size_t rotation_pushes_ = 0;
  std::size_t inserted_ = 0;
  /// Consecutive insertions each on the segment right after the one before (a contact
  /// creeping along a segment): the push margin doubles with each.
  int streak_ = 0;
  std::size_t last_inserted_ = 0;
  std::optional<Vector3d> preferred_;  ///< the first translation push's direction
};

/// The second attempt's path: every interior configuration of the stretch where `slot`
/// is displaced (one configuration more either side) turned to the nearer of the start's
/// and the goal's rotations, where it is then a point of the space clear of everything
/// with the part at rest. A tilt the search happened to give the robot is what keeps it
/// against a part in a narrow passage that it could pass upright. Returns which
/// configurations changed (none: no second attempt).
std::vector<char> Straighten(CollisionChecker& checker, const ConfigSpace& space, Path& path, Path& ceiling,
                             std::size_t slot, ZeroingStats& stats) {
  const std::size_t n = path.size();
  std::vector<char> changed(n, 0);
  std::size_t first = n, last = 0;
  for (std::size_t j = 0; j < n; ++j)
    if (!path[j].offsets[slot].isZero(0.0)) {
      first = std::min(first, j);
      last = j;
    }
  if (first == n || n < 3) return {};
  const std::size_t part = checker.ActiveParts()[slot];
  const Eigen::Quaterniond& start = path.front().robot.rotation;
  const Eigen::Quaterniond& goal = path.back().robot.rotation;
  bool any = false;
  for (std::size_t k = std::max<std::size_t>(1, first > 0 ? first - 1 : 0); k <= std::min(n - 2, last + 1); ++k) {
    const Eigen::Quaterniond& now = path[k].robot.rotation;
    const Eigen::Quaterniond& upright = now.angularDistance(start) <= now.angularDistance(goal) ? start : goal;
    if (now.angularDistance(upright) < 1e-9) continue;
    Configuration c = path[k];
    c.robot.rotation = upright;
    c.offsets[slot].setZero();
    ++stats.pose_queries;
    if (!space.Satisfies(c)) continue;
    // Touching the part itself is allowed: the attempt pushes the upright pose off it (a pose
    // that touches it only because of the tilt is the one that most needs turning).
    const ContactSet contacts = checker.Contacts(c);
    if (!contacts.passive.empty() ||
        std::any_of(contacts.active.begin(), contacts.active.end(), [&](std::size_t q) { return q != part; }))
      continue;
    path[k].robot.rotation = upright;
    ceiling[k].robot.rotation = upright;
    changed[k] = 1;
    any = true;
  }
  return any ? changed : std::vector<char>{};
}

}  // namespace

bool ZeroPartDisplacement(CollisionChecker& checker, const ConfigSpace& space, Path& path, Path& ceiling,
                          std::size_t slot, double resolution, const ZeroingOptions& options,
                          PenetrationDepthAnalyser* analyser, const WorkBudget& budget, ZeroingStats& stats) {
  NUDGE_DEMAND(resolution > 0.0 && slot < space.PartCount() && checker.ActiveParts().size() == space.PartCount() &&
                   ceiling.size() == path.size(),
               "ZeroPartDisplacement: bad resolution, slot, checker or ceiling");
  if (path.size() < 2) return false;
  const double fine = options.fine_resolution > 0.0 ? options.fine_resolution : resolution / 10.0;
  ++stats.parts_tried;
  const auto keep = [&](Zeroer& zeroer) {
    path = std::move(zeroer.TrialPath());
    ceiling = std::move(zeroer.TrialCeiling());
    ++stats.parts_zeroed;
    stats.pushes += zeroer.Pushes();
    stats.rotation_pushes += zeroer.RotationPushes();
    stats.configurations_inserted += zeroer.Inserted();
    return true;
  };
  {
    Zeroer zeroer(checker, space, path, ceiling, slot, resolution, fine, options, analyser, budget, stats);
    if (zeroer.Run()) return keep(zeroer);
  }
  if (!options.rotations || stats.ended_early) return false;
  // The second attempt: the robot upright about the part first (see Straighten).
  Path upright = path;
  Path upright_ceiling = ceiling;
  std::vector<char> changed = Straighten(checker, space, upright, upright_ceiling, slot, stats);
  if (changed.empty()) return false;
  ++stats.second_attempts;
  Zeroer zeroer(checker, space, upright, upright_ceiling, slot, resolution, fine, options, analyser, budget, stats,
                std::move(changed));
  if (!zeroer.Run()) return false;
  ++stats.upright_zeroed;
  return keep(zeroer);
}

ZeroingStats ZeroDisplacements(CollisionChecker& checker, const ConfigSpace& space, Path& path, Path& ceiling,
                               double resolution, const ZeroingOptions& options,
                               const std::function<PenetrationDepthAnalyser*()>& analyser,
                               const WorkBudget& budget) {
  ZeroingStats stats;
  if (path.size() < 2 || space.PartCount() == 0) return stats;
  PenetrationDepthAnalyser* depth = nullptr;
  bool asked = false;
  // Passes over the parts until one zeroes none (at most 3): a part zeroed later in a pass
  // can leave room for one that failed before it (the robot pushed off one decoy no longer
  // has to pass the next one where it did).
  for (int pass = 0; pass < 3 && !stats.ended_early; ++pass) {
    const std::size_t zeroed = stats.parts_zeroed;
    for (std::size_t slot = 0; slot < space.PartCount(); ++slot) {
      if (!(MaxNorm(path, slot) > 0.0)) continue;
      if (budget.Exhausted(stats.motion_checks)) {
        stats.ended_early = true;
        break;
      }
      if (!asked) {
        asked = true;
        if (analyser) depth = analyser();
      }
      const std::size_t tried = stats.parts_tried;
      ZeroPartDisplacement(checker, space, path, ceiling, slot, resolution, options, depth, budget, stats);
      if (pass > 0) stats.parts_tried = tried;  // parts, not attempts: tried in the first pass
    }
    if (stats.parts_zeroed == zeroed) break;
  }
  return stats;
}

}  // namespace nudge
