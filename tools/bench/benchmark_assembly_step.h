#pragma once
// The generated big assembly of `nudge-bench load --assembly` (tools/bench/
// benchmark_assembly.h) as a designer would bring it in (issue 21): written as one STEP
// file through OCCT (tools/step), each distinct shape one product (named after its part,
// or after its mesh stem when several parts share it: the bolts), each part one instance
// at its pose; then `nudge import` (the `nudge` binary beside this one) writes the scene
// folder, with the robot the dipstick, every part the mesh variant leaves passive named by
// --frame, and the active ones given the mesh variant's plays. The tessellation of every
// product is one setting (`tessellation: {angular_deg: A}` on each mesh, the linear
// deflection at its default), so the triangle count as loaded is OCCT's and is measured,
// not assumed.

#include <filesystem>

#include "tools/bench/benchmark_assembly.h"
#include "tools/step/step_assembly_writer.h"

namespace nudge::bench {

/// The layout's solids as STEP products and instances (mm): the robot first, then the
/// parts in layout order.
step::AssemblySpec LayoutStepAssembly(const AssemblyLayout& layout);

struct WrittenStepAssembly {
  std::filesystem::path step;   ///< dir/assembly.step
  std::filesystem::path scene;  ///< dir/scene.yaml, written by `nudge import`
  std::size_t parts = 0;
  std::size_t products = 0;
  double write_s = 0.0;   ///< the STEP writer (OCCT's modelling and writer)
  double import_s = 0.0;  ///< `nudge import`, a child process
};

/// Writes the STEP file and runs `nudge import` on it; sets every mesh's tessellation angle
/// to `angular_deg` and the active parts' plays to the layout's. Throws std::runtime_error
/// when a step fails (the import's exit code in the message).
WrittenStepAssembly WriteAssemblyStep(const AssemblyLayout& layout, const std::filesystem::path& dir,
                                      double angular_deg);

}  // namespace nudge::bench
