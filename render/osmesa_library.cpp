#include "render/osmesa_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#ifndef NUDGE_OSMESA_LIBRARY
#error "NUDGE_OSMESA_LIBRARY (the soname of libOSMesa) is set by render/CMakeLists.txt"
#endif

namespace nudge::render {
namespace {

struct Loaded {
  OsmesaLibrary functions;
  std::string error;  ///< empty when loaded
};

template <typename Function>
bool Resolve(void* handle, const char* name, Function& out, std::string& error) {
  dlerror();
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    const char* reason = dlerror();
    error = std::string(NUDGE_OSMESA_LIBRARY) + " has no " + name + (reason ? std::string(": ") + reason : "");
    return false;
  }
  out = reinterpret_cast<Function>(symbol);
  return true;
}

Loaded Load() {
  Loaded out;
  // RTLD_LOCAL: its symbols (LLVM's among them) stay out of the process's namespace.
  void* handle = dlopen(NUDGE_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    out.error = std::string("cannot load ") + NUDGE_OSMESA_LIBRARY + " (Debian package libosmesa6)" +
                (reason ? std::string(": ") + reason : "");
    return out;
  }
  // Never closed: contexts may outlive any one renderer, and Mesa is not meant to unload.
  // A missing function stops the list with out.error set, and Osmesa() throws it.
  OsmesaLibrary& f = out.functions;
  if (Resolve(handle, "OSMesaCreateContextAttribs", f.create_context_attribs, out.error) &&
      Resolve(handle, "OSMesaDestroyContext", f.destroy_context, out.error) &&
      Resolve(handle, "OSMesaMakeCurrent", f.make_current, out.error))
    Resolve(handle, "OSMesaGetProcAddress", f.get_proc_address, out.error);
  return out;
}

}  // namespace

const OsmesaLibrary& Osmesa() {
  static const Loaded loaded = Load();
  if (!loaded.error.empty()) throw std::runtime_error("OSMesa: " + loaded.error);
  return loaded.functions;
}

}  // namespace nudge::render
