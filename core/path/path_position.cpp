#include "core/path/path_position.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/path/path_length.h"
#include "core/util/demand.h"

namespace nudge {

std::optional<PathPosition> ParsePathPosition(const std::string& text, Units units, std::string& error) {
  const std::string unit = UnitsName(units);
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  const std::string rest(end);
  const std::string expected = "expected a configuration index (3), a percentage of the path (40%) or a distance "
                               "along it in " + unit + " (12.5" + unit + "), got \"" + text + "\"";
  if (end == begin || !std::isfinite(v) || v < 0.0) {
    error = expected;
    return std::nullopt;
  }
  if (rest.empty()) {
    if (v != std::floor(v) || text.find_first_not_of("0123456789") != std::string::npos) {
      error = expected + " (an index is a whole number; add % or " + unit + ")";
      return std::nullopt;
    }
    return PathPosition{PathPosition::Kind::kIndex, v};
  }
  if (rest == "%") {
    if (v > 100.0) {
      error = "a percentage of the path must be at most 100%, got \"" + text + "\"";
      return std::nullopt;
    }
    return PathPosition{PathPosition::Kind::kFraction, v / 100.0};
  }
  if (rest == unit) return PathPosition{PathPosition::Kind::kDistance, v};
  error = expected;
  return std::nullopt;
}

double DistanceAlong(const ConfigSpace& space, const Path& path, const PathPosition& at) {
  const double length = RobotPathLength(space, path);
  switch (at.kind) {
    case PathPosition::Kind::kIndex: {
      const auto index = static_cast<std::size_t>(at.value);
      NUDGE_DEMAND(index < path.size(), "DistanceAlong: index outside the path");
      return RobotPathLength(space, Path(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(index) + 1));
    }
    case PathPosition::Kind::kFraction: return std::clamp(at.value, 0.0, 1.0) * length;
    case PathPosition::Kind::kDistance: return std::clamp(at.value, 0.0, length);
  }
  return 0.0;
}

Configuration ConfigurationAtDistance(const ConfigSpace& space, const Path& path, double s) {
  NUDGE_DEMAND(!path.empty(), "ConfigurationAtDistance: empty path");
  double travelled = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double d = space.RobotDistance(path[i], path[i + 1]);
    if (s <= travelled) return path[i];
    if (s < travelled + d) return space.Interpolate(path[i], path[i + 1], (s - travelled) / d);
    travelled += d;
  }
  return path.back();
}

}  // namespace nudge
