#pragma once
// `nudge import ASSEMBLY.step -o DIR [--robot NAME] [--frame NAME...] [--play P]
// [--units U] [--force]`: a scene folder from a CAD assembly (STEP or IGES, read by
// core/scene/step_reader.h), so that `nudge plan DIR/scene.yaml` runs next.
//
// DIR/scene.yaml holds one part per product instance, named as the product tree names it
// (a product placed several times numbered "-1", "-2", ...), each posed at its placement,
// its mesh the STEP file itself with the product as selector (`mesh: {file: ..., product:
// ...}`, the path relative to DIR): the geometry stays in one file, the designer's, and
// its tessellation stays a setting of the scene rather than a fixed export. The robot is
// the instance --robot names (default: the first instance not named by --frame), its start
// its placement. Parts named by --frame are passive; every other part is active with play
// P (default: a tenth of the robot's largest box side), so a following `nudge min-play`
// tells which of them must move. The goal is a removal goal (`goal: {remove: {direction:
// ...}}`) out of the assembly's box through the face nearest the robot (RemovalDirection). A
// comment block lists every part with its product, size, colour and triangle count.
//
// Exit codes: 0 written; 2 bad input (an unreadable or bad CAD file, a --robot or --frame
// naming no instance, an existing scene.yaml without --force).

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"

namespace nudge::cli {

/// The import's removal direction: the one axis direction (of +-x, +-y, +-z) in which the
/// robot's world box `robot` is nearest a face of the assembly's box `assembly` (z first on
/// a tie).
Eigen::Vector3d RemovalDirection(const Aabb& robot, const Aabb& assembly);

class ImportCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::filesystem::path assembly_;
  std::filesystem::path out_dir_;
  std::string robot_;
  std::vector<std::string> frame_;
  double play_ = 0.0;  ///< 0: a tenth of the robot's size
  std::string units_ = "mm";
  bool force_ = false;
};

}  // namespace nudge::cli
