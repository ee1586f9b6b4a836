#include "tools/nudge/render_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/util/input_error.h"
#include "core/analysis/part_displacement.h"
#include "core/analysis/plan_report.h"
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
  command_->add_option("--at", at_, "Index of the path configuration to show (needs --report)")
      ->type_name("INDEX")
      ->check(CLI::NonNegativeNumber);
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
        if (*at_ < 0 || static_cast<std::size_t>(*at_) >= path.size())
          throw InputError("command line", std::nullopt, "--at",
                           std::to_string(*at_) + " is not a configuration of the path (it has " +
                               std::to_string(path.size()) + ", numbered from 0)");
        view = render::ConfigurationView(scene, path[*at_],
                                         scene.name + ": configuration " + std::to_string(*at_) + " of 0 to " +
                                             std::to_string(path.size() - 1),
                                         options);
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
