#include "tools/nudge/export_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/analysis/plan_report.h"  // ActivePartNames
#include "core/path/ompl_path.h"
#include "core/path/path_csv.h"
#include "core/scene/scene_loader.h"
#include "core/util/atomic_file.h"
#include "core/util/input_error.h"
#include "render/gltf_export.h"
#include "tools/nudge/exit_codes.h"
#include "tools/nudge/render_command.h"  // ReadReportPath

namespace nudge::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// What export needs of a report.json: its path, its active parts and how they moved.
struct ExportedReport {
  std::string file;
  json report;
  Scene parts_only;  ///< the report's active parts by name and play, no meshes
};

ExportedReport ReadReport(const std::string& given) {
  ExportedReport r;
  r.file = fs::is_directory(given) ? (fs::path(given) / "report.json").string() : given;
  std::ifstream in(r.file);
  if (!in) throw InputError(r.file, std::nullopt, "", "cannot open the file (REPORT: a report folder or its report.json)");
  try {
    r.report = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(r.file, std::nullopt, "", std::string("not JSON: ") + e.what());
  }
  if (!r.report.is_object() || !r.report.contains("parts") || !r.report["parts"].is_array())
    throw InputError(r.file, std::nullopt, "parts", "missing or not an array (is this a report.json of nudge plan?)");
  const json& parts = r.report["parts"];
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string key = "parts[" + std::to_string(i) + "]";
    if (!parts[i].is_object() || !parts[i].contains("name") || !parts[i]["name"].is_string() ||
        !parts[i].contains("play") || !parts[i]["play"].is_number() || !(parts[i]["play"].get<double>() > 0.0))
      throw InputError(r.file, std::nullopt, key, "must have a name and a positive play");
    Part part;
    part.name = parts[i]["name"].get<std::string>();
    part.play = parts[i]["play"].get<double>();
    r.parts_only.parts.push_back(part);
  }
  return r;
}

ObstacleInterpolation InterpolationOf(const ExportedReport& r) {
  const json& planner = r.report.value("planner", json::object());
  const json& mode = planner.is_object() ? planner.value("interpolation", json()) : json();
  if (!mode.is_string())
    throw InputError(r.file, std::nullopt, "planner.interpolation", "missing or not a string");
  const std::optional<ObstacleInterpolation> parsed = ParseObstacleInterpolation(mode.get<std::string>());
  if (!parsed)
    throw InputError(r.file, std::nullopt, "planner.interpolation", "unknown: " + mode.get<std::string>());
  return *parsed;
}

/// The scene of the run, with the report's parts active at their plays and all others passive.
Scene SceneOf(const ExportedReport& r, const std::string& scene_flag) {
  std::string file = scene_flag;
  if (file.empty()) {
    const json& scene = r.report.value("scene", json::object());
    if (!scene.is_object() || !scene.contains("file") || !scene["file"].is_string() ||
        scene["file"].get<std::string>().empty())
      throw InputError(r.file, std::nullopt, "scene.file", "names no scene file: give it with --scene");
    file = scene["file"].get<std::string>();
    if (!fs::exists(file))
      throw InputError(r.file, std::nullopt, "scene.file",
                       "\"" + file + "\" does not exist from here (it is as given to nudge plan): give it with --scene");
  }
  Scene scene = LoadScene(file);
  std::vector<ActiveOverride> plays;
  for (Part& p : scene.parts) p.play = 0.0;
  for (const Part& p : r.parts_only.parts) plays.push_back({p.name, p.play});
  ApplyActiveOverrides(scene, plays);
  return scene;
}

}  // namespace

void ExportCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("export", "Write a report's path as an OMPL path file, a CSV table or a glTF 2.0 "
                                          "model with its animation (path.glb)");
  command_->add_option("REPORT", report_, "A report folder of nudge plan, or its report.json")->required();
  command_->add_option("--format", format_,
                       "ompl-path (x y z qx qy qz qw per line: OMPL's SE3 path, the robot only), csv (path.csv's "
                       "table) or glb (binary glTF: the scene and the motion)")
      ->check(CLI::IsMember({"ompl-path", "csv", "glb"}))
      ->required();
  command_->add_option("-o,--output", output_, "File to write")->type_name("FILE")->required();
  command_->add_option("--scene", scene_file_,
                       "The scene of the run, for glb (default: the file report.json names, as given to nudge plan)")
      ->type_name("SCENE");
  command_->footer(
      "Exit codes: 0 written, 1 the report has no path (ompl-path, csv), 2 bad input or the file cannot be "
      "written.");
}

int ExportCommand::Run() const {
  std::string text;
  std::size_t states = 0;
  try {
    const ExportedReport r = ReadReport(report_);
    const Path path = ReadReportPath(r.file, r.parts_only);
    states = path.size();
    if (path.empty() && format_ != "glb") {
      std::cerr << "nudge export: " << r.file << " has no path (status "
                << r.report.value("status", std::string("unknown")) << "): nothing to write\n";
      return kExitNotSolved;
    }
    if (format_ == "ompl-path") {
      text = OmplPathText(path);
      bool moved = false;
      for (const Configuration& c : path)
        for (const Eigen::Vector3d& d : c.offsets) moved = moved || d.squaredNorm() > 0.0;
      if (moved)
        std::cerr << "nudge export: note: an SE3 path holds the robot only; the active parts' offsets are in "
                     "--format csv\n";
    } else if (format_ == "csv") {
      text = PathCsv(path, ActivePartNames(r.parts_only));
    } else {
      const Scene scene = SceneOf(r, scene_file_);
      render::GltfExportStats stats;
      text = render::PathGlb(scene, ReadReportPath(r.file, scene), InterpolationOf(r), {}, &stats);
      if (!stats.simplified.empty())
        std::cerr << "nudge export: note: " << stats.simplified.size() << " bodies simplified for display ("
                  << stats.triangles_in << " triangles in the scene, " << stats.triangles_out << " written)\n";
    }
  } catch (const InputError& e) {
    std::cerr << "nudge export: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    WriteFileAtomically(output_, text);
  } catch (const fs::filesystem_error& e) {
    std::cerr << "nudge export: cannot write " << output_ << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << "wrote " << output_ << " (" << format_ << ", " << states << " configurations)\n";
  return kExitOk;
}

}  // namespace nudge::cli
