#include "core/scene/occt_module.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace nudge {
namespace {

constexpr const char* kModuleName = "libnudge_occt_reading.so";

/// NUDGE_OCCT_MODULE from the environment alone when set (an installation elsewhere); else
/// where the build wrote the module, then beside the running executable.
std::vector<std::filesystem::path> Candidates() {
  if (const char* chosen = std::getenv("NUDGE_OCCT_MODULE"); chosen != nullptr && *chosen != '\0')
    return {chosen};
  std::vector<std::filesystem::path> out;
#ifdef NUDGE_OCCT_MODULE
  out.emplace_back(NUDGE_OCCT_MODULE);
#endif
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && std::find(out.begin(), out.end(), self.parent_path() / kModuleName) == out.end())
    out.push_back(self.parent_path() / kModuleName);
  return out;
}

OcctReadFunction Open() {
  std::string tried;
  for (const std::filesystem::path& candidate : Candidates()) {
    if (void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      if (void* symbol = dlsym(handle, kOcctReadSymbol)) return reinterpret_cast<OcctReadFunction>(symbol);
      tried += "\n  " + candidate.string() + ": no symbol " + kOcctReadSymbol;
      continue;
    }
    const char* why = dlerror();
    tried += "\n  " + candidate.string() + ": " + (why ? why : "cannot be opened");
  }
  throw std::runtime_error(std::string("broken installation: nudge reads CAD files through its OpenCASCADE module ") +
                           kModuleName + ", which was not found or did not open; tried:" + tried);
}

}  // namespace

OcctReadResult ReadWithOcct(const OcctReadRequest& request) {
  static const OcctReadFunction read = Open();  // once per process; kept open until it ends
  OcctReadResult result;
  read(request, result);
  return result;
}

}  // namespace nudge
