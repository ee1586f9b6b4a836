#include "core/path/path_shortcut.h"

#include <algorithm>
#include <vector>

#include "core/path/path_length.h"

namespace nudge {
namespace {

/// A point on the path: segment `segment` at fraction t in [0, 1].
struct PathPoint {
  std::size_t segment = 0;
  double t = 0.0;
};

/// The point at robot arc length s (0 <= s <= total) given the cumulative lengths.
PathPoint Locate(const std::vector<double>& cumulative, double s) {
  // cumulative[k] is the length up to waypoint k; segment i spans [cumulative[i], cumulative[i+1]].
  const std::size_t segments = cumulative.size() - 1;
  auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  std::size_t i = it == cumulative.begin() ? 0 : static_cast<std::size_t>(it - cumulative.begin()) - 1;
  if (i >= segments) i = segments - 1;
  const double span = cumulative[i + 1] - cumulative[i];
  const double t = span > 0.0 ? std::clamp((s - cumulative[i]) / span, 0.0, 1.0) : 0.0;
  return {i, t};
}

class Shortener {
 public:
  Shortener(CollisionChecker& checker, const ConfigSpace& space, double resolution,
            ShortcutStats& stats)
      : checker_(checker), space_(space), resolution_(resolution), stats_(stats) {}

  bool Free(const Configuration& a, const Configuration& b) {
    const MotionCheck m = checker_.CheckMotion(a, b, space_.InterpolationMode(), resolution_);
    ++stats_.motion_checks;
    stats_.poses_checked += static_cast<std::uint64_t>(m.poses_checked);
    return m.free;
  }

  /// One random attempt; true when a shortcut was kept.
  bool Attempt(Path& path, Rng& rng) {
    std::vector<double> cumulative(path.size(), 0.0);
    for (std::size_t k = 1; k < path.size(); ++k)
      cumulative[k] = cumulative[k - 1] + space_.RobotDistance(path[k - 1], path[k]);
    const double total = cumulative.back();
    double s0 = rng.Uniform(0.0, total);
    double s1 = rng.Uniform(0.0, total);
    if (s0 > s1) std::swap(s0, s1);
    PathPoint a = Locate(cumulative, s0);
    PathPoint b = Locate(cumulative, s1);
    if (a.segment == b.segment) return false;
    const Configuration& a0 = path[a.segment];
    const Configuration& a1 = path[a.segment + 1];
    const Configuration& b0 = path[b.segment];
    const Configuration& b1 = path[b.segment + 1];
    // Snap points within the resolution of a waypoint to it (no near-duplicate waypoints).
    const bool a_at_start = space_.RobotDistance(a0, space_.Interpolate(a0, a1, a.t)) <= resolution_;
    const bool a_at_end = !a_at_start && space_.RobotDistance(space_.Interpolate(a0, a1, a.t), a1) <= resolution_;
    const bool b_at_end = space_.RobotDistance(space_.Interpolate(b0, b1, b.t), b1) <= resolution_;
    const bool b_at_start = !b_at_end && space_.RobotDistance(b0, space_.Interpolate(b0, b1, b.t)) <= resolution_;

    // The replacement: path[0..first_kept] + inserted + path[resume..].
    std::size_t first_kept = a.segment;  // last waypoint kept before the shortcut
    std::vector<Configuration> inserted;
    if (a_at_end) {
      first_kept = a.segment + 1;
    } else if (!a_at_start) {
      inserted.push_back(space_.Interpolate(a0, a1, a.t));
    }
    std::size_t resume = b.segment + 1;  // first waypoint kept after the shortcut
    if (b_at_start) {
      resume = b.segment;
    } else if (!b_at_end) {
      inserted.push_back(space_.Interpolate(b0, b1, b.t));
    }
    if (resume <= first_kept) return false;
    if (resume == first_kept + 1 && inserted.empty()) return false;  // nothing skipped

    // The candidate stretch from path[first_kept] to path[resume].
    std::vector<Configuration> stretch;
    stretch.push_back(path[first_kept]);
    for (auto& c : inserted) stretch.push_back(c);
    stretch.push_back(path[resume]);
    double new_length = 0.0;
    for (std::size_t k = 0; k + 1 < stretch.size(); ++k)
      new_length += space_.RobotDistance(stretch[k], stretch[k + 1]);
    const double old_length = cumulative[resume] - cumulative[first_kept];
    if (!(new_length < old_length * (1.0 - 1e-12))) return false;

    // The straight motion is the one from the stretch's start, or from c_a, to the next
    // point (c_b, or path[resume]).
    const std::size_t from = a_at_start || a_at_end ? 0 : 1;
    if (!StretchFree(stretch)) {
      // Carrying the offsets: the robot makes the same straight motion with the parts
      // kept where they are at its start, then the parts jump with the robot at rest.
      // Same robot length, one more waypoint.
      Configuration carried = stretch[from + 1];
      carried.offsets = stretch[from].offsets;
      if (carried.offsets == stretch[from + 1].offsets) return false;
      stretch.insert(stretch.begin() + static_cast<std::ptrdiff_t>(from) + 1, carried);
      if (!StretchFree(stretch)) return false;
      ++stats_.carried;
    }

    Path out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(first_kept));
    for (auto& c : stretch) out.push_back(std::move(c));
    out.insert(out.end(), path.begin() + static_cast<std::ptrdiff_t>(resume) + 1, path.end());
    path = std::move(out);
    return true;
  }

  /// Whether every segment of the stretch is free, checked in path order.
  bool StretchFree(const std::vector<Configuration>& stretch) {
    for (std::size_t k = 0; k + 1 < stretch.size(); ++k)
      if (!Free(stretch[k], stretch[k + 1])) return false;
    return true;
  }

  /// Removes each waypoint whose neighbours connect directly; returns how many.
  int RemoveWaypoints(Path& path, const WorkBudget& budget) {
    int removed = 0;
    std::size_t i = 0;
    while (i + 2 < path.size()) {
      if (budget.Exhausted(stats_.motion_checks)) break;
      const double old_length = space_.RobotDistance(path[i], path[i + 1]) +
                                space_.RobotDistance(path[i + 1], path[i + 2]);
      const double new_length = space_.RobotDistance(path[i], path[i + 2]);
      if (new_length <= old_length && Free(path[i], path[i + 2])) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        ++removed;
      } else {
        ++i;
      }
    }
    return removed;
  }

 private:
  CollisionChecker& checker_;
  const ConfigSpace& space_;
  double resolution_;
  ShortcutStats& stats_;
};

}  // namespace

ShortcutStats ShortcutPath(CollisionChecker& checker, const ConfigSpace& space, Path& path,
                           double resolution, Rng& rng, const ShortcutOptions& options,
                           const WorkBudget& budget) {
  ShortcutStats stats;
  stats.waypoints_before = path.size();
  stats.length_before = RobotPathLength(space, path);
  Shortener shortener(checker, space, resolution, stats);
  const int attempts =
      options.attempts > 0
          ? options.attempts
          : std::min(600, 50 + 5 * static_cast<int>(std::min<std::size_t>(path.size(), 1000)));
  int failures_in_a_row = 0;
  for (int k = 0; k < attempts && path.size() >= 3; ++k) {
    if (budget.Exhausted(stats.motion_checks)) break;
    if (stats.length_before <= 0.0) break;
    ++stats.attempts;
    if (shortener.Attempt(path, rng)) {
      ++stats.accepted;
      failures_in_a_row = 0;
    } else if (++failures_in_a_row >= options.max_failures_in_a_row) {
      break;
    }
  }
  if (options.remove_waypoints) stats.waypoints_removed = shortener.RemoveWaypoints(path, budget);
  stats.waypoints_after = path.size();
  stats.length_after = RobotPathLength(space, path);
  return stats;
}

}  // namespace nudge
