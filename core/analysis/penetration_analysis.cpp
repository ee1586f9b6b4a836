#include "core/analysis/penetration_analysis.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/space/interpolation.h"
#include "core/util/json_values.h"

namespace nudge {

PathPenetration AnalysePathPenetration(PenetrationDepthAnalyser& analyser, const Scene& scene,
                                       const Path& path, ObstacleInterpolation mode,
                                       double resolution, double tolerance, const StopSignal& stop) {
  if (!(resolution > 0.0)) {
    std::fprintf(stderr, "AnalysePathPenetration: resolution must be positive\n");
    std::abort();
  }
  const auto start = std::chrono::steady_clock::now();
  PathPenetration out;
  out.resolution = resolution;
  out.tolerance = tolerance;
  const std::vector<std::size_t>& active = analyser.ActiveParts();
  for (const std::size_t i : active) {
    PartPenetration p;
    p.name = scene.parts[i].name;
    p.part_index = i;
    p.play = scene.parts[i].play;
    out.parts.push_back(p);
  }
  const double radius = scene.robot.BoundingRadius();

  std::vector<Configuration> at_max(active.size());
  const auto analyse = [&](const Configuration& c, std::size_t segment, double t) {
    if (out.cut_short || (out.cut_short = stop.Stopped())) return;
    ++out.samples;
    const double at = static_cast<double>(segment) + t;
    for (std::size_t slot = 0; slot < active.size(); ++slot) {
      PartPenetration& p = out.parts[slot];
      const PartDepth d = analyser.Depth(c, active[slot], DepthDetail::kBracket);
      const double used = c.offsets[slot].norm();
      p.max_lower = std::max(p.max_lower, d.lower);
      if (out.samples == 1 || d.upper > p.max_upper) {
        p.max_upper = std::max(p.max_upper, d.upper);
        p.at_path_index = segment;
        p.at_fraction = t;
        p.escape_direction = d.escape_direction;
        p.used_displacement = used;
        p.used_offset = c.offsets[slot];
        at_max[slot] = c;
      }
      if (d.upper > 0.0) ++p.samples_penetrating;
      if (d.lower > used + tolerance) ++p.samples_exceeding_used;
      p.max_used = std::max(p.max_used, used);
      if (used > p.play + tolerance + 1e-9 * p.play) ++p.samples_exceeding_play;
      p.profile.push_back({at, d.lower, d.upper, used});
      p.exact = p.exact && d.upper - d.lower <= 1e-9 * std::max(1.0, d.upper);
      p.uncertified_pairs += static_cast<std::size_t>(d.uncertified_pairs);
    }
  };

  if (!path.empty()) analyse(path.front(), 0, 0.0);
  for (std::size_t i = 0; i + 1 < path.size() && !out.cut_short; ++i) {
    // The jump pose first, as CheckMotion checks it: the robot still at path[i], the parts
    // already at path[i + 1]'s offsets (t = 0+).
    if (HasJumpPose(path[i], path[i + 1], mode)) analyse(JumpPose(path[i], path[i + 1]), i, 0.0);
    // n <= kMaxMotionPoses: the path passed CheckMotion at this resolution or a finer one.
    const std::int64_t n = MotionSteps(path[i], path[i + 1], radius, resolution, mode);
    for (std::int64_t k = 1; k <= n && !out.cut_short; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      analyse(k == n ? path[i + 1] : Interpolate(path[i], path[i + 1], t, mode), i, t);
    }
  }
  // The full query at each part's maximum: EPA's record and the exact confirmation.
  for (std::size_t slot = 0; slot < active.size() && !path.empty() && !out.cut_short; ++slot) {
    PartPenetration& p = out.parts[slot];
    if (p.max_upper <= 0.0) continue;
    const PartDepth d = analyser.Depth(at_max[slot], active[slot], DepthDetail::kFull);
    p.max_upper = std::max(p.max_upper, d.upper);
    p.escape_direction = d.escape_direction;
    p.exact = p.exact && d.upper - d.lower <= 1e-9 * std::max(1.0, d.upper);
    p.confirmed = d.confirmed;
    p.upper_from_checker = d.upper_from_checker;
    p.epa_runs = static_cast<std::size_t>(d.epa_runs);
    p.epa_unreliable = static_cast<std::size_t>(d.epa_unreliable);
    p.epa_inconsistent = static_cast<std::size_t>(d.epa_inconsistent);
    p.epa_corrected = static_cast<std::size_t>(d.epa_corrected);
    p.epa_still_wrong = static_cast<std::size_t>(d.epa_still_wrong);
  }
  for (PartPenetration& p : out.parts)
    p.bound_holds = p.samples_exceeding_used == 0 && p.samples_exceeding_play == 0 &&
                    p.max_lower <= p.max_upper + tolerance;
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

nlohmann::json ToJson(const PartPenetration& p) {
  return {{"name", p.name}, {"play", p.play}, {"penetration_depth", PenetrationDepthJson(p)}};
}

nlohmann::json PenetrationDepthJson(const PartPenetration& p) {
  return {{"max_lower", p.max_lower},
        {"max_upper", p.max_upper},
        {"at_path_index", p.at_path_index},
        {"at_fraction", p.at_fraction},
        {"escape_direction", Vector3Json(p.escape_direction)},
        {"used_displacement", p.used_displacement},
        {"used_offset", Vector3Json(p.used_offset)},
        {"samples_penetrating", p.samples_penetrating},
        {"samples_exceeding_used", p.samples_exceeding_used},
        {"max_used", p.max_used},
        {"samples_exceeding_play", p.samples_exceeding_play},
        {"bound_holds", p.bound_holds},
        {"exact", p.exact},
        {"confirmed", p.confirmed},
        {"flags",
         {{"upper_from_checker", p.upper_from_checker},
          {"uncertified_pairs", p.uncertified_pairs},
          {"epa_runs", p.epa_runs},
          {"epa_unreliable", p.epa_unreliable},
          {"epa_inconsistent", p.epa_inconsistent},
          {"epa_corrected", p.epa_corrected},
          {"epa_still_wrong", p.epa_still_wrong}}}};
}

nlohmann::json ToJson(const PathPenetration& pass) {
  nlohmann::json parts = nlohmann::json::array();
  for (const PartPenetration& p : pass.parts) parts.push_back(ToJson(p));
  return {{"samples", pass.samples}, {"resolution", pass.resolution},
          {"tolerance", pass.tolerance}, {"time_s", pass.time_s}, {"parts", parts}};
}

}  // namespace nudge
