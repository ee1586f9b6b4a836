#include "core/study/study_trial_record.h"
#include "core/util/json_values.h"

#include <stdexcept>

namespace nudge {
namespace {

using nlohmann::json;

template <typename T>
T Get(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) throw std::invalid_argument(std::string("missing key \"") + key + "\"");
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw std::invalid_argument(std::string("key \"") + key + "\" has the wrong type");
  }
}

template <typename T>
std::optional<T> GetOptional(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  return Get<T>(j, key);
}

PlanStatus GetStatus(const json& j, const char* key) {
  const auto status = PlanStatusFromString(Get<std::string>(j, key));
  if (!status) throw std::invalid_argument(std::string("key \"") + key + "\" is no status");
  return *status;
}

}  // namespace

json ToJson(const StudyTrialRecord& r) {
  json parts = json::array();
  for (const StudyTrialPart& p : r.parts)
    parts.push_back({{"name", p.name},
                     {"play", p.play},
                     {"used_displacement", p.used_displacement},
                     {"moved", p.moved},
                     {"pd_lower", OrNull(p.pd_lower)},
                     {"pd_upper", OrNull(p.pd_upper)},
                     {"pd_exact", OrNull(p.pd_exact)}});
  json j;
  j["play"] = r.play;
  j["variant"] = r.variant;
  j["run"] = r.run;
  j["seed"] = r.seed;
  j["status"] = ToString(r.status);
  j["search_status"] = ToString(r.search_status);
  j["iterations"] = r.iterations;
  j["nodes"] = r.nodes;
  j["collision_checks"] = r.collision_checks;
  j["motion_checks"] = r.motion_checks;
  j["time_s"] = r.time_s;
  j["postprocess_s"] = r.postprocess_s;
  j["penetration_s"] = r.penetration_s;
  j["total_s"] = r.total_s;
  j["winner_seed"] = r.winner_seed;
  j["winner_thread"] = r.winner_thread;
  j["resolution"] = r.resolution;
  j["range"] = r.range;
  j["path_configurations"] = r.path_configurations;
  j["path_length"] = r.path_length;
  j["message"] = r.message;
  j["parts"] = std::move(parts);
  return j;
}

StudyTrialRecord StudyTrialRecordFromJson(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("a trial must be a JSON object");
  StudyTrialRecord r;
  r.play = Get<double>(j, "play");
  r.variant = Get<std::string>(j, "variant");
  r.run = Get<int>(j, "run");
  r.seed = Get<std::uint64_t>(j, "seed");
  r.status = GetStatus(j, "status");
  r.search_status = GetStatus(j, "search_status");
  r.iterations = Get<std::uint64_t>(j, "iterations");
  r.nodes = Get<std::uint64_t>(j, "nodes");
  r.collision_checks = Get<std::uint64_t>(j, "collision_checks");
  r.motion_checks = Get<std::uint64_t>(j, "motion_checks");
  r.time_s = Get<double>(j, "time_s");
  r.postprocess_s = Get<double>(j, "postprocess_s");
  r.penetration_s = Get<double>(j, "penetration_s");
  r.total_s = Get<double>(j, "total_s");
  r.winner_seed = Get<std::uint64_t>(j, "winner_seed");
  r.winner_thread = Get<int>(j, "winner_thread");
  r.resolution = Get<double>(j, "resolution");
  r.range = Get<double>(j, "range");
  r.path_configurations = Get<std::size_t>(j, "path_configurations");
  r.path_length = Get<double>(j, "path_length");
  r.message = Get<std::string>(j, "message");
  const json parts = Get<json>(j, "parts");
  if (!parts.is_array()) throw std::invalid_argument("key \"parts\" must be an array");
  for (const json& p : parts) {
    StudyTrialPart t;
    t.name = Get<std::string>(p, "name");
    t.play = Get<double>(p, "play");
    t.used_displacement = Get<double>(p, "used_displacement");
    t.moved = Get<bool>(p, "moved");
    t.pd_lower = GetOptional<double>(p, "pd_lower");
    t.pd_upper = GetOptional<double>(p, "pd_upper");
    t.pd_exact = GetOptional<bool>(p, "pd_exact");
    r.parts.push_back(std::move(t));
  }
  return r;
}

std::string TrialLine(const StudyTrialRecord& record) { return ToJson(record).dump() + "\n"; }

json WithoutTiming(const StudyTrialRecord& record) {
  json j = ToJson(record);
  for (const char* key : {"time_s", "postprocess_s", "penetration_s", "total_s"}) j.erase(key);
  return j;
}

}  // namespace nudge
