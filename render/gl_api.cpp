#include "render/gl_api.h"

namespace nudge::render {

std::string LoadGlApi(GetProcFunction get_proc, GlApi* api) {
#define NUDGE_GL_LOAD(type, name)                                         \
  api->name = reinterpret_cast<type>(get_proc("gl" #name));               \
  if (api->name == nullptr) return "gl" #name;
  NUDGE_GL_FUNCTIONS(NUDGE_GL_LOAD)
#undef NUDGE_GL_LOAD
  return "";
}

}  // namespace nudge::render
