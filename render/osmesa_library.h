#pragma once
// Internal to render/: libOSMesa, loaded with dlopen when the first OSMesa renderer is made
// instead of linked. Mesa's software rasteriser brings LLVM with it (libLLVM, z3, ICU,
// libxml2): loading and relocating them cost every nudge process about 66 ms at start, most
// of what `nudge check` takes, although only the commands that draw pictures need them
// (measured, README "Pictures and report.html"). The library's name is the soname found
// at configure time (render/CMakeLists.txt).

#include <GL/osmesa.h>

namespace nudge::render {

/// The four OSMesa functions the renderer calls; GL itself comes through get_proc_address.
struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

/// Loads the library on the first call (thread-safe; it stays loaded) and returns its
/// functions. Throws std::runtime_error naming the library and the loader's reason when it
/// cannot be loaded or lacks one of them (every later call throws the same).
const OsmesaLibrary& Osmesa();

}  // namespace nudge::render
