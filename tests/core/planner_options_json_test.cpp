// PlannerOptionsJson and PlannerOptionsFromJson: a round trip keeps every setting (each one
// changed from its default, so a setting one side forgets fails), absent keys keep the
// defaults, wrong types and unknown spellings are refused with the key named.

#include "core/planner_options_json.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace nudge {
namespace {

PlannerOptions EverySettingChanged() {
  PlannerOptions o;
  o.time_limit_s = 7.5;
  o.seed = 99;
  o.threads = 3;
  o.resolution = 0.25;
  o.range = 4.0;
  o.max_iterations = 1234;
  o.max_nodes = 5678;
  o.goal_bias = 0.2;
  o.obstacle_weight = 0.5;
  o.obstacle_sampler = ObstacleSampler::kNeighbourhood;
  o.robot_sampler = RobotSampler::kNeighbourhood;
  o.rotation_sampler = o.rotation_sampler == RotationSampler::kUniform ? RotationSampler::kAligned
                                                                       : RotationSampler::kUniform;
  o.interpolation = ObstacleInterpolation::kLinear;
  o.extend = ExtendKind::kStandard;
  o.bidirectional = !o.bidirectional;
  o.translate_when_blocked = !o.translate_when_blocked;
  o.goal_connect = !o.goal_connect;
  o.push_away = !o.push_away;
  return o;
}

TEST(PlannerOptionsJson, RoundTripKeepsEverySetting) {
  const PlannerOptions changed = EverySettingChanged();
  const nlohmann::json j = PlannerOptionsJson(changed);
  const nlohmann::json defaults = PlannerOptionsJson(PlannerOptions{});
  // Every key differs from the default's, so every setting is written...
  for (auto it = j.begin(); it != j.end(); ++it)
    EXPECT_NE(it.value(), defaults.at(it.key())) << it.key() << " was not changed by the test";
  // ...and read back.
  EXPECT_EQ(PlannerOptionsJson(PlannerOptionsFromJson(j)), j);
  EXPECT_EQ(j.at("rotation_sampler"), ToString(changed.rotation_sampler));
  EXPECT_EQ(j.at("max_nodes"), 5678);
  EXPECT_TRUE(defaults.at("max_nodes").is_null());
}

TEST(PlannerOptionsJson, AbsentKeysKeepTheDefaults) {
  EXPECT_EQ(PlannerOptionsJson(PlannerOptionsFromJson(nlohmann::json::object())),
            PlannerOptionsJson(PlannerOptions{}));
  const PlannerOptions o = PlannerOptionsFromJson({{"goal_bias", 0.3}});
  EXPECT_DOUBLE_EQ(o.goal_bias, 0.3);
  EXPECT_FALSE(o.max_iterations.has_value());
}

TEST(PlannerOptionsJson, BadValuesNameTheKey) {
  const auto message = [](const nlohmann::json& j) {
    try {
      PlannerOptionsFromJson(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"threads", "two"}}), "planner.threads: wrong type");
  EXPECT_EQ(message({{"extend", "sideways"}}), "planner.extend: not a known setting");
  EXPECT_EQ(message({{"extend", 3}}), "planner.extend: not a known setting");
}

}  // namespace
}  // namespace nudge
