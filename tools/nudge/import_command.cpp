#include "tools/nudge/import_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "core/scene/step_reader.h"
#include "core/scene/scene.h"
#include "core/util/atomic_file.h"
#include "core/util/input_error.h"
#include "core/util/number_format.h"
#include "core/util/units.h"
#include "tools/nudge/exit_codes.h"
#include "tools/nudge/repeatable_option.h"

namespace nudge::cli {
namespace {

/// The shortest text that reads back as `value` (so poses keep every bit), -0 as 0.
std::string Num(double value) {
  if (std::abs(value) < 1e-12) value = 0.0;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string List(const Eigen::Vector3d& v) { return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]"; }

/// A YAML pose block at `indent`, its rotation only when it is not the identity.
std::string PoseYaml(const Pose& pose, const std::string& indent) {
  std::string out = indent + "position: " + List(pose.position) + "\n";
  const Eigen::Quaterniond& q = pose.rotation;
  if (q.angularDistance(Eigen::Quaterniond::Identity()) > 1e-15)
    out += indent + "rotation: {quaternion: [" + Num(q.w()) + ", " + Num(q.x()) + ", " + Num(q.y()) + ", " +
           Num(q.z()) + "]}\n";
  return out;
}

/// The robot's goal in scene.yaml: a removal goal along `direction` (docs/scene-format.md,
/// "Removal goals"; its margin the scene format's default, a tenth of the robot's size).
std::string GoalYaml(const Eigen::Vector3d& direction) {
  return "  goal:\n    remove: {direction: " + List(direction) + "}\n";
}

/// A YAML double-quoted string.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

Aabb PlacedBounds(const TriangleMesh& mesh, const Pose& pose) { return WorldBounds(mesh, pose); }

[[noreturn]] void Refuse(const std::string& flag, const std::string& message) {
  throw InputError("", std::nullopt, flag, message);
}

std::string Names(const StepAssembly& a) {
  std::string out;
  for (const StepInstance& i : a.instances) out += (out.empty() ? "" : ", ") + i.name;
  return out;
}

/// The instance `name` names: an instance's name, or a product placed exactly once.
std::size_t FindInstance(const StepAssembly& a, const std::string& name, const std::string& flag) {
  for (std::size_t i = 0; i < a.instances.size(); ++i)
    if (a.instances[i].name == name) return i;
  std::vector<std::size_t> of_product;
  for (std::size_t i = 0; i < a.instances.size(); ++i)
    if (a.products[a.instances[i].product].name == name) of_product.push_back(i);
  if (of_product.size() == 1) return of_product.front();
  if (of_product.size() > 1)
    Refuse(flag, "\"" + name + "\" is a product placed " + std::to_string(of_product.size()) +
                     " times: name one instance (instances: " + Names(a) + ")");
  Refuse(flag, "no instance is named \"" + name + "\" (instances: " + Names(a) + ")");
}

std::string SceneYaml(const StepAssembly& a, const std::filesystem::path& step_in_dir, const std::string& source_name,
                      const std::string& scene_name, Units units, std::size_t robot, const std::vector<bool>& frame, double play) {
  const std::string u = UnitsName(units);
  const StepInstance& r = a.instances[robot];
  const TriangleMesh& robot_mesh = a.products[r.product].mesh.mesh;
  Aabb assembly;
  for (const StepInstance& i : a.instances) assembly.Extend(PlacedBounds(a.products[i.product].mesh.mesh, i.placement));
  const Aabb robot_box = PlacedBounds(robot_mesh, r.placement);
  const Eigen::Vector3d out_along = RemovalDirection(robot_box, assembly);

  std::ostringstream out;
  out << "# Written by `nudge import " << source_name << "`: one part per product instance of the\n"
      << "# assembly, each posed at its placement, its mesh the product in the STEP file.\n"
      << "# The file's length unit: " << a.file_length_unit << "; this scene's: " << u << ".\n"
      << "# The goal: the robot out of the assembly's box through its nearest face.\n#\n"
      << "# instance, product, size (" << u << ", x y z of its box), triangles, colour (sRGB):\n";
  for (const StepInstance& i : a.instances) {
    const StepProduct& p = a.products[i.product];
    const Eigen::Vector3d size = PlacedBounds(p.mesh.mesh, i.placement).Size();
    const auto digits = [](double v, int n) { return FormatSignificant(v, n); };
    out << "#   " << i.name << ", " << p.name << ", " << digits(size.x(), 6) << " x " << digits(size.y(), 6) << " x "
        << digits(size.z(), 6) << ", " << p.mesh.stats.triangles_kept << " triangles";
    if (i.colour)
      out << ", colour " << digits((*i.colour)[0], 3) << " " << digits((*i.colour)[1], 3) << " " << digits((*i.colour)[2], 3);
    out << "\n";
  }
  out << "# assembly box: " << List(assembly.min) << " to " << List(assembly.max) << "\n"
      << "format: 1\n"
      << "name: " << Quoted(scene_name) << "\n"
      << "units: " << u << "\n";
  const auto mesh = [&](const StepInstance& i) {
    return "{file: " + Quoted(step_in_dir.generic_string()) + ", product: " + Quoted(a.products[i.product].name) + "}";
  };
  out << "robot:\n"
      << "  name: " << Quoted(r.name) << "\n"
      << "  mesh: " << mesh(r) << "\n"
      << "  start:\n"
      << PoseYaml(r.placement, "    ") << GoalYaml(out_along) << "parts:\n";
  for (std::size_t k = 0; k < a.instances.size(); ++k) {
    if (k == robot) continue;
    const StepInstance& i = a.instances[k];
    out << "  - name: " << Quoted(i.name) << "\n"
        << "    mesh: " << mesh(i) << "\n"
        << "    pose:\n"
        << PoseYaml(i.placement, "      ");
    if (!frame[k]) out << "    play: " << Num(play) << "\n";
    if (i.colour)  // four digits: a 255-level colour is exact to 1/510
      out << "    color: [" << FormatSignificant((*i.colour)[0], 4) << ", " << FormatSignificant((*i.colour)[1], 4) << ", "
          << FormatSignificant((*i.colour)[2], 4) << "]\n";
  }
  return out.str();
}

}  // namespace

Eigen::Vector3d RemovalDirection(const Aabb& robot, const Aabb& assembly) {
  int best_axis = 2;
  double best_sign = 1.0, best_gap = std::numeric_limits<double>::infinity();
  for (int axis : {2, 0, 1}) {  // z first: on a tie, out of the top
    for (double sign : {1.0, -1.0}) {
      const double gap = sign > 0 ? assembly.max[axis] - robot.max[axis] : robot.min[axis] - assembly.min[axis];
      if (gap < best_gap) {
        best_gap = gap;
        best_axis = axis;
        best_sign = sign;
      }
    }
  }
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  direction[best_axis] = best_sign;
  return direction;
}

void ImportCommand::Register(CLI::App& app) {
  command_ = app.add_subcommand("import", "Write a scene folder from a STEP (or IGES) assembly");
  command_->add_option("assembly", assembly_, "The STEP (.step, .stp) or IGES (.igs, .iges) file")->required();
  command_->add_option("-o,--out", out_dir_, "The folder to write scene.yaml into (created)")->required();
  command_->add_option("--robot", robot_, "The instance to move out (default: the first one not in --frame)");
  cli::OneValuePerUse(command_->add_option("--frame", frame_, "Instances that never move (passive parts; repeatable)"),
                      "INSTANCE");
  command_->add_option("--play", play_, "The play of every other part (default: a tenth of the robot's size)")
      ->check(CLI::PositiveNumber);
  command_->add_option("--units", units_, "The scene's units (the file's are converted)")
      ->check(CLI::IsMember({"mm", "cm", "m", "in"}))
      ->capture_default_str();
  command_->add_flag("--force", force_, "Overwrite an existing scene.yaml");
}

int ImportCommand::Run() const {
  try {
    const Units units = *ParseUnits(units_);
    const StepAssembly& a = ReadStepAssembly(assembly_, units, {});
    std::vector<bool> frame(a.instances.size(), false);
    for (const std::string& name : frame_) frame[FindInstance(a, name, "--frame")] = true;
    std::size_t robot = 0;
    if (!robot_.empty()) {
      robot = FindInstance(a, robot_, "--robot");
      if (frame[robot]) Refuse("--robot", "\"" + robot_ + "\" is also named by --frame");
    } else {
      while (robot < frame.size() && frame[robot]) ++robot;
      if (robot == frame.size()) Refuse("--frame", "names every instance: none is left to be the robot");
    }
    if (a.instances.size() < 2)
      Refuse("", assembly_.string() + ": the assembly has one instance only: nothing for the robot to leave");
    const StepInstance& r = a.instances[robot];
    const double play =
        play_ > 0.0 ? play_ : 0.1 * WorldBounds(a.products[r.product].mesh.mesh, r.placement).Size().maxCoeff();

    std::error_code ec;
    std::filesystem::create_directories(out_dir_, ec);
    if (ec) Refuse("--out", "cannot create " + out_dir_.string() + ": " + ec.message());
    const std::filesystem::path scene_file = out_dir_ / "scene.yaml";
    if (std::filesystem::exists(scene_file) && !force_)
      Refuse("--out", scene_file.string() + " exists (pass --force to overwrite it)");
    const std::filesystem::path step_in_dir =
        std::filesystem::relative(std::filesystem::absolute(assembly_), std::filesystem::absolute(out_dir_));
    WriteFileAtomically(scene_file, SceneYaml(a, step_in_dir, assembly_.filename().string(), assembly_.stem().string(), units, robot, frame, play));

    std::size_t active = 0;
    for (std::size_t k = 0; k < frame.size(); ++k) active += k != robot && !frame[k];
    std::cout << "wrote " << scene_file.string() << ": robot " << r.name << ", " << a.instances.size() - 1
              << " parts (" << active << " active with play " << Num(play) << " " << units_ << ")\n"
              << "next: nudge plan " << scene_file.string() << " -o " << (out_dir_ / "plan").string() << "\n";
    if (robot_.empty())
      std::cout << "the robot is the first instance not in --frame; choose another with --robot\n";
    return kExitOk;
  } catch (const InputError& e) {
    std::cerr << "nudge import: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace nudge::cli
