// Fuzz target: the YAML scene reader (core/scene/scene_file.h ParseSceneYaml) on arbitrary text,
// with mesh paths resolving against a scratch folder holding box.obj and box.stl, so
// inputs that reference them reach the mesh, pose and bounds checks. Only InputError may
// escape (tests/fuzz/fuzz_support.h).

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/scene/scene_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)nudge::ParseSceneYaml(text, "fuzz.yaml", nudge::fuzz::ScratchDir());
  } catch (...) {
    nudge::fuzz::CheckException(std::current_exception(), "scene_file_fuzz");
  }
  return 0;
}
