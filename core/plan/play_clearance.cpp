#include "core/plan/play_clearance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/util/demand.h"

namespace nudge {

PlayClearance FindClearingOffset(CollisionChecker& checker, const Scene& scene,
                                 const Configuration& c, std::size_t part_index,
                                 int directions) {
  const auto& active = checker.ActiveParts();
  const auto slot_it = std::find(active.begin(), active.end(), part_index);
  NUDGE_DEMAND(part_index < scene.parts.size() && slot_it != active.end(),
               "FindClearingOffset: part " + std::to_string(part_index) + " is not an active part");
  NUDGE_DEMAND(directions >= 1, "FindClearingOffset: " + std::to_string(directions) +
                                    " directions to try, at least 1 needed");
  const std::size_t slot = static_cast<std::size_t>(slot_it - active.begin());
  const double play = scene.parts[part_index].play;

  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(static_cast<std::size_t>(directions) + 1);
  const Eigen::Vector3d away =
      scene.parts[part_index].WorldBounds().Centre() + c.offsets[slot] - c.robot.position;
  if (away.norm() > 0.0) dirs.push_back(away.normalized());
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < directions; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / directions;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    dirs.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }

  PlayClearance out;
  Configuration trial = c;
  for (double fraction : {1.0, 0.75, 0.5, 0.25}) {
    for (const auto& d : dirs) {
      trial.offsets[slot] = fraction * play * d;
      ++out.offsets_tried;
      if (!checker.TouchesPart(trial, part_index)) {
        out.cleared = true;
        out.offset = trial.offsets[slot];
        return out;
      }
    }
  }
  return out;
}

}  // namespace nudge
