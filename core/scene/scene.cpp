#include "core/scene/scene.h"

namespace nudge {

Aabb WorldBounds(const TriangleMesh& mesh, const Pose& X_WB) {
  Aabb box;
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t) box.Extend(X_WB * mesh.vertices[i]);
  return box;
}

Aabb Part::WorldBounds() const { return nudge::WorldBounds(mesh, pose); }

std::vector<std::size_t> Scene::ActivePartIndices() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].Active()) out.push_back(i);
  return out;
}

int Scene::FindPart(const std::string& name) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return static_cast<int>(i);
  return -1;
}

Bounds DefaultBounds(const Scene& scene) {
  Aabb box;
  for (const auto& part : scene.parts) box.Extend(part.WorldBounds());
  box.Extend(WorldBounds(scene.robot.mesh, scene.robot.start));
  box.Extend(WorldBounds(scene.robot.mesh, scene.robot.goal));
  const double r = scene.robot.BoundingRadius();
  Bounds b;
  b.min = box.min.array() - r;
  b.max = box.max.array() + r;
  b.from_file = false;
  return b;
}

}  // namespace nudge
