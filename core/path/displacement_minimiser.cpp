#include "core/path/displacement_minimiser.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/space/interpolation.h"

namespace nudge {
namespace {

class Minimiser {
 public:
  Minimiser(CollisionChecker& checker, const ConfigSpace& space, Path& path, double resolution,
            double tolerance, MinimiserStats& stats)
      : checker_(checker),
        space_(space),
        path_(path),
        resolution_(resolution),
        tolerance_(tolerance),
        teleport_(space.InterpolationMode() == ObstacleInterpolation::kTeleport),
        stats_(stats) {
    if (checker.ActiveParts().size() != space.PartCount()) {
      std::fprintf(stderr, "nudge: MinimiseDisplacements: checker and space disagree on the active parts\n");
      std::abort();
    }
  }

  /// One pass over the path; returns whether some offset changed by more than the tolerance.
  bool Pass(const WorkBudget& budget, bool with_seeds) {
    bool changed = false;
    for (std::size_t j = 0; j < path_.size(); ++j) {
      for (std::size_t p = 0; p < space_.PartCount(); ++p) {
        if (budget.Exhausted(stats_.motion_checks)) return false;
        changed |= MinimiseOne(j, p, with_seeds);
      }
    }
    return changed;
  }

 private:
  /// Whether the path stays valid with configuration j's offset of part p set to o, given
  /// that it is valid now. Leaves the offset at o.
  bool Valid(std::size_t j, std::size_t p, const Eigen::Vector3d& o) {
    ++stats_.evaluations;
    path_[j].offsets[p] = o;
    const std::size_t part = checker_.ActiveParts()[p];
    if (j == 0) {
      ++stats_.poses_checked;
      if (checker_.TouchesPart(path_[0], part)) return false;
    }
    if (teleport_) {
      return j == 0 || SegmentClearOfPart(j - 1, part);
    }
    if (j > 0 && !SegmentFree(j - 1)) return false;
    if (j + 1 < path_.size() && !SegmentFree(j)) return false;
    return true;
  }

  bool SegmentFree(std::size_t i) {
    const MotionCheck m =
        checker_.CheckMotion(path_[i], path_[i + 1], space_.InterpolationMode(), resolution_);
    ++stats_.motion_checks;
    stats_.poses_checked += static_cast<std::uint64_t>(m.poses_checked);
    return m.free;
  }

  /// Segment i at exactly CheckMotion's poses (the jump pose included), against one part only.
  bool SegmentClearOfPart(std::size_t i, std::size_t part) {
    ++stats_.motion_checks;
    const Configuration& a = path_[i];
    const Configuration& b = path_[i + 1];
    const ObstacleInterpolation mode = space_.InterpolationMode();
    if (HasJumpPose(a, b, mode)) {
      ++stats_.poses_checked;
      if (checker_.TouchesPart(JumpPose(a, b), part)) return false;
    }
    const std::int64_t n = MotionSteps(a, b, checker_.RobotRadius(), resolution_, mode);
    if (n > kMaxMotionPoses) return false;  // as CheckMotion: never free
    for (std::int64_t k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      ++stats_.poses_checked;
      if (checker_.TouchesPart(Interpolate(a, b, t, mode), part)) return false;
    }
    return true;
  }

  /// Bisects lambda in [lo, hi] where Make(hi) is valid and Make(lo) is taken to fail;
  /// `scale` turns a bracket in lambda into scene units. Leaves the offset at Make(hi) and
  /// returns hi.
  template <typename MakeOffset>
  double Bisect(std::size_t j, std::size_t p, double lo, double hi, double scale, MakeOffset make) {
    while ((hi - lo) * scale > tolerance_) {
      const double mid = 0.5 * (lo + hi);
      if (Valid(j, p, make(mid))) hi = mid;
      else lo = mid;
    }
    path_[j].offsets[p] = make(hi);
    return hi;
  }

  /// Steps 2 and 3 from the (valid) offset now at configuration j, part p.
  void Shrink(std::size_t j, std::size_t p) {
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d base = path_[j].offsets[p];
      const double value = base[axis];
      if (value == 0.0) continue;
      Eigen::Vector3d zeroed = base;
      zeroed[axis] = 0.0;
      if (Valid(j, p, zeroed)) continue;
      auto make = [base, axis, value](double lambda) {
        Eigen::Vector3d o = base;
        o[axis] = lambda * value;
        return o;
      };
      Bisect(j, p, 0.0, 1.0, std::abs(value), make);
    }
    const Eigen::Vector3d base = path_[j].offsets[p];
    if (!base.isZero(0.0)) {
      auto make = [base](double s) -> Eigen::Vector3d { return s * base; };
      Bisect(j, p, 0.0, 1.0, base.norm(), make);
    }
  }

  bool MinimiseOne(std::size_t j, std::size_t p, bool with_seeds) {
    const Eigen::Vector3d start = path_[j].offsets[p];
    if (start.isZero(0.0)) return false;
    if (Valid(j, p, Eigen::Vector3d::Zero())) {
      ++stats_.offsets_zeroed;
      return true;
    }
    path_[j].offsets[p] = start;
    Shrink(j, p);
    if (with_seeds) {
      // Other starting points, shrunk the same way, the shortest result kept: the offset
      // turned onto each axis direction (same length), and this part's offsets at the
      // other configurations.
      Eigen::Vector3d best = path_[j].offsets[p];
      std::vector<Eigen::Vector3d> seeds;
      const double length = best.norm();
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {1.0, -1.0}) {
          Eigen::Vector3d seed = Eigen::Vector3d::Zero();
          seed[axis] = sign * length;
          seeds.push_back(seed);
        }
      for (std::size_t k = 0; k < path_.size(); ++k)
        if (k != j) seeds.push_back(path_[k].offsets[p]);
      for (const Eigen::Vector3d& seed : seeds) {
        const double n = seed.norm();
        if (!(n > 0.0) || n > length || (seed - best).norm() <= tolerance_) continue;
        if (!Valid(j, p, seed)) continue;
        Shrink(j, p);
        if (path_[j].offsets[p].norm() < best.norm() - tolerance_) best = path_[j].offsets[p];
      }
      path_[j].offsets[p] = best;
    }
    const Eigen::Vector3d& end = path_[j].offsets[p];
    if (end.isZero(0.0)) {
      ++stats_.offsets_zeroed;
      return true;
    }
    const bool shrunk = end.norm() < start.norm();
    if (shrunk) ++stats_.offsets_shrunk;
    return (end - start).norm() > tolerance_;
  }

  CollisionChecker& checker_;
  const ConfigSpace& space_;
  Path& path_;
  double resolution_;
  double tolerance_;
  bool teleport_;
  MinimiserStats& stats_;
};

}  // namespace

MinimiserStats MinimiseDisplacements(CollisionChecker& checker, const ConfigSpace& space,
                                     Path& path, double resolution, const MinimiserOptions& options,
                                     const WorkBudget& budget) {
  MinimiserStats stats;
  stats.tolerance = options.tolerance > 0.0 ? options.tolerance : resolution / 20.0;
  if (path.empty() || space.PartCount() == 0) return stats;
  Minimiser minimiser(checker, space, path, resolution, stats.tolerance, stats);
  for (int pass = 0; pass < std::max(1, options.max_passes); ++pass) {
    if (budget.Exhausted(stats.motion_checks)) break;
    ++stats.passes;
    if (!minimiser.Pass(budget, options.seeds && pass == 0)) break;
  }
  return stats;
}

}  // namespace nudge
