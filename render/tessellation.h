#pragma once
// Geometry the renderer derives from a RenderScene: per-corner normals of a mesh (flat or
// smooth), and the triangle meshes of arrows and tubes. Plain CPU code, no GL: the
// backends upload what these return.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"
#include "render/render_scene.h"

namespace nudge::render {

/// Three vertices per triangle, each x, y, z, nx, ny, nz as floats, in the mesh's frame.
/// Flat: every corner takes its triangle's unit normal. Smooth: a corner takes the
/// area-weighted mean of the normals of the triangles sharing its position (vertices at
/// equal coordinates are one) whose normal is within `crease_angle_deg` of its own
/// triangle's. Degenerate triangles get a zero normal (the shader copes).
std::vector<float> ShadedVertices(const TriangleMesh& mesh, Shading shading, double crease_angle_deg);

/// An arrow from `from` to `to` in world coordinates: a cylinder of radius `radius` and a
/// cone 2.5 times wider, as long as min(40% of the arrow, 8 radii). Empty for a zero arrow.
TriangleMesh ArrowMesh(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius,
                       int segments = 24);
/// A tube of radius `radius` along the points: a cylinder per segment and a small sphere
/// at each point, so corners have no gaps. Empty for no points.
TriangleMesh TubeMesh(const std::vector<Eigen::Vector3d>& points, double radius, int segments = 12);

}  // namespace nudge::render
