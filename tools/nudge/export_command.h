#pragma once
// `nudge export REPORT --format ompl-path|csv|glb -o FILE`: a report's path in another
// format. REPORT is a report folder or its report.json (of `nudge plan`).
//   - ompl-path: OMPL's path file for a rigid body (core/path/ompl_path.h: x y z qx qy qz qw
//     per line, what PathGeometric::printAsMatrix writes for SE3), the robot's poses only;
//     when the path moves active parts, a note on stderr says their offsets are left out.
//   - csv: path.csv's table (core/path/path_csv.h).
//   - glb: path.glb (render/gltf_export.h). It needs the meshes: the scene is read from the
//     file report.json names (scene.file, as given to `nudge plan`, so relative to the
//     folder plan ran in) or from --scene, and the parts report.json lists are made active
//     with their plays, as in the run.
// Exit codes: 0 written; 1 the report has no path (ompl-path and csv; a glb without a path
// shows the scene at the start); 2 bad input (report, scene, option) or a file that cannot
// be written.

#include <string>

#include <CLI/CLI.hpp>

namespace nudge::cli {

class ExportCommand {
 public:
  /// Registers the subcommand and its options on `app`; the object must outlive parsing.
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  /// Runs it; returns the exit code.
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string report_;
  std::string format_;
  std::string output_;
  std::string scene_file_;
};

}  // namespace nudge::cli
