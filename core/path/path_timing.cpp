#include "core/path/path_timing.h"

#include <algorithm>

#include "core/space/interpolation.h"

namespace nudge {

std::vector<double> PathTimes(const Path& path, double robot_radius, ObstacleInterpolation mode) {
  if (path.empty()) return {};
  const std::size_t segments = path.size() - 1;
  std::vector<double> sweep(segments, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < segments; ++i) {
    sweep[i] = MotionSweepBound(path[i], path[i + 1], robot_radius, mode);
    total += sweep[i];
  }
  std::vector<double> duration(segments, segments > 0 ? kPathPlayTime / static_cast<double>(segments) : 0.0);
  if (total > 0.0) {
    const double threshold = 1e-9 * total;
    const auto standing =
        static_cast<double>(std::count_if(sweep.begin(), sweep.end(), [&](double s) { return s <= threshold; }));
    const double pause = standing > 0.0 ? std::min(kStandingPause, 0.25 * kPathPlayTime / standing) : 0.0;
    const double speed = total / (kPathPlayTime - standing * pause);
    for (std::size_t i = 0; i < segments; ++i) duration[i] = sweep[i] <= threshold ? pause : sweep[i] / speed;
  }
  std::vector<double> times(path.size(), 0.0);
  for (std::size_t i = 0; i < segments; ++i) times[i + 1] = times[i] + duration[i];
  if (segments > 0) times.back() = kPathPlayTime;  // the sum's rounding
  return times;
}

}  // namespace nudge
