#pragma once
// A place along a path, as `nudge render --at` takes it (issue 22: any point of the path,
// not only its stored configurations):
//   "3"        configuration 3 (0-based), as stored
//   "40%"      40 % of the robot's path length (RobotPathLength) from the start
//   "12.5mm"   12.5 scene units of the robot's path length from the start; the unit is the
//              scene's, as UnitsName spells it ("mm", "cm", "m", "in", or "units" for an
//              OMPL.app problem)
// Between two stored configurations the path is interpolated as the planner checked it
// (ConfigSpace::Interpolate: the robot moves linearly and turns at constant rate, which
// keeps RobotDistance linear in t; with teleportation the parts hold the segment's end).

#include <optional>
#include <string>

#include "core/space/config_space.h"
#include "core/space/plan_result.h"
#include "core/util/units.h"

namespace nudge {

struct PathPosition {
  enum class Kind { kIndex, kFraction, kDistance };
  Kind kind = Kind::kIndex;
  double value = 0.0;  ///< the index, the fraction in [0, 1], or the distance (>= 0)
};

/// Parses the spellings of the header comment; nullopt with `error` set ("expected ...")
/// when `text` is none of them, or gives a negative number or a percentage above 100.
std::optional<PathPosition> ParsePathPosition(const std::string& text, Units units, std::string& error);

/// The robot path length from the start to `at` (an index must be a configuration of
/// `path`, a fraction or distance is clamped to the path).
double DistanceAlong(const ConfigSpace& space, const Path& path, const PathPosition& at);

/// The configuration at distance `s` from the start along `path` (non-empty), clamped to
/// [0, RobotPathLength]; at a stored configuration's distance, that configuration.
Configuration ConfigurationAtDistance(const ConfigSpace& space, const Path& path, double s);

}  // namespace nudge
