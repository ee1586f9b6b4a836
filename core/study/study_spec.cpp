#include "core/study/study_spec.h"

#include <map>

#include "core/util/input_error.h"
#include "core/scene/removal_goal.h"
#include "core/scene/scene.h"
#include "core/scene/planner_option_fields.h"
#include "core/scene/planner_options_json.h"

namespace nudge {
namespace {

using nlohmann::json;

json Arguments(const StudySpec& s) {
  json j;
  j["scene_file"] = s.scene_file;
  j["active"] = s.active;
  j["suspects"] = s.suspects;
  j["plays"] = s.grid.plays;
  j["variants"] = s.grid.variants;
  j["runs"] = s.grid.runs;
  j["seed"] = s.grid.seed;
  j["shard"] = ToString(s.shard);
  j["collision"] = s.collision;
  // The study's --seed is the grid's; each trial's planner seed is derived from it.
  json planner = PlannerOptionsJson(s.planner);
  planner.erase("seed");
  j["planner"] = std::move(planner);
  return j;
}

json SceneJson(const StudySpec& s) {
  json parts = json::array();
  for (const StudyPart& p : s.parts) parts.push_back({{"name", p.name}, {"play", p.play}});
  json scene = {{"name", s.scene_name}, {"units", s.units}, {"parts", parts}};
  if (s.removal) {
    json removal = {{"margin", s.removal->margin}};
    if (s.removal->direction) removal["direction"] = *s.removal->direction;
    scene["removal"] = removal;
  }
  return scene;
}

/// The option a key of "arguments" comes from.
std::string OptionOf(const std::string& key) {
  static const std::map<std::string, std::string> names = [] {
    std::map<std::string, std::string> out = {
        {"scene_file", "SCENE"}, {"active", "--active"}, {"suspects", "--suspects"}, {"plays", "--plays"},
        {"variants", "--variants"}, {"runs", "--runs"},   {"seed", "--seed"},
        {"shard", "--shard"},     {"collision", "--collision"},
    };
    for (const PlannerOptionField& field : PlannerOptionFields())
      out.emplace("planner." + std::string(field.key), std::string(field.flag));
    return out;
  }();
  const auto it = names.find(key);
  return it == names.end() ? key : it->second;
}

std::string Text(const json& v) {
  if (v.is_array()) {
    std::string out;
    for (const json& e : v) {
      if (!out.empty()) out += ',';
      out += e.is_string() ? e.get<std::string>() : e.dump();
    }
    return out.empty() ? "(none)" : out;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

void Compare(const json& a, const json& b, const std::string& prefix, std::vector<std::string>& out) {
  std::vector<std::string> keys;
  for (auto it = a.begin(); it != a.end(); ++it) keys.push_back(it.key());
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) keys.push_back(it.key());
  for (const std::string& k : keys) {
    const std::string name = prefix.empty() ? k : prefix + "." + k;
    const json va = a.contains(k) ? a.at(k) : json(nullptr);
    const json vb = b.contains(k) ? b.at(k) : json(nullptr);
    if (va == vb) continue;
    if (va.is_object() && vb.is_object() && name == "planner") {
      Compare(va, vb, name, out);
      continue;
    }
    out.push_back(OptionOf(name) + ": " + Text(va) + " here, " + Text(vb) + " there");
  }
}

}  // namespace

std::optional<StudyRemovalGoal> StudyRemovalOf(const Scene& scene) {
  if (!scene.removal) return std::nullopt;
  const RemovalRegion region = RemovalRegion::FromScene(scene);
  StudyRemovalGoal goal;
  goal.margin = region.Margin();
  if (const auto& d = region.Direction()) goal.direction = std::array<double, 3>{d->x(), d->y(), d->z()};
  return goal;
}

json ToJson(const StudySpec& s) {
  json j;
  j["format"] = "nudge-study 1";
  j["arguments"] = Arguments(s);
  j["scene"] = SceneJson(s);
  j["run"] = {{"nudge_version", s.nudge_version}, {"jobs", s.jobs}, {"ompl_log", s.ompl_log}};
  return j;
}

StudySpec StudySpecFromJson(const json& j, const std::string& file) {
  StudySpec s;
  try {
    if (j.value("format", std::string()) != "nudge-study 1")
      throw std::invalid_argument("format is not \"nudge-study 1\"");
    const json& a = j.at("arguments");
    s.scene_file = a.at("scene_file").get<std::string>();
    s.active = a.at("active").get<std::vector<std::string>>();
    s.suspects = a.value("suspects", std::string());  // absent before --suspects existed
    s.grid.plays = a.at("plays").get<std::vector<double>>();
    s.grid.variants = a.at("variants").get<std::vector<std::string>>();
    s.grid.runs = a.at("runs").get<int>();
    s.grid.seed = a.at("seed").get<std::uint64_t>();
    const auto shard = ParseShard(a.at("shard").get<std::string>());
    if (!shard) throw std::invalid_argument("bad shard");
    s.shard = *shard;
    s.collision = a.at("collision").get<std::string>();
    s.planner = PlannerOptionsFromJson(a.at("planner"));
    const json& scene = j.at("scene");
    s.scene_name = scene.at("name").get<std::string>();
    s.units = scene.at("units").get<std::string>();
    for (const json& p : scene.at("parts"))
      s.parts.push_back({p.at("name").get<std::string>(), p.at("play").get<double>()});
    if (scene.contains("removal")) {  // absent in study.json files of pose goals
      const json& r = scene.at("removal");
      StudyRemovalGoal removal;
      removal.margin = r.at("margin").get<double>();
      if (r.contains("direction")) removal.direction = r.at("direction").get<std::array<double, 3>>();
      s.removal = removal;
    }
    if (j.contains("run")) {
      const json& r = j.at("run");
      s.nudge_version = r.value("nudge_version", std::string());
      s.jobs = r.value("jobs", 1);
      s.ompl_log = r.value("ompl_log", std::string());
    }
    if (s.grid.runs < 1 || s.grid.plays.empty() || s.grid.variants.empty())
      throw std::invalid_argument("empty grid");
  } catch (const std::exception& e) {
    throw InputError(file, std::nullopt, "", std::string("not a nudge study.json: ") + e.what());
  }
  return s;
}

std::vector<std::string> SpecDifferences(const StudySpec& a, const StudySpec& b, bool ignore_shard) {
  json ja = Arguments(a), jb = Arguments(b);
  if (ignore_shard) {
    ja.erase("shard");
    jb.erase("shard");
  }
  std::vector<std::string> out;
  Compare(ja, jb, "", out);
  const json sa = SceneJson(a), sb = SceneJson(b);
  if (sa != sb) out.push_back("scene: " + sa.dump() + " here, " + sb.dump() + " there (the scene file changed)");
  return out;
}

}  // namespace nudge
