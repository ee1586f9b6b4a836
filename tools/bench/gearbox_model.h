#pragma once
// The bundled STEP assembly, models/gearbox/gearbox.step (its README derives the truth):
// a housing with a square pocket open at the top, a shaft standing in a bearing below the
// pocket, a square cover lying in the pocket, and five instances of one screw product:
// four cap screws in the housing's top face and one locking screw through the pocket's +x
// wall whose tip stands 3 mm into the pocket above the cover. The cover comes out upwards
// only if the locking screw moves back 1 mm (the pocket leaves the cover 1 mm on each side).
//
// `nudge-bench gearbox-step FILE [--unit mm|in|m]` writes it through tools/step's STEP
// writer; `nudge-bench gearbox-step models/gearbox/gearbox.step` regenerates the bundled
// file, byte for byte (tests/tools/gearbox_model_test.cpp checks it).

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "tools/step/step_assembly_writer.h"

namespace nudge::bench {

/// The gearbox's products and instances (mm).
step::AssemblySpec GearboxAssembly();

class GearboxStepCommand {
 public:
  void Register(CLI::App& app);
  bool Chosen() const { return command_ != nullptr && command_->parsed(); }
  int Run() const;

 private:
  CLI::App* command_ = nullptr;
  std::filesystem::path file_;
  std::string unit_ = "mm";
};

}  // namespace nudge::bench
