#include "core/planner_options_json.h"

#include <stdexcept>
#include <string>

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
  return o;
}

}  // namespace nudge
