#include "core/path/path_verifier.h"

namespace nudge {

PathVerification VerifyPath(CollisionChecker& checker, const ConfigSpace& space, const Path& path,
                            double resolution) {
  PathVerification out;
  if (path.empty()) {
    out.valid = false;
    return out;
  }
  bool all_in_space = true;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!space.Satisfies(path[i])) {
      out.defects.push_back({PathDefect::Kind::kOutsideSpace, i, 0.0, {}});
      all_in_space = false;
    }
  }
  // The checker aborts on malformed configurations (wrong offset count, non-unit
  // quaternion): a path outside the space is reported, not queried.
  if (!all_in_space) {
    out.valid = false;
    return out;
  }
  ++out.poses_checked;
  if (checker.InCollision(path[0]))
    out.defects.push_back({PathDefect::Kind::kStartInCollision, 0, 0.0, checker.Contacts(path[0])});
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const MotionCheck m =
        checker.CheckMotion(path[i], path[i + 1], space.InterpolationMode(), resolution);
    ++out.motion_checks;
    out.poses_checked += static_cast<std::uint64_t>(m.poses_checked);
    if (m.cut_short) {
      out.cut_short = true;
      break;
    }
    if (!m.free)
      out.defects.push_back(
          {PathDefect::Kind::kSegmentInCollision, i, m.contact_fraction, m.contacts});
  }
  out.valid = out.defects.empty() && !out.cut_short;
  return out;
}

}  // namespace nudge
