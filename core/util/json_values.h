#pragma once
// The small conversions to JSON every report and log writer needs, in one place: an absent
// value is null, a vector is [x, y, z].

#include <optional>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace nudge {

/// The value, or null when there is none.
template <typename T>
nlohmann::json OrNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

/// [x, y, z].
inline nlohmann::json Vector3Json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace nudge
