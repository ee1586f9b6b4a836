#pragma once
// Opens the OCCT module (libnudge_occt_reading.so, core/scene/occt_reading.h says why OCCT
// lives in a module) and reads a CAD file with it. The module is the file the environment
// variable NUDGE_OCCT_MODULE names when set; otherwise where the build wrote it (compiled
// in), then beside the running executable. It is opened once per process, in the process
// that reads (the STEP reader's child).

#include "core/scene/occt_reading.h"

namespace nudge {

/// Reads through the module. Throws std::runtime_error when the module cannot be opened
/// (an installation fault, not a fault of the file: the message says where it looked).
OcctReadResult ReadWithOcct(const OcctReadRequest& request);

}  // namespace nudge
