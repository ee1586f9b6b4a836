#include "render/render_scene.h"

#include "core/scene/scene.h"

namespace nudge::render {

Aabb RenderScene::WorldBounds() const {
  Aabb box;
  for (const RenderObject& o : objects) box.Extend(nudge::WorldBounds(meshes.at(o.mesh), o.pose));
  for (const Arrow& a : arrows) {
    box.Extend(a.from);
    box.Extend(a.to);
  }
  for (const Polyline& l : polylines)
    for (const Eigen::Vector3d& p : l.points) box.Extend(p);
  return box;
}

std::size_t RenderScene::TriangleCount() const {
  std::size_t n = 0;
  for (const RenderObject& o : objects) n += meshes.at(o.mesh).TriangleCount();
  return n;
}

}  // namespace nudge::render
