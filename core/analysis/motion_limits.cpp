#include "core/analysis/motion_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/util/input_error.h"
#include "core/space/interpolation.h"
#include "core/analysis/local_optimiser.h"
#include "core/path/path_postprocess.h"
#include "core/plan/planner.h"
#include "core/util/number_format.h"

namespace nudge {
namespace {

std::string Number(double value) { return FormatSignificant(value, 3); }

/// Three significant digits, rounded up: a finest resolution given back as it is printed
/// must be accepted.
std::string NumberRoundedUp(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return Number(value);
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 2.0);
  return Number(std::ceil(value * (1.0 + 1e-9) / unit) * unit);
}

double LargestPlay(const Scene& scene) {
  double largest = 0.0;
  for (const Part& part : scene.parts)
    if (part.Active()) largest = std::max(largest, part.play);
  return largest;
}

/// Where the scene file gave `key`, as an origin (no line when it did not).
ResolutionOrigin FromScene(const Scene& scene, const std::string& key, std::string how) {
  ResolutionOrigin out{scene.source_file.string(), std::nullopt, key, std::move(how)};
  const auto it = scene.origins.find(key);
  if (it != scene.origins.end()) {
    out.key = it->second.key;
    out.line = it->second.line;
    if (out.key.rfind("--", 0) == 0) out.file.clear();  // a command-line option
  }
  return out;
}

ResolutionOrigin RobotOrigin(const Scene& scene, const std::string& how) {
  if (scene.origins.count("robot.scale")) return FromScene(scene, "robot.scale", how);
  if (scene.origins.count("robot.mesh")) return FromScene(scene, "robot.mesh", how);
  return FromScene(scene, "robot", how);
}

}  // namespace

int FinestCheckFactor() {
  return std::max({1, PostProcessOptions{}.verification_factor, LocalOptimiserOptions{}.verification_factor});
}

double LongestMotion(const Scene& scene, ObstacleInterpolation mode) {
  const double diagonal = (scene.bounds.max - scene.bounds.min).norm();
  double longest = diagonal + std::numbers::pi * scene.robot.BoundingRadius();
  if (mode == ObstacleInterpolation::kLinear) longest += 2.0 * LargestPlay(scene);
  return longest * (1.0 + 1e-6);
}

double FinestResolution(const Scene& scene, ObstacleInterpolation mode) {
  return LongestMotion(scene, mode) * FinestCheckFactor() / static_cast<double>(kMaxMotionPoses);
}

ResolutionOrigin OriginOfResolution(const Scene& scene, const PlannerOptions& options,
                                    bool resolution_on_command_line, const std::string& plays_key) {
  if (resolution_on_command_line) return {"", std::nullopt, "--resolution", ""};
  if (options.resolution && scene.planner.resolution && *options.resolution == *scene.planner.resolution)
    return FromScene(scene, "planner.resolution", "");
  if (options.resolution && *options.resolution != DefaultResolution(scene))
    return {scene.source_file.string(), std::nullopt, "resolution", "the resolution given"};
  // DefaultResolution's binding term (core/plan/planner.h).
  const double radius = scene.robot.BoundingRadius();
  double resolution = radius / 100.0;
  std::optional<std::size_t> binding;
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    if (scene.parts[i].Active() && scene.parts[i].play / 10.0 < resolution) {
      resolution = scene.parts[i].play / 10.0;
      binding = i;
    }
  if (!(resolution > 0.0))
    return RobotOrigin(scene, "the default resolution, a thousandth of the scene's size (the robot has radius 0)");
  if (!binding)
    return RobotOrigin(scene, "the default resolution, the robot's bounding radius " + Number(radius) + " / 100");
  const Part& part = scene.parts[*binding];
  const std::string how = "the default resolution, play / 10 of part \"" + part.name + "\" (play " +
                          Number(part.play) + ")";
  if (!plays_key.empty()) return {"", std::nullopt, plays_key, how};
  return FromScene(scene, "parts[" + std::to_string(*binding) + "].play", how);
}

void CheckResolution(const Scene& scene, ObstacleInterpolation mode, double resolution,
                     const ResolutionOrigin& origin) {
  const std::string u = UnitsName(scene.units);
  const std::string value = (origin.how.empty() ? "" : origin.how + " = ") + Number(resolution) + " " + u;
  const auto fail = [&](const std::string& message) {
    throw InputError(origin.file, origin.line, origin.key, value + message);
  };
  if (!(resolution > 0.0) || !std::isfinite(resolution)) fail(": a resolution must be a finite number > 0");
  const double longest = LongestMotion(scene, mode);
  if (!std::isfinite(longest))
    fail(": the scene's longest motion (the bounds' diagonal + pi x the robot's radius) is not finite");
  const int factor = FinestCheckFactor();
  if (StepsFor(longest, resolution / factor) <= kMaxMotionPoses) return;
  std::string parts = "the bounds' diagonal " + Number((scene.bounds.max - scene.bounds.min).norm()) +
                      " + pi x the robot's radius " + Number(scene.robot.BoundingRadius());
  if (mode == ObstacleInterpolation::kLinear && LargestPlay(scene) > 0.0)
    parts += " + twice the largest play " + Number(LargestPlay(scene)) + " (linear interpolation)";
  fail(" is too fine for this scene: its longest motion, " + Number(longest) + " " + u + " (" + parts +
       "), would need " + Number(longest / (resolution / factor)) + " poses at the " + std::to_string(factor) +
       "x finer re-verification, more than the " + Number(static_cast<double>(kMaxMotionPoses)) +
       " poses one motion may have; the finest resolution for this scene is " +
       NumberRoundedUp(FinestResolution(scene, mode)) + " " + u);
}

double CheckedResolution(const Scene& scene, const PlannerOptions& options, bool resolution_on_command_line,
                         const std::string& plays_key) {
  const double resolution = options.resolution.value_or(DefaultResolution(scene));
  CheckResolution(scene, options.interpolation, resolution,
                  OriginOfResolution(scene, options, resolution_on_command_line, plays_key));
  return resolution;
}

std::string ActiveResolutionNote(const Scene& scene, const PlannerOptions& options, const ResolutionOrigin& origin) {
  if (origin.key != "--active" || options.resolution) return "";
  const double resolution = DefaultResolution(scene);
  const double robot_default = scene.robot.BoundingRadius() / 100.0;
  if (!(resolution < robot_default)) return "";
  const std::string u = UnitsName(scene.units);
  return "--active lowers the default resolution to " + Number(resolution) + " " + u + " (" + origin.how +
         ") from " + Number(robot_default) + " " + u + " (the robot's radius / 100): the search checks " +
         Number(robot_default / resolution) + " times finer and may take that much longer; give --resolution to choose";
}

std::string DescribeResolution(const Scene& scene, const PlannerOptions& options, const ResolutionOrigin& origin) {
  const std::string u = UnitsName(scene.units);
  const double resolution = options.resolution.value_or(DefaultResolution(scene));
  std::string where = origin.key;
  if (origin.line) where += " at line " + std::to_string(*origin.line);
  return Number(resolution) + " " + u + " (" + (origin.how.empty() ? "" : origin.how + ": ") + where +
         "); the finest this scene allows is " + NumberRoundedUp(FinestResolution(scene, options.interpolation)) +
         " " + u + " (longest motion " + Number(LongestMotion(scene, options.interpolation)) + " " + u + ")";
}

}  // namespace nudge
