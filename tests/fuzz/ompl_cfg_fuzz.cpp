// Fuzz target: the OMPL.app .cfg reader (core/scene/ompl_cfg.h LoadOmplCfg) on arbitrary text,
// written as fuzz.cfg into a scratch folder holding box.obj and box.stl (so `robot =
// box.obj` resolves). Only InputError may escape (tests/fuzz/fuzz_support.h).

#include <cstddef>
#include <cstdint>

#include "core/scene/ompl_cfg.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)nudge::LoadOmplCfg(nudge::fuzz::WriteScratchFile("fuzz.cfg", data, size));
  } catch (...) {
    nudge::fuzz::CheckException(std::current_exception(), "ompl_cfg_fuzz");
  }
  return 0;
}
