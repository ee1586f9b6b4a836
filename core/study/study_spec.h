#pragma once
// What defines a study: its arguments, stored as DIR/study.json. A rerun into the same
// DIR must give the same arguments (it then resumes: core/study/study_session.h); a difference
// is named by the option that differs ("--plays: 3,2 here, 3,2,1 in DIR/study.json").
//
// study.json:
//   {"format": "nudge-study 1",
//    "arguments": {scene_file, active, suspects, plays, variants, runs, seed, shard, collision,
//                  planner: {time_limit_s, max_iterations, resolution, range, goal_bias,
//                            obstacle_weight, obstacle_sampler, robot_sampler,
//                            interpolation, extend, bidirectional, translate_when_blocked,
//                            goal_connect, threads}},
//    "scene": {name, units, parts: [{name, play}]},   the reference: the scene's own plays
//    "run": {nudge_version, jobs, ompl_log}}           informative, may differ on rerun
// "arguments" and "scene" are compared; "run" is not (--jobs does not change any trial).
// A play level of the study sets every active part's play to that value (scene units);
// "scene.parts" keeps the plays of the scene file for reference.

#include <optional>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene/planner_options.h"
#include "core/study/study_grid.h"

namespace nudge {

struct StudyPart {
  std::string name;
  double play = 0.0;  ///< the scene's own play
};

/// A removal goal's region as the study's scene resolved it (core/scene/removal_goal.h):
/// recorded in study.json's scene and in the OMPL log's experiment properties.
struct StudyRemovalGoal {
  std::optional<std::array<double, 3>> direction;  ///< none: `remove: {}` (clear on any axis)
  double margin = 0.0;                             ///< scene units, the default resolved
};

struct StudySpec {
  std::string scene_file;
  std::vector<std::string> active;  ///< --active NAME:PLAY as given
  std::string suspects;             ///< --suspects all:PLAY as given; empty: not given
  StudyGrid grid;
  Shard shard;
  std::string collision = "bullet";
  /// The planner settings every variant starts from (the scene's planner block and the
  /// options given); the "configured" variant runs them as they are.
  PlannerOptions planner;

  std::string scene_name;
  std::string units = "units";
  std::vector<StudyPart> parts;  ///< active parts, offset order
  std::optional<StudyRemovalGoal> removal;  ///< the scene's goal is a region; none: a pose

  std::string nudge_version;
  int jobs = 1;
  std::string ompl_log;
};

struct Scene;

/// The scene's removal region (its direction and margin, the default resolved); none for a
/// pose goal.
std::optional<StudyRemovalGoal> StudyRemovalOf(const Scene& scene);

nlohmann::json ToJson(const StudySpec& spec);
/// Throws InputError naming `file` and the key for a study.json that is not one.
StudySpec StudySpecFromJson(const nlohmann::json& j, const std::string& file);

/// The differences between two specs' "arguments" and "scene" (see the header comment),
/// each naming the option ("--plays", "--max-iterations", "SCENE", ...) with both values
/// (`a` first). With ignore_shard, --shard is not compared (merging shards).
std::vector<std::string> SpecDifferences(const StudySpec& a, const StudySpec& b, bool ignore_shard);


}  // namespace nudge
