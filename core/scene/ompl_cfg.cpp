// Reads OMPL.app problem files (see core/scene/ompl_cfg.h for the contract).
//
// The syntax is that of boost::program_options config files, which OMPL.app's
// ompl_benchmark reads them with (omplapp benchmark/BenchmarkOptions.cpp): `[section]`
// headers, `key = value` lines with whitespace trimmed, `#` starting a comment anywhere
// on a line; lines may end in LF, CRLF or a lone CR (old Mac files). Only [problem]
// matters for the scene; every other section ([benchmark], [planner], ...) is skipped.
// In [problem], the keys OMPL.app knows are accepted: the ones it declares (name, robot,
// world, objective, objective.threshold, control, start.*, goal.*, threshold,
// solution_length, volume.*) and the planning-context parameters it passes on to the
// planners' space information and state samplers (sampler, longest_valid_segment_fraction,
// valid_segment_count_factor, nr_attempts, nr_improve_attempts). Only the geometric ones
// are used; an unknown key is an error, so a typo cannot silently change a problem. A key
// given twice is an error too. Every number has the range of core/scene/input_ranges.h.

#include "core/scene/ompl_cfg.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/util/input_error.h"
#include "core/util/input_file.h"
#include "core/scene/input_ranges.h"
#include "core/scene/mesh_loader.h"
#include "core/geometry/pose.h"

namespace nudge {
namespace {

constexpr std::array kRequiredKeys = {
    "robot",        "world",        "start.x",      "start.y",     "start.z",      "start.theta",
    "start.axis.x", "start.axis.y", "start.axis.z", "goal.x",      "goal.y",       "goal.z",
    "goal.theta",   "goal.axis.x",  "goal.axis.y",  "goal.axis.z", "volume.min.x", "volume.min.y",
    "volume.min.z", "volume.max.x", "volume.max.y", "volume.max.z"};

// Optional: `name` names the scene; the rest (objective, control, planner context) are
// accepted and not used by nudge.
constexpr std::array kOptionalKeys = {"name",
                                      "objective",
                                      "objective.threshold",
                                      "control",
                                      "threshold",
                                      "solution_length",
                                      "sampler",
                                      "longest_valid_segment_fraction",
                                      "valid_segment_count_factor",
                                      "nr_attempts",
                                      "nr_improve_attempts"};

bool IsKnownKey(std::string_view key) {
  for (const char* k : kRequiredKeys)
    if (key == k) return true;
  for (const char* k : kOptionalKeys)
    if (key == k) return true;
  return false;
}

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n\f\v");
  return s.substr(first, last - first + 1);
}

struct Entry {
  std::string value;
  int line = 0;
};

class ProblemSection {
 public:
  explicit ProblemSection(const std::filesystem::path& file) : file_(file.string()) {}

  const std::string& file() const { return file_; }

  void Add(std::string key, std::string value, int line) {
    if (!IsKnownKey(key))
      throw InputError(file_, line, key, "unknown key in [problem] (not an OMPL.app problem key)");
    const auto [it, inserted] = entries_.try_emplace(std::move(key), Entry{std::move(value), line});
    if (!inserted)
      throw InputError(
          file_, line, it->first,
          "given twice in [problem] (first on line " + std::to_string(it->second.line) + ")");
  }

  const Entry* Find(const std::string& key) const {
    const auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : &it->second;
  }

  const Entry& Required(const std::string& key) const {
    const Entry* entry = Find(key);
    if (entry == nullptr)
      throw InputError(file_, std::nullopt, key, "required key missing from [problem]");
    return *entry;
  }

  std::string RequiredText(const std::string& key) const {
    const Entry& entry = Required(key);
    if (entry.value.empty()) throw InputError(file_, entry.line, key, "must not be empty");
    return entry.value;
  }

  double Number(const std::string& key) const {
    const Entry& entry = Required(key);
    std::string_view text = entry.value;
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    switch (ranges::ParseNumberText(text, value)) {
      case ranges::NumberText::kNumber:
        return value;
      case ranges::NumberText::kUnderflow:
        throw InputError(file_, entry.line, key,
                         "expected a number " + ranges::UnderflowText() + ", got \"" + entry.value + "\"");
      case ranges::NumberText::kNotFinite:
      case ranges::NumberText::kNotANumber:
        break;
    }
    throw InputError(file_, entry.line, key, "expected a finite number, got \"" + entry.value + "\"");
  }

  /// A coordinate (start.*, goal.*, volume.*): its range is a multiple of the scene's size
  /// (core/scene/input_ranges.h), checked by CheckLengths once the meshes are read.
  double Length(const std::string& key) {
    const double value = Number(key);
    lengths_.emplace_back(key, value);
    return value;
  }

  void CheckLengths(const Scene& scene) const {
    const double limit = ranges::MaxSceneLength(scene);
    for (const auto& [key, value] : lengths_)
      if (!(std::abs(value) <= limit))
        throw InputError(file_, Required(key).line, key,
                         "must be " + ranges::SceneLengthLimitText(scene) + ", got \"" +
                             Required(key).value + "\"");
  }

  Eigen::Vector3d Vector(const std::string& prefix) const {
    return {Number(prefix + "x"), Number(prefix + "y"), Number(prefix + "z")};
  }
  Eigen::Vector3d Position(const std::string& prefix) {
    return {Length(prefix + "x"), Length(prefix + "y"), Length(prefix + "z")};
  }

  /// `<which>.x/y/z` and `<which>.theta` (radians) about `<which>.axis.x/y/z`.
  Pose ReadPose(const std::string& which) {
    Pose pose;
    pose.position = Position(which + ".");
    const double theta = Number(which + ".theta");
    if (!(std::abs(theta) <= ranges::kMaxAngleRad))
      throw InputError(file_, Required(which + ".theta").line, which + ".theta",
                       "must be an angle of at most " + ranges::FormatNumber(ranges::kMaxAngleRad) +
                           " radians in magnitude, got \"" + Required(which + ".theta").value + "\"");
    const Eigen::Vector3d axis = Vector(which + ".axis.");
    if (theta == 0.0) return pose;  // identity, whatever the axis
    // Over its largest component, the axis's norm neither overflows nor underflows.
    const double largest = axis.cwiseAbs().maxCoeff();
    if (!(largest > 0.0))
      throw InputError(
          file_, Required(which + ".axis.x").line, which + ".axis",
          "rotation axis is zero while " + which + ".theta is " + Required(which + ".theta").value);
    pose.rotation = RotationFromAxisAngle(axis / largest, theta);
    return pose;
  }

 private:
  std::string file_;
  std::map<std::string, Entry, std::less<>> entries_;
  std::vector<std::pair<std::string, double>> lengths_;
};

ProblemSection ReadProblemSection(const std::filesystem::path& file) {
  const std::string content = ReadTextInput(file, "OMPL.app problem file");
  ProblemSection problem(file);
  std::optional<std::string> section;
  bool saw_problem = false;
  int line = 0;
  // Lines end in LF, CRLF or a lone CR (old Mac files): each is one line break.
  for (std::size_t at = 0; at < content.size();) {
    std::size_t end = content.find_first_of("\r\n", at);
    if (end == std::string::npos) end = content.size();
    std::string_view text = std::string_view(content).substr(at, end - at);
    at = end + (content.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    ++line;
    if (line == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
    if (const auto hash = text.find('#'); hash != std::string_view::npos)
      text = text.substr(0, hash);
    text = Trim(text);
    if (text.empty()) continue;
    if (text.front() == '[') {
      if (text.back() != ']')
        throw InputError(file.string(), line, "", "expected a section header like [problem]");
      section = std::string(Trim(text.substr(1, text.size() - 2)));
      if (*section == "problem") {
        if (saw_problem) throw InputError(file.string(), line, "", "[problem] appears twice");
        saw_problem = true;
      }
      continue;
    }
    const auto eq = text.find('=');
    if (eq == std::string_view::npos)
      throw InputError(file.string(), line, "",
                       "expected key = value, got \"" + std::string(text) + "\"");
    const std::string key(Trim(text.substr(0, eq)));
    if (key.empty()) throw InputError(file.string(), line, "", "a key is missing before '='");
    if (!section)
      throw InputError(file.string(), line, key,
                       "key outside any section (expected [problem] first)");
    if (*section != "problem") continue;  // [benchmark], [planner], ...: not part of the scene
    problem.Add(key, std::string(Trim(text.substr(eq + 1))), line);
  }
  if (!saw_problem) throw InputError(file.string(), std::nullopt, "", "no [problem] section");
  return problem;
}

/// Loads a mesh a key names; errors keep the mesh file's message under the cfg's line. Its
/// coordinates are held to the limit of core/scene/input_ranges.h.
LoadedMesh LoadKeyMesh(const ProblemSection& problem, const std::string& key,
                       const std::filesystem::path& mesh_file) {
  LoadedMesh loaded;
  try {
    loaded = LoadMeshFile(mesh_file);
  } catch (const InputError& e) {
    throw InputError(problem.file(), problem.Required(key).line, key, e.what());
  }
  if (const auto beyond = ranges::FindCoordinateBeyondLimit(loaded.mesh.vertices, Eigen::Vector3d::Ones()))
    throw InputError(problem.file(), problem.Required(key).line, key,
                     ranges::CoordinateBeyondLimitText(mesh_file.string(), beyond->largest));
  return loaded;
}

}  // namespace

Scene LoadOmplCfg(const std::filesystem::path& file) {
  ProblemSection problem = ReadProblemSection(file);
  const std::filesystem::path base = file.parent_path();

  Scene scene;
  scene.source_file = file;
  scene.units = Units::kUnspecified;
  scene.name = file.stem().string();
  if (const Entry* name = problem.Find("name")) {
    if (name->value.empty())
      throw InputError(problem.file(), name->line, "name", "must not be empty");
    scene.name = name->value;
  }

  // Numbers first: a typo there is reported before any mesh is read.
  scene.robot.start = problem.ReadPose("start");
  scene.robot.goal = problem.ReadPose("goal");
  scene.bounds.min = problem.Position("volume.min.");
  scene.bounds.max = problem.Position("volume.max.");
  scene.bounds.from_file = true;
  for (int i = 0; i < 3; ++i) {
    if (scene.bounds.min[i] > scene.bounds.max[i]) {
      const std::string axis(1, "xyz"[i]);
      const std::string key = "volume.max." + axis;
      throw InputError(problem.file(), problem.Required(key).line, key,
                       "is below volume.min." + axis + " (" +
                           problem.Required("volume.min." + axis).value + ")");
    }
  }

  const std::filesystem::path robot_file = base / problem.RequiredText("robot");
  const std::filesystem::path world_file = base / problem.RequiredText("world");

  LoadedMesh robot = LoadKeyMesh(problem, "robot", robot_file);
  Eigen::Vector3d reference;
  try {
    reference = OmplAppReferencePoint(robot_file);
  } catch (const InputError& e) {
    throw InputError(problem.file(), problem.Required("robot").line, "robot", e.what());
  }
  robot.mesh.Recentre(reference);
  scene.robot.name = robot_file.stem().string();
  scene.robot.mesh = std::move(robot.mesh);
  scene.robot.mesh_files = {robot_file};
  scene.robot.stats = robot.stats;

  LoadedMesh world = LoadKeyMesh(problem, "world", world_file);
  Part part;
  part.name = "world";
  part.mesh = std::move(world.mesh);
  part.mesh_files = {world_file};
  part.stats = world.stats;
  part.pose = Pose::Identity();
  part.play = 0.0;
  scene.parts.push_back(std::move(part));
  problem.CheckLengths(scene);
  return scene;
}

}  // namespace nudge
