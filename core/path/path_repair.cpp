#include "core/path/path_repair.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <utility>
#include <vector>

#include "core/space/interpolation.h"

namespace nudge {
namespace {

class Repairer {
 public:
  Repairer(CollisionChecker& checker, const ConfigSpace& space, Path& path, Path& ceiling,
           double fine, const RepairOptions& options, RepairStats& stats)
      : checker_(checker),
        space_(space),
        path_(path),
        ceiling_(ceiling),
        fine_(fine),
        options_(options),
        teleport_(space.InterpolationMode() == ObstacleInterpolation::kTeleport),
        stats_(stats) {}

  MotionCheck Check(const Configuration& a, const Configuration& b) {
    const MotionCheck m = checker_.CheckMotion(a, b, space_.InterpolationMode(), fine_);
    ++stats_.motion_checks;
    stats_.poses_checked += static_cast<std::uint64_t>(m.poses_checked);
    return m;
  }

  bool RepairSegment(std::size_t i) {
    for (int step = 0; step < options_.max_steps_per_segment; ++step) {
      const MotionCheck m = Check(path_[i], path_[i + 1]);
      if (m.free) return true;
      if (m.cut_short) return false;  // the checker's stop: no more checks will answer
      if (m.contacts.OnlyActive()) {
        // A delayed jump moves no part further, so it goes first.
        if (teleport_ && DelayJump(i, m.contacts, m.contact_fraction)) return true;
        if (RegrowForSegment(i, m.contacts)) continue;
      }
      return Detour(i, m.contact_fraction);
    }
    return Check(path_[i], path_[i + 1]).free;
  }

  bool RepairStart(const ContactSet& contacts) {
    if (!contacts.OnlyActive()) return false;
    auto ok = [this]() {
      ++stats_.poses_checked;
      if (checker_.InCollision(path_[0])) return false;
      return teleport_ || path_.size() < 2 || Check(path_[0], path_[1]).free;
    };
    return Regrow({0}, OffsetIndices(contacts), ok);
  }

 private:
  std::vector<std::size_t> OffsetIndices(const ContactSet& contacts) const {
    std::vector<std::size_t> out;
    const auto& active = checker_.ActiveParts();
    for (std::size_t part : contacts.active)
      for (std::size_t q = 0; q < active.size(); ++q)
        if (active[q] == part) out.push_back(q);
    return out;
  }

  /// The offset of part q at configuration k grown by g from `current` towards the
  /// ceiling and then along the ceiling's direction, capped at the play.
  Eigen::Vector3d Grown(const Eigen::Vector3d& current, std::size_t k, std::size_t q, double g) const {
    const Eigen::Vector3d& ceil = ceiling_[k].offsets[q];
    const double play = space_.Play(q);
    const double to_ceiling = (ceil - current).norm();
    if (g <= to_ceiling) return current + (ceil - current) * (g / to_ceiling);
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
    if (ceil.norm() > 0.0) dir = ceil.normalized();
    else if (current.norm() > 0.0) dir = current.normalized();
    const Eigen::Vector3d beyond = ceil + dir * (g - to_ceiling);
    const double n = beyond.norm();
    return n > play ? Eigen::Vector3d(beyond * (play / n)) : beyond;
  }

  /// Grows the offsets of parts `parts` at configurations `configs` by g = r_f 2^d until
  /// `accept` says yes; restores
  /// them and returns false when no growth helps.
  bool Regrow(const std::vector<std::size_t>& configs, const std::vector<std::size_t>& parts,
              const std::function<bool()>& accept) {
    if (parts.empty()) return false;
    std::vector<std::pair<std::size_t, std::size_t>> slots;
    std::vector<Eigen::Vector3d> original;
    for (std::size_t k : configs)
      for (std::size_t q : parts) {
        slots.emplace_back(k, q);
        original.push_back(path_[k].offsets[q]);
      }
    for (int d = 0; d <= options_.growth_doublings; ++d) {
      const double g = fine_ * std::ldexp(1.0, d);
      bool any_change = false;
      for (std::size_t s = 0; s < slots.size(); ++s) {
        const auto [k, q] = slots[s];
        const Eigen::Vector3d grown = Grown(original[s], k, q, g);
        if ((grown - path_[k].offsets[q]).norm() > 0.0) any_change = true;
        path_[k].offsets[q] = grown;
      }
      if (!any_change && d > 0) break;  // every offset is at its cap
      if (!any_change) continue;
      bool in_space = true;
      for (std::size_t k : configs) in_space &= space_.Satisfies(path_[k]);
      if (in_space && accept()) {
        for (std::size_t s = 0; s < slots.size(); ++s) {
          const auto [k, q] = slots[s];
          if (path_[k].offsets[q] != original[s]) ++stats_.offsets_regrown;
        }
        return true;
      }
    }
    for (std::size_t s = 0; s < slots.size(); ++s) path_[slots[s].first].offsets[slots[s].second] = original[s];
    return false;
  }

  bool RegrowForSegment(std::size_t i, const ContactSet& contacts) {
    std::vector<std::size_t> configs{i + 1};
    if (!teleport_) configs = {i, i + 1};
    const std::vector<std::size_t> parts = OffsetIndices(contacts);
    auto accept = [&]() {
      // The changed configurations' other segments must stay free (linear interpolation
      // only: with teleportation path[i + 1]'s offsets are used by segment i alone).
      if (!teleport_) {
        if (i == 0) {
          ++stats_.poses_checked;
          if (checker_.InCollision(path_[0])) return false;
        }
        if (i > 0 && !Check(path_[i - 1], path_[i]).free) return false;
        if (i + 2 < path_.size() && !Check(path_[i + 1], path_[i + 2]).free) return false;
      }
      const MotionCheck m = Check(path_[i], path_[i + 1]);
      if (m.free) return true;
      if (m.cut_short) return false;  // the checker's stop: no more checks will answer
      for (std::size_t part : m.contacts.active)
        if (std::find(contacts.active.begin(), contacts.active.end(), part) != contacts.active.end())
          return false;
      return true;  // those parts are cleared; what is touched now is another part
    };
    if (!teleport_) return Regrow(configs, parts, accept);

    // With teleportation, a second candidate: the parts keep path[i]'s offsets over the
    // segment (no jump there). Whichever of it and the growth clears the parts with the
    // shorter offsets is kept.
    Configuration& b = path_[i + 1];
    const std::vector<Eigen::Vector3d> before = b.offsets;
    auto longest = [&]() {
      double n = 0.0;
      for (std::size_t q : parts) n = std::max(n, b.offsets[q].norm());
      return n;
    };
    bool keep_ok = false;
    double keep_norm = 0.0;
    bool differs = false;
    for (std::size_t q : parts) differs |= b.offsets[q] != path_[i].offsets[q];
    if (differs) {
      for (std::size_t q : parts) b.offsets[q] = path_[i].offsets[q];
      keep_ok = accept();
      keep_norm = longest();
      b.offsets = before;
    }
    const std::size_t regrown_before = stats_.offsets_regrown;
    const bool grow_ok = Regrow(configs, parts, accept);
    if (keep_ok && (!grow_ok || keep_norm < longest())) {
      stats_.offsets_regrown = regrown_before;
      for (std::size_t q : parts) {
        if (b.offsets[q] != path_[i].offsets[q]) ++stats_.offsets_regrown;
        b.offsets[q] = path_[i].offsets[q];
      }
      return true;
    }
    return grow_ok;
  }

  /// With teleportation: the contacted parts keep path[i]'s offsets while the robot
  /// moves on to a waypoint at fraction s of the segment, and jump to path[i + 1]'s there
  /// (s = 2, 4, 8, ... times the contact fraction, at least two fine steps, below 1).
  bool DelayJump(std::size_t i, const ContactSet& contacts, double t) {
    const ObstacleInterpolation mode = space_.InterpolationMode();
    const Configuration& a = path_[i];
    const Configuration& b = path_[i + 1];
    const std::vector<std::size_t> parts = OffsetIndices(contacts);
    const std::int64_t n = MotionSteps(a, b, checker_.RobotRadius(), fine_, mode);
    for (double s = 2.0 * std::max(t, 1.0 / static_cast<double>(n)); s < 1.0; s *= 2.0) {
      Configuration m = b;
      m.robot = Interpolate(a, b, s, mode).robot;
      Configuration m_ceiling = ceiling_[i + 1];
      m_ceiling.robot = m.robot;
      for (std::size_t q : parts) {
        m.offsets[q] = a.offsets[q];
        m_ceiling.offsets[q] = ceiling_[i].offsets[q];
      }
      if (!space_.Satisfies(m)) continue;
      if (!Check(a, m).free || !Check(m, b).free) continue;
      path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(i) + 1, m);
      ceiling_.insert(ceiling_.begin() + static_cast<std::ptrdiff_t>(i) + 1, m_ceiling);
      ++stats_.jumps_delayed;
      return true;
    }
    return false;
  }

  bool Detour(std::size_t i, double t) {
    const ObstacleInterpolation mode = space_.InterpolationMode();
    const Configuration base = Interpolate(path_[i], path_[i + 1], t, mode);
    const Configuration ceiling_base = Interpolate(ceiling_[i], ceiling_[i + 1], t, mode);
    for (int d = 0; d <= options_.detour_doublings; ++d) {
      const double m = fine_ * std::ldexp(1.0, d);
      for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
          Configuration c = base;
          c.robot.position[axis] += sign * m;
          if (!space_.Satisfies(c)) continue;
          if (!Check(path_[i], c).free || !Check(c, path_[i + 1]).free) continue;
          Configuration c_ceiling = ceiling_base;
          c_ceiling.robot = c.robot;
          path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(i) + 1, c);
          ceiling_.insert(ceiling_.begin() + static_cast<std::ptrdiff_t>(i) + 1, c_ceiling);
          ++stats_.waypoints_inserted;
          return true;
        }
      }
    }
    return false;
  }

  CollisionChecker& checker_;
  const ConfigSpace& space_;
  Path& path_;
  Path& ceiling_;
  double fine_;
  const RepairOptions& options_;
  bool teleport_;
  RepairStats& stats_;
};

}  // namespace

RepairStats RepairPath(CollisionChecker& checker, const ConfigSpace& space, Path& path,
                       Path& ceiling, double fine_resolution, const RepairOptions& options,
                       const StopSignal& stop) {
  if (ceiling.size() != path.size()) {
    std::fprintf(stderr, "nudge: RepairPath: ceiling and path differ in length\n");
    std::abort();
  }
  RepairStats stats;
  Repairer repairer(checker, space, path, ceiling, fine_resolution, options, stats);
  auto verify = [&]() {
    PathVerification v = VerifyPath(checker, space, path, fine_resolution);
    stats.motion_checks += v.motion_checks;
    stats.poses_checked += v.poses_checked;
    return v;
  };
  PathVerification v = verify();
  for (int round = 0; round < std::max(1, options.max_rounds) && !v.valid; ++round) {
    if (stop.Interrupted() || v.cut_short || path.empty()) break;
    ++stats.rounds;
    bool hopeless = false;
    for (const PathDefect& defect : v.defects)
      if (defect.kind == PathDefect::Kind::kOutsideSpace) hopeless = true;
    if (hopeless) break;
    for (auto it = v.defects.rbegin(); it != v.defects.rend(); ++it) {
      if (stop.Interrupted() || checker.Stop().Stopped()) break;
      ++stats.segments_failed;
      const bool ok = it->kind == PathDefect::Kind::kStartInCollision
                          ? repairer.RepairStart(it->contacts)
                          : repairer.RepairSegment(it->index);
      if (ok) ++stats.segments_repaired;
    }
    v = verify();
  }
  stats.repaired = v.valid;
  stats.final_verification = std::move(v);
  return stats;
}

}  // namespace nudge
