#include "core/analysis/size_mismatch.h"

#include <algorithm>
#include <vector>

#include "core/util/number_format.h"

namespace nudge {

std::string SizeMismatchWarning(const Scene& scene) {
  std::vector<double> diagonals;
  for (const Part& part : scene.parts) {
    const Aabb box = part.WorldBounds();
    if (!box.Empty()) diagonals.push_back((box.max - box.min).norm());
  }
  const double robot = 2.0 * scene.robot.BoundingRadius();
  if (diagonals.empty() || !(robot > 0.0)) return "";
  std::nth_element(diagonals.begin(), diagonals.begin() + diagonals.size() / 2, diagonals.end());
  const double parts = diagonals[diagonals.size() / 2];
  if (!(parts > 0.0)) return "";
  const double ratio = std::max(robot / parts, parts / robot);
  if (ratio <= kSizeMismatchRatio) return "";
  const std::string u = scene.units == Units::kUnspecified ? "units" : UnitsName(scene.units);
  return "the robot " + scene.robot.name + " is " + FormatSignificant(ratio, 3) + " times " +
         (robot < parts ? "smaller" : "larger") + " than the parts (robot size " + FormatSignificant(robot, 3) + " " +
         u + ", a typical part " + FormatSignificant(parts, 3) + " " + u +
         "): a unit slip in a mesh? Check `units:` and each mesh's `scale:`";
}

}  // namespace nudge
