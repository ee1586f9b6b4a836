#pragma once
// PlannerOptions as JSON, the one spelling of every setting that report.json's `planner`
// block, a study's study.json and nudge-bench's JSON share (keys as the scene's
// `planner:` block spells them). PlannerOptionsFromJson inverts PlannerOptionsJson: a
// round trip gives the same options (tests/core/scene/planner_options_json_test.cpp), so a
// setting added to one side and not the other fails there.

#include <nlohmann/json.hpp>

#include "core/scene/planner_options.h"

namespace nudge {

nlohmann::json PlannerOptionsJson(const PlannerOptions& options);

/// Keys absent from `j` keep PlannerOptions' defaults (a study folder written by an older
/// nudge); a present key of the wrong type or an unknown enum spelling throws
/// std::invalid_argument naming the key.
PlannerOptions PlannerOptionsFromJson(const nlohmann::json& j);

}  // namespace nudge
