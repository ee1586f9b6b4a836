// MakeRenderer and the backend names, apart from the Renderer interface (render/renderer.cpp)
// so that the interface does not include its backends: only this file knows them, as
// collision/make_checker.cpp knows the collision backends.
#include <stdexcept>

#include "render/osmesa_renderer.h"
#include "render/renderer.h"

namespace nudge::render {

std::string ToString(RenderBackend backend) {
  switch (backend) {
    case RenderBackend::kOsmesa:
      return "osmesa";
  }
  return "?";
}

std::unique_ptr<Renderer> MakeRenderer(RenderBackend backend) {
  switch (backend) {
    case RenderBackend::kOsmesa:
      return MakeOsmesaRenderer();
  }
  throw std::runtime_error("unknown render backend");
}

}  // namespace nudge::render
