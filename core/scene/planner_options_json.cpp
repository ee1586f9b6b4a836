#include "core/scene/planner_options_json.h"

#include <limits>
#include <stdexcept>
#include <string>

#include "core/scene/input_ranges.h"

namespace nudge {

using nlohmann::json;

namespace {

template <typename T>
json OrNull(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

}  // namespace

json PlannerOptionsJson(const PlannerOptions& o) {
  json j;
  j["time_limit_s"] = o.time_limit_s;
  j["seed"] = o.seed;
  j["threads"] = o.threads;
  j["resolution"] = OrNull(o.resolution);
  j["range"] = OrNull(o.range);
  j["max_iterations"] = OrNull(o.max_iterations);
  j["max_nodes"] = OrNull(o.max_nodes);
  j["goal_bias"] = o.goal_bias;
  j["obstacle_weight"] = o.obstacle_weight;
  j["obstacle_sampler"] = ToString(o.obstacle_sampler);
  j["robot_sampler"] = ToString(o.robot_sampler);
  j["rotation_sampler"] = ToString(o.rotation_sampler);
  j["interpolation"] = ToString(o.interpolation);
  j["extend"] = ToString(o.extend);
  j["bidirectional"] = o.bidirectional;
  j["translate_when_blocked"] = o.translate_when_blocked;
  j["goal_connect"] = o.goal_connect;
  j["push_away"] = o.push_away;
  j["narrow_sampler"] = ToString(o.narrow_sampler);
  return j;
}

PlannerOptions PlannerOptionsFromJson(const json& j) {
  PlannerOptions o;
  const auto read = [&j](const char* key, auto& into) {
    if (!j.contains(key)) return;
    try {
      into = j.at(key).get<std::remove_reference_t<decltype(into)>>();
    } catch (const json::exception&) {
      throw std::invalid_argument(std::string("planner.") + key + ": wrong type");
    }
  };
  const auto read_optional = [&j](const char* key, auto& into) {
    if (!j.contains(key) || j.at(key).is_null()) return;
    try {
      into = j.at(key).get<typename std::remove_reference_t<decltype(into)>::value_type>();
    } catch (const json::exception&) {
      throw std::invalid_argument(std::string("planner.") + key + ": wrong type");
    }
  };
  const auto read_enum = [&j](const char* key, auto& into, auto parser) {
    if (!j.contains(key)) return;
    const auto v = j.at(key).is_string() ? parser(j.at(key).get<std::string>()) : std::nullopt;
    if (!v) throw std::invalid_argument(std::string("planner.") + key + ": not a known setting");
    into = *v;
  };
  read("time_limit_s", o.time_limit_s);
  read("seed", o.seed);
  read("threads", o.threads);
  read_optional("resolution", o.resolution);
  read_optional("range", o.range);
  read_optional("max_iterations", o.max_iterations);
  read_optional("max_nodes", o.max_nodes);
  read("goal_bias", o.goal_bias);
  read("obstacle_weight", o.obstacle_weight);
  read_enum("obstacle_sampler", o.obstacle_sampler, &ParseObstacleSampler);
  read_enum("robot_sampler", o.robot_sampler, &ParseRobotSampler);
  read_enum("rotation_sampler", o.rotation_sampler, &ParseRotationSampler);
  read_enum("interpolation", o.interpolation, &ParseObstacleInterpolation);
  read_enum("extend", o.extend, &ParseExtendKind);
  read("bidirectional", o.bidirectional);
  read("translate_when_blocked", o.translate_when_blocked);
  read("goal_connect", o.goal_connect);
  read("push_away", o.push_away);
  read_enum("narrow_sampler", o.narrow_sampler, &ParseNarrowSampler);
  // The ranges of core/scene/input_ranges.h: a study.json edited by hand is input like a scene.
  // (A time limit of 0 is --time-limit 0's "none".)
  using ranges::FormatNumber;
  const auto within = [](const char* key, double v, double lo, double hi, const std::string& words) {
    if (!(v >= lo && v <= hi))
      throw std::invalid_argument(std::string("planner.") + key + ": must be " + words + ", got " +
                                  FormatNumber(v));
  };
  const auto from_to = [](double lo, double hi) { return "from " + FormatNumber(lo) + " to " + FormatNumber(hi); };
  const double tiny = std::numeric_limits<double>::min();
  const std::string step = "positive, at most " + FormatNumber(ranges::kMaxStepLength);
  within("time_limit_s", o.time_limit_s, 0.0, ranges::kMaxTimeLimitS, from_to(0.0, ranges::kMaxTimeLimitS));
  within("threads", o.threads, 1.0, ranges::kMaxThreads, from_to(1.0, ranges::kMaxThreads));
  if (o.resolution) within("resolution", *o.resolution, tiny, ranges::kMaxStepLength, step);
  if (o.range) within("range", *o.range, tiny, ranges::kMaxStepLength, step);
  within("goal_bias", o.goal_bias, 0.0, 1.0, from_to(0.0, 1.0));
  within("obstacle_weight", o.obstacle_weight, ranges::kMinObstacleWeight, ranges::kMaxObstacleWeight,
         from_to(ranges::kMinObstacleWeight, ranges::kMaxObstacleWeight));
  const double most = static_cast<double>(ranges::kMaxCount);
  if (o.max_iterations) within("max_iterations", static_cast<double>(*o.max_iterations), 1.0, most, "at least 1");
  if (o.max_nodes) within("max_nodes", static_cast<double>(*o.max_nodes), 1.0, most, "at least 1");
  return o;
}

}  // namespace nudge
