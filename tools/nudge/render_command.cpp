#include "tools/nudge/render_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/util/input_error.h"
#include "core/analysis/part_displacement.h"
#include "core/analysis/plan_report.h"
#include "core/path/path_csv.h"
#include "core/path/path_length.h"
#include "core/path/path_position.h"
#include "core/space/config_space.h"
#include "core/util/number_format.h"
#include "render/picture_view.h"
#include "render/png.h"
#include "render/renderer.h"
#include "render/scene_views.h"
#include "tools/nudge/exit_codes.h"

namespace nudge::cli {
namespace {

using nlohmann::json;

Eigen::Vector3d ReadVector(const json& j, const std::string& file, const std::string& key, std::size_t n = 3) {
  if (!j.is_array() || j.size() != n)
    throw InputError(file, std::nullopt, key, "must be an array of " + std::to_string(n) + " numbers");
  for (const json& v : j)
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw InputError(file, std::nullopt, key, "must hold finite numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

/// The interpolation the report's run used (its planner.interpolation), else `fallback`.
ObstacleInterpolation ReportInterpolation(const std::string& report_file, ObstacleInterpolation fallback) {
  std::ifstream in(report_file);
  const json report = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!report.is_object() || !report.contains("planner") || !report["planner"].is_object()) return fallback;
  const json& mode = report["planner"].value("interpolation", json());
  if (!mode.is_string()) return fallback;
  return ParseObstacleInterpolation(mode.get<std::string>()).value_or(fallback);
}

/// A min-play report's path: its best common path, path.csv in the same folder, offsets
/// matched to the scene's active parts by name.
Path ReadMinPlayPath(const std::string& report_file, const Scene& scene) {
  const std::filesystem::path csv = std::filesystem::path(report_file).parent_path() / "path.csv";
  std::ifstream in(csv);
  if (!in)
    throw InputError(report_file, std::nullopt, "",
                     "a min-play report with no path.csv beside it (the common search found no path): nothing to draw");
  const PathTable table = ReadPathCsv(in, csv.string());
  Path path;
  const std::vector<std::string> names = ActivePartNames(scene);
  for (std::size_t i = 0; i < table.path.size(); ++i) {
    Configuration c;
    c.robot = table.path[i].robot;
    for (const std::string& name : names) {
      const auto it = std::find(table.part_names.begin(), table.part_names.end(), name);
      if (it == table.part_names.end())
        throw InputError(csv.string(), std::nullopt, "",
                         "no offset for active part " + name +
                             " (was the report made with other active parts? use the same --active)");
      c.offsets.push_back(table.path[i].offsets[static_cast<std::size_t>(it - table.part_names.begin())]);
    }
    path.push_back(std::move(c));
  }
  return path;
}

}  // namespace

Path ReadReportPath(const std::string& report_file, const Scene& scene) {
  std::ifstream in(report_file);
  if (!in) throw InputError(report_file, std::nullopt, "", "cannot open the file");
  json report;
  try {
    report = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(report_file, std::nullopt, "", std::string("not JSON: ") + e.what());
  }
  if (report.is_object() && report.value("command", "") == "min-play" && !report.contains("path"))
    return ReadMinPlayPath(report_file, scene);
  if (!report.is_object() || !report.contains("path") || !report["path"].is_array())
    throw InputError(report_file, std::nullopt, "path", "missing or not an array (is this a report.json?)");
  const std::vector<std::string> names = ActivePartNames(scene);
  Path path;
  const json& rows = report["path"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string key = "path[" + std::to_string(i) + "]";
    const json& row = rows[i];
    if (!row.is_object()) throw InputError(report_file, std::nullopt, key, "must be an object");
    Configuration c;
    c.robot.position = ReadVector(row.value("position", json()), report_file, key + ".position");
    const json& q = row.value("quaternion", json());
    if (!q.is_array() || q.size() != 4 || !std::all_of(q.begin(), q.end(), [](const json& v) { return v.is_number(); }))
      throw InputError(report_file, std::nullopt, key + ".quaternion", "must be an array [w, x, y, z]");
    const Eigen::Quaterniond rotation(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
    if (!(rotation.norm() > 0.0) || !rotation.coeffs().allFinite())
      throw InputError(report_file, std::nullopt, key + ".quaternion", "must be finite and non-zero");
    c.robot.rotation = rotation.normalized();
    const json& offsets = row.value("offsets", json::object());
    if (!offsets.is_object()) throw InputError(report_file, std::nullopt, key + ".offsets", "must be an object");
    for (const std::string& name : names) {
      if (!offsets.contains(name))
        throw InputError(report_file, std::nullopt, key + ".offsets",
                         "no offset for active part " + name +
                             " (was the report made with other active parts? use the same --active)");
      c.offsets.push_back(ReadVector(offsets[name], report_file, key + ".offsets." + name));
    }
    path.push_back(std::move(c));
  }
  return path;
}

void RenderCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand(
      "render", "Render one picture (PNG): the scene at start, a configuration of a report's path (--at), or the "
                "overview of the path (--report alone)");
  scene_.AddTo(*command_);
  command_->add_option("--report", report_file_, "report.json of a `nudge plan` run on this scene")
      ->type_name("FILE");
  command_->add_option("--at", at_,
                       "Where along the report's path (needs --report): a configuration index (3), a "
                       "percentage of the robot's path length (40%) or a distance along it in scene units "
                       "(12.5mm), interpolated between configurations")
      ->type_name("T");
  command_->add_option("-o,--output", output_, "PNG file to write")->type_name("FILE.png")->required();
  command_->add_option("--width", width_, "Picture width in pixels")->check(CLI::Range(16, 8192));
  command_->add_option("--height", height_, "Picture height in pixels")->check(CLI::Range(16, 8192));
  command_->footer("Exit codes: 0 written, 2 bad input, 4 no renderer or the file cannot be written.");
}

int RenderCommand::Run() const {
  Scene scene;
  render::PictureView view;
  render::ViewOptions options;
  options.width = width_;
  options.height = height_;
  try {
    scene = scene_.Load();
    if (at_ && report_file_.empty()) throw InputError("command line", std::nullopt, "--at", "needs --report");
    if (report_file_.empty()) {
      Configuration start;
      start.robot = scene.robot.start;
      start.offsets.assign(scene.ActivePartIndices().size(), Eigen::Vector3d::Zero());
      view = render::ConfigurationView(scene, start, scene.name + ": start", options);
    } else {
      const Path path = ReadReportPath(report_file_, scene);
      if (at_) {
        std::string error;
        const std::optional<PathPosition> at = ParsePathPosition(*at_, scene.units, error);
        if (!at) throw InputError("command line", std::nullopt, "--at", error);
        if (path.empty()) throw InputError(report_file_, std::nullopt, "path", "is empty: nothing to show --at");
        const std::string last = std::to_string(path.size() - 1);
        if (at->kind == PathPosition::Kind::kIndex && at->value >= static_cast<double>(path.size()))
          throw InputError("command line", std::nullopt, "--at",
                           *at_ + " is not a configuration of the path (it has " + std::to_string(path.size()) +
                               ", numbered from 0)");
        PlannerOptions planner = scene.planner;
        planner.interpolation = ReportInterpolation(report_file_, scene.planner.interpolation);
        const ConfigSpace space = ConfigSpace::FromScene(scene, planner);
        if (at->kind == PathPosition::Kind::kIndex) {
          const auto index = static_cast<std::size_t>(at->value);
          view = render::ConfigurationView(
              scene, path[index], scene.name + ": configuration " + std::to_string(index) + " of 0 to " + last, options);
        } else {
          const double length = RobotPathLength(space, path);
          const double s = DistanceAlong(space, path, *at);
          view = render::ConfigurationView(scene, ConfigurationAtDistance(space, path, s),
                                           scene.name + ": " + FormatSignificant(s, 4) + " of " +
                                               WithUnits(FormatSignificant(length, 4), scene.units) +
                                               " along the path (" +
                                               FormatSignificant(length > 0.0 ? 100.0 * s / length : 0.0, 3) + "%)",
                                           options);
        }
      } else {
        view = render::OverviewView(scene, path, SummariseDisplacements(scene, path, 0.0), options);
      }
    }
  } catch (const InputError& e) {
    std::cerr << "nudge render: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    std::unique_ptr<render::Renderer> renderer = render::MakeRenderer();
    render::RenderSettings settings;
    settings.width = width_;
    settings.height = height_;
    render::WritePng(output_, render::RenderPicture(*renderer, view, settings));
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "nudge render: cannot write " << output_ << ": " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::runtime_error& e) {
    std::cerr << "nudge render: " << e.what() << "\n";
    return kExitInternal;
  }
  std::cout << "wrote " << output_ << " (" << width_ << "x" << height_ << ")\n";
  return kExitOk;
}

}  // namespace nudge::cli
