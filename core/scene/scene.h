#pragma once
// The scene model: an assembly task with one moving part (the robot), the parts it must
// not touch, and the active parts that may be displaced within a ball of radius play.
// Built from a YAML scene (scene_file.h) or an OMPL.app problem (ompl_cfg.h).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/mesh_loader.h"
#include "core/scene/planner_options.h"
#include "core/scene/removal_goal.h"
#include "core/scene/step_reader.h"
#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"
#include "core/util/units.h"

namespace nudge {

/// A rigid body's geometry with where it came from.
struct Body {
  std::string name;
  TriangleMesh mesh;                            ///< local frame, scale applied
  std::vector<std::filesystem::path> mesh_files;  ///< as resolved (absolute or relative to cwd)
  MeshLoadStats stats;                          ///< summed over mesh_files
  std::vector<CadMeshSource> cad_sources;       ///< the mesh_files that are STEP/IGES, tessellated
};

struct Robot : Body {
  Pose start;  ///< X_W(robot) at start
  /// X_W(robot) at the goal; with a removal goal (Scene::removal) the pose of the region
  /// nearest the start (RemovalGoalPose), which the pictures and `check` show.
  Pose goal;
  /// Radius about the robot's reference point (its local origin) of the ball holding it;
  /// bounds the motion of any robot point under a rotation.
  double BoundingRadius() const { return mesh.RadiusAbout(); }
};

struct Part : Body {
  Pose pose;          ///< X_WP at its original (undisplaced) position
  double play = 0.0;  ///< > 0: active, may translate anywhere in a ball of this radius
  /// The scene's `color` (sRGB in [0, 1]; `nudge import` writes the CAD file's): how the
  /// pictures draw the part when it is passive. Unset: the passive role colour.
  std::optional<Eigen::Vector3d> color;
  bool Active() const { return play > 0.0; }
  /// World-frame box of the part at its original pose.
  Aabb WorldBounds() const;
};

/// Box that the robot's reference point may visit.
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool from_file = false;  ///< false: the default of the scene format
};

/// Where a value of the scene was given: a key of the file at a 1-based line, or a
/// command-line option (`--active`, no line).
struct ValueOrigin {
  std::string key;
  std::optional<int> line;
};

struct Scene {
  std::string name;
  std::filesystem::path source_file;
  Units units = Units::kUnspecified;
  Robot robot;
  std::vector<Part> parts;
  Bounds bounds;
  PlannerOptions planner;  ///< the file's `planner:` block over the defaults
  /// `goal: {remove: ...}`: any pose of the removal region is a goal (core/scene/removal_goal.h).
  std::optional<RemovalGoal> removal;
  /// `suspects: {except: [...]}`: the parts `--suspects all:PLAY` leaves as they are.
  std::vector<std::string> suspects_except;
  /// Where the values that set the resolution were given, for a message refusing it after
  /// reading (core/analysis/motion_limits.h): by key path, "robot.mesh", "robot.scale",
  /// "parts[i].play", "planner.resolution", when the file has them (a play that
  /// `--active` set: key "--active").
  std::map<std::string, ValueOrigin> origins;

  /// Indices into `parts` of the active parts, in file order.
  std::vector<std::size_t> ActivePartIndices() const;
  /// Index of the part with this name, or -1.
  int FindPart(const std::string& name) const;
};

/// World box of a body's mesh under a pose.
Aabb WorldBounds(const TriangleMesh& mesh, const Pose& X_WB);

/// The scene format's default bounds: the bounding box of the whole scene at start and
/// goal (every part, and the robot at both poses), enlarged by the robot's bounding radius
/// on every side.
Bounds DefaultBounds(const Scene& scene);

}  // namespace nudge
