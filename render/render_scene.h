#pragma once
// What a picture shows, as plain data: meshes (each stored once, drawn any number of
// times at world poses), arrows, polylines (drawn as thin tubes), the camera and the
// background. Built from core types by render/scene_view.h; drawn by a Renderer
// (render/renderer.h). Nothing here depends on the backend.
//
// Objects with colour.a < 1 are translucent: a renderer draws every opaque object first,
// then the translucent ones sorted back to front without writing depth, so that a ghost
// never hides what is behind it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"
#include "render/camera.h"
#include "render/colour.h"

namespace nudge::render {

enum class Shading {
  kFlat,    ///< one normal per triangle: crisp edges, right for machined parts
  kSmooth,  ///< normals averaged over triangles meeting at a vertex within the crease angle
};

struct RenderObject {
  std::size_t mesh = 0;  ///< index into RenderScene::meshes
  Pose pose;             ///< X_WM: the mesh's local frame in the world
  Colour colour;
  Shading shading = Shading::kFlat;
  /// Drawn after everything else, over it (an x-ray ghost: an active part's original pose
  /// stays visible where the robot now is).
  bool on_top = false;
};

struct Arrow {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  Colour colour;
  double radius = 0.1;  ///< of the shaft; the head is 2.5 times wider
  /// Drawn after everything else without the depth test, so that an arrow inside a part
  /// (a displacement from its original centre) still shows.
  bool on_top = false;
};

struct Polyline {
  std::vector<Eigen::Vector3d> points;
  Colour colour;
  double radius = 0.05;  ///< of the tube
};

struct RenderScene {
  std::vector<TriangleMesh> meshes;
  std::vector<RenderObject> objects;
  std::vector<Arrow> arrows;
  std::vector<Polyline> polylines;
  Camera camera;
  Colour background = {1.0, 1.0, 1.0, 1.0};
  /// When set, a section box: only what lies inside this world box is drawn, objects cut
  /// open at its faces (a close-up shows a long channel only around the part it is
  /// about). Must not be empty.
  std::optional<Aabb> section;
  double crease_angle_deg = 30.0;  ///< for Shading::kSmooth

  /// Adds a mesh, returns its index.
  std::size_t AddMesh(TriangleMesh mesh) {
    meshes.push_back(std::move(mesh));
    return meshes.size() - 1;
  }
  /// World box of every object, arrow and polyline (empty when there is nothing).
  Aabb WorldBounds() const;
  std::size_t TriangleCount() const;  ///< of the objects (arrows and tubes not counted)
};

}  // namespace nudge::render
