#include "core/analysis/least_displacement.h"

#include <algorithm>

#include "core/path/path_verifier.h"

namespace nudge {

Path CapOffsets(const Path& path, std::size_t offset_index, double cap) {
  Path out = path;
  for (Configuration& c : out) {
    Eigen::Vector3d& offset = c.offsets.at(offset_index);
    const double n = offset.norm();
    if (n > cap) offset *= cap / n;
  }
  return out;
}

LeastDisplacement FindLeastDisplacements(CollisionChecker& checker, const ConfigSpace& space, const Path& path,
                                         double resolution, double fine_resolution, const StopSignal& stop) {
  const std::size_t parts = path.empty() ? 0 : path.front().offsets.size();
  LeastDisplacement out;
  out.caps.assign(parts, std::nullopt);
  const StopSignal callers_stop = checker.Stop();
  checker.SetStop(stop);
  // Accepted: verified and not cut short (a check the stop ended is no verdict).
  auto passes = [&](const Path& p, double at) {
    ++out.verifications;
    const PathVerification v = VerifyPath(checker, space, p, at);
    if (v.cut_short) out.cut_short = true;
    return v.valid;
  };
  for (std::size_t q = 0; q < parts && !out.cut_short; ++q) {
    double largest = 0.0;
    for (const Configuration& c : path) largest = std::max(largest, c.offsets[q].norm());
    if (!(largest > 0.0)) {
      out.caps[q] = 0.0;
      continue;
    }
    double lo = 0.0, hi = largest;  // hi passes (the path itself); lo is not known to
    if (passes(CapOffsets(path, q, 0.0), resolution)) hi = 0.0;
    while (hi - lo > resolution && !out.cut_short && !stop.Stopped()) {
      const double mid = 0.5 * (lo + hi);
      (passes(CapOffsets(path, q, mid), resolution) ? hi : lo) = mid;
    }
    if (out.cut_short || stop.Stopped()) {
      out.cut_short = true;
      break;
    }
    // Re-verified as the reported path was; a cap that fails there gives the path's own.
    if (hi < largest && !passes(CapOffsets(path, q, hi), fine_resolution)) hi = largest;
    if (out.cut_short) break;
    out.caps[q] = hi;
  }
  checker.SetStop(callers_stop);
  return out;
}

}  // namespace nudge
