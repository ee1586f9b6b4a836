#include "render/removal_region_outline.h"

#include <cmath>

#include "core/scene/removal_goal.h"
#include "core/util/number_format.h"
#include "render/colour.h"

namespace nudge::render {
namespace {

Polyline Loop(std::vector<Eigen::Vector3d> corners, double radius) {
  Polyline line;
  line.colour = Palette::kRegion;
  line.radius = radius;
  corners.push_back(corners.front());
  line.points = std::move(corners);
  return line;
}

/// Two unit vectors perpendicular to d and to each other (the axes other than d's for an
/// axis direction).
void Perpendiculars(const Eigen::Vector3d& d, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  Eigen::Index largest = 0;
  d.cwiseAbs().maxCoeff(&largest);
  u = Eigen::Vector3d::Unit((largest + 1) % 3);
  u = (u - u.dot(d) * d).normalized();
  v = d.cross(u).normalized();
}

}  // namespace

RegionOutline RemovalRegionOutline(const Scene& scene, double radius, double arrow_length) {
  RegionOutline out;
  if (!scene.removal) return out;
  const RemovalRegion region = RemovalRegion::FromScene(scene);
  const Aabb& box = region.AssemblyBox();
  if (box.Empty()) return out;
  const std::string margin = FormatSignificant(region.Margin(), 3) + " " + UnitsName(scene.units);
  if (const auto& direction = region.Direction()) {
    const Eigen::Vector3d& d = *direction;
    Eigen::Vector3d u, v;
    Perpendiculars(d, u, v);
    const Eigen::Vector3d centre = box.Centre(), half = 0.5 * box.Size();
    const Eigen::Vector3d on_plane = centre + (region.BoundaryAlong() - d.dot(centre)) * d;
    const double hu = half.dot(u.cwiseAbs()), hv = half.dot(v.cwiseAbs());
    out.lines.push_back(Loop({on_plane - hu * u - hv * v, on_plane + hu * u - hv * v, on_plane + hu * u + hv * v,
                              on_plane - hu * u + hv * v},
                             radius));
    Arrow arrow;
    arrow.from = on_plane;
    arrow.to = on_plane + arrow_length * d;
    arrow.colour = Palette::kRegion;
    arrow.radius = radius;
    out.arrows.push_back(arrow);
    out.legend = "removal region: the robot's box beyond this plane (parts' extent + " + margin + ")";
    return out;
  }
  const Eigen::Vector3d lo = box.min.array() - region.Margin(), hi = box.max.array() + region.Margin();
  const auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  };
  out.lines.push_back(Loop({corner(0), corner(1), corner(3), corner(2)}, radius));
  out.lines.push_back(Loop({corner(4), corner(5), corner(7), corner(6)}, radius));
  for (int i = 0; i < 4; ++i) {
    Polyline edge;
    edge.colour = Palette::kRegion;
    edge.radius = radius;
    edge.points = {corner(i), corner(i + 4)};
    out.lines.push_back(edge);
  }
  out.legend = "removal region: the robot's box outside the parts' box grown by " + margin;
  return out;
}

}  // namespace nudge::render
