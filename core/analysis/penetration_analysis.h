#pragma once
// The penetration-depth post-pass (issue 5): along a solution path, sampled as the
// planner checks it, the translational penetration depth of the robot into each active
// part at its original, undisplaced pose: how far the design would have to change for
// this path to pass without the part moving. The depth at one configuration, a bracket
// [lower, upper] around PD, is core/space/depth_query.h's (collision/ implements it). Since the
// path is free with part p at offset c.offsets[slot], PD <= |offset| there: the
// displacement the path used bounds the depth, and the play bounds the displacement.
//
// Along a path: path[0], then on each segment i the poses CheckMotion checks: first the
// jump pose when the segment has one (core/space/interpolation.h HasJumpPose: with teleportation
// the robot still at path[i]'s pose and the parts already at path[i + 1]'s offsets, the
// limit t -> 0+; sampled at t = 0 of segment i), then the poses t = k / n, k = 1..n, with
// n = MotionSteps(path[i], path[i + 1], robot radius, resolution, mode) (offsets as the
// interpolation mode gives them: with teleportation path[i + 1]'s for every t > 0). The
// jump pose adds no robot pose (its depth is path[i]'s), but it pairs that depth with
// path[i + 1]'s offsets: without it a path whose parts jump away too early, touching the
// robot only there, would pass the bound check below. The maxima are over these samples: a bracket of the
// largest sampled depth, located where the upper bound is largest. The sweep computes the
// exact bracket only (DepthDetail::kBracket); at each part's located maximum the depth is
// computed again with kFull: Bullet's EPA on every penetrating pair, validated against the
// exact value (the flags count what it got wrong there), and the upper bound confirmed by
// an exact collision query. Running EPA and the query at every sample cost 2 to 10 times
// more (the EPA retries on flush faces dominate) for flags nobody reads away from the
// maximum.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/space/configuration.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"
#include "core/space/stop_condition.h"

namespace nudge {

/// The depth of one part at one sample of the post-pass, for charts along the path.
struct DepthSample {
  double at = 0.0;     ///< path position: segment index + t (0 = path[0], path.size()-1 = the end)
  double lower = 0.0;  ///< the bracket there
  double upper = 0.0;
  double used = 0.0;   ///< |offset| of the part there, as the path interpolates it
};

/// One active part over a path.
struct PartPenetration {
  std::string name;
  std::size_t part_index = 0;  ///< into Scene::parts
  double play = 0.0;
  double max_lower = 0.0;      ///< largest lower bound over the samples
  double max_upper = 0.0;      ///< largest upper bound over the samples
  std::size_t at_path_index = 0;  ///< segment of the sample with max_upper (0 for path[0])
  /// Its t on that segment (1: path[index + 1]; 0: path[0] when index is 0, or the
  /// segment's jump pose, which comes after the pose t = 1 of the segment before).
  double at_fraction = 0.0;
  Eigen::Vector3d escape_direction = Eigen::Vector3d::Zero();  ///< there
  double used_displacement = 0.0;  ///< |offset| of the part there, as the path interpolates it
  Eigen::Vector3d used_offset = Eigen::Vector3d::Zero();
  std::size_t samples_penetrating = 0;
  /// Samples where lower > used displacement (beyond the contact tolerance): the path was
  /// not free there, or the depth is wrong. 0 on a valid path.
  std::size_t samples_exceeding_used = 0;
  /// Largest |offset| of the part over the samples, and samples where it exceeds the play
  /// (beyond the tolerance): 0 on a path of the space.
  double max_used = 0.0;
  std::size_t samples_exceeding_play = 0;
  /// PD <= used displacement <= play held at every sample, within the tolerance: no sample
  /// exceeds either bound (lower <= |offset| there, |offset| <= play).
  bool bound_holds = true;
  bool exact = true;           ///< every sample's bracket closed (lower == upper)
  bool confirmed = true;       ///< the upper bound at the maximum confirmed by the exact query
  bool upper_from_checker = false;  ///< the exact query set the upper bound at the maximum
  std::size_t uncertified_pairs = 0;  ///< over all samples
  /// Bullet's EPA at the maximum (PartDepth's counters there).
  std::size_t epa_runs = 0, epa_unreliable = 0, epa_inconsistent = 0, epa_corrected = 0,
              epa_still_wrong = 0;
  /// Every sample in path order (what the report's chart of depth, used displacement and
  /// play along the path draws). Not written into report.json.
  std::vector<DepthSample> profile;
};

struct PathPenetration {
  std::vector<PartPenetration> parts;  ///< Scene::ActivePartIndices() order
  std::size_t samples = 0;             ///< configurations analysed
  double resolution = 0.0;
  double tolerance = 0.0;              ///< of the bound checks (scene units)
  double time_s = 0.0;                 ///< wall-clock time of the pass
  /// The stop ended the pass before its last sample: the maxima cover only a prefix of
  /// the path, so they are no answer (callers drop the pass).
  bool cut_short = false;
};

/// The post-pass over `path` (see the header comment). The analyser must have been built
/// from `scene`; every configuration needs one offset per active part. `tolerance`: how
/// much lower may exceed the used displacement before a sample counts as exceeding it
/// (scene units; the collision checker's contact tolerance is the natural choice).
PathPenetration AnalysePathPenetration(PenetrationDepthAnalyser& analyser, const Scene& scene,
                                       const Path& path, ObstacleInterpolation mode,
                                       double resolution, double tolerance = 0.0,
                                       const StopSignal& stop = {});

/// parts[] entries for report.json: {name, play, penetration_depth: PenetrationDepthJson}.
nlohmann::json ToJson(const PartPenetration& part);
/// The object under parts[].penetration_depth: {max_lower, max_upper, at_path_index,
/// at_fraction, escape_direction, used_displacement, used_offset, max_used,
/// samples_penetrating, samples_exceeding_used, samples_exceeding_play, bound_holds, exact,
/// confirmed, flags: {...}}.
nlohmann::json PenetrationDepthJson(const PartPenetration& part);
nlohmann::json ToJson(const PathPenetration& pass);

}  // namespace nudge
