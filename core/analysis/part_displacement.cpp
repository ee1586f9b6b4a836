#include "core/analysis/part_displacement.h"
#include "core/util/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/util/demand.h"

namespace nudge {

std::vector<PartDisplacement> SummariseDisplacements(const Scene& scene, const Path& path,
                                                     double resolution) {
  const std::vector<std::size_t> active = scene.ActivePartIndices();
  std::vector<PartDisplacement> out;
  for (std::size_t q = 0; q < active.size(); ++q) {
    PartDisplacement d;
    d.part_index = active[q];
    d.name = scene.parts[active[q]].name;
    d.play = scene.parts[active[q]].play;
    out.push_back(d);
  }
  for (std::size_t j = 0; j < path.size(); ++j) {
    NUDGE_DEMAND(path[j].offsets.size() == active.size(),
                 "SummariseDisplacements: configuration " + std::to_string(j) + " has " +
                     std::to_string(path[j].offsets.size()) + " offsets, the scene " +
                     std::to_string(active.size()) + " active parts");
    for (std::size_t q = 0; q < active.size(); ++q) {
      const double n = path[j].offsets[q].norm();
      if (n > out[q].max_displacement) {
        out[q].max_displacement = n;
        out[q].displacement_at_max = path[j].offsets[q];
        out[q].configuration_at_max = j;
      }
    }
  }
  for (auto& d : out) {
    d.moved = d.max_displacement > 0.0;
    d.below_resolution = d.moved && d.max_displacement <= resolution;
  }
  return out;
}

std::string DescribeDirection(const Eigen::Vector3d& displacement) {
  const double n = displacement.norm();
  if (!(n > 0.0)) return "none";
  const Eigen::Vector3d u = displacement / n;
  static constexpr const char* kAxes[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(u[axis]) >= 0.9) return std::string(u[axis] > 0 ? "+" : "-") + kAxes[axis];
  auto f = [](double v) {
    return std::abs(v) < 5e-4 ? std::string("0") : FormatSignificant(v, 3);
  };
  return "[" + f(u.x()) + ", " + f(u.y()) + ", " + f(u.z()) + "]";
}

}  // namespace nudge
