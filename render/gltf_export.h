#pragma once
// path.glb: a scene and a path as binary glTF 2.0 (written with tinygltf), so that any glTF
// viewer (Blender, a browser, the report page's viewer) shows the assembly and plays the
// motion.
//
// Nodes: one root, "world (z up)", turning nudge's z-up world into glTF's y-up (-90 degrees
// about x; Blender turns it back on import); under it one node per body, named as in the
// scene: the robot first, then every part in scene order. Each carries its mesh (positions
// as 32-bit floats, 32-bit indices, no normals: viewers shade flat), its pose as
// translation and rotation, a material of its role's colour (render/colour.h: robot blue,
// active parts orange, passive parts grey and partly transparent; double sided, since
// meshes may be open) and extras {"nudge_role": "robot" | "active" | "passive", "play"}.
//
// Animation "path" (when the path has two configurations or more), timed by PathTimes
// (core/path/path_timing.h: constant speed, 10 s in all): the robot's translation and
// rotation at every configuration, LINEAR (glTF's rotation LINEAR is slerp, as nudge
// interpolates; successive quaternions are given with a non-negative dot product so that
// slerp takes the short way, as nudge's does); each active part's translation (its pose's
// position plus its offset), LINEAR with linear obstacle interpolation, and with
// teleportation STEP keys: the part keeps a configuration's offset until, one thousandth of
// the next segment's time after it starts, it takes that segment's end offset (nudge: at
// every t > 0 of a motion the parts hold the target's offsets).
//
// Size: the whole file holds at most `triangle_budget` triangles. When the scene has more,
// each body above its share (budget times its part of the scene's triangles, at least
// 1000) is simplified for display by vertex clustering (render/mesh_clustering.h) and its
// node's extras say so ("simplified_from", "cluster_cell"); 24 bytes per triangle, so the
// default budget of 400 000 keeps path.glb under about 10 MB.

#include <cstddef>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/space/plan_result.h"
#include "core/util/stop_signal.h"

namespace nudge::render {

struct GltfExportOptions {
  std::size_t triangle_budget = 400'000;
  /// Asked before each body and every 65,536 vertices, triangles or keys (a scene with a
  /// million-triangle part takes seconds): once it is reached, PathGlb throws StopRequested
  /// and nothing is returned (`nudge plan` then writes no path.glb: docs/report-format.md).
  StopSignal stop;
};

struct GltfExportStats {
  std::size_t triangles_in = 0;   ///< of the scene's bodies
  std::size_t triangles_out = 0;  ///< written
  std::vector<std::string> simplified;  ///< names of the bodies simplified for the budget
};

/// The bytes of the .glb file. The path's configurations must have one offset per active
/// part (else it aborts); an empty path gives the scene at the start pose, no animation.
/// Throws StopRequested when options.stop is reached before the file is complete.
std::string PathGlb(const Scene& scene, const Path& path, ObstacleInterpolation mode,
                    const GltfExportOptions& options = {}, GltfExportStats* stats = nullptr);

}  // namespace nudge::render
