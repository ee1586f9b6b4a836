#pragma once
// Draws a RenderScene into an Image, offscreen. The interface every backend implements
// (STYLE.md habit 6): public methods check their inputs, private virtual Do* methods do
// the work. The one backend today is OSMesa (software rendering, no display, no GPU:
// render/osmesa_renderer.h); an EGL-surfaceless backend would be a second
// RenderBackend value and a second subclass, callers unchanged.
//
// A Renderer owns its GL context; it is not thread-safe (one per thread). It keeps the
// meshes it has drawn on its side (keyed by their content and shading, a few hundred MB
// at most, least recently used dropped first), so the pictures of one report, drawn with
// one Renderer, tessellate and upload each mesh once.
//
// A second backend (EGL surfaceless) plugs in as: a RenderBackend value, a subclass like
// render/osmesa_renderer.cpp that creates and binds its context (eglGetDisplay on the
// surfaceless platform, eglCreateContext for GL 3.3 core, eglMakeCurrent with no
// surface) and hands its GetProcAddress to the same GlSceneDrawer, and a case in
// MakeRenderer (render/make_renderer.cpp). Callers, which take a Renderer& or call
// MakeRenderer(), do not change.

#include <memory>
#include <string>

#include "render/image.h"
#include "render/render_scene.h"

namespace nudge::render {

struct RenderSettings {
  int width = 1600;
  int height = 1200;
  /// Anti-aliasing: multisampling with this many samples per pixel (1: off). Backends
  /// clamp to what they support (Renderer::MaxSamples()).
  int samples = 4;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The picture: exactly settings.width x settings.height, opaque, background where no
  /// object is. Throws std::invalid_argument when the size is not in [1, MaxImageSize()],
  /// samples < 1, an object names a mesh that does not exist, or a camera, pose, colour or
  /// radius is not finite (colours and opacities must lie in [0, 1]; near in (0, far)).
  Image Render(const RenderScene& scene, const RenderSettings& settings = {});

  /// "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
  std::string Description() const { return DoDescription(); }
  int MaxImageSize() const { return DoMaxImageSize(); }
  /// Drops the meshes kept from earlier renders (the next render uploads again).
  void ReleaseCachedMeshes() { DoReleaseCachedMeshes(); }
  int MaxSamples() const { return DoMaxSamples(); }

 protected:
  Renderer() = default;

 private:
  virtual Image DoRender(const RenderScene& scene, const RenderSettings& settings) = 0;
  virtual std::string DoDescription() const = 0;
  virtual int DoMaxImageSize() const = 0;
  virtual int DoMaxSamples() const = 0;
  virtual void DoReleaseCachedMeshes() = 0;
};

enum class RenderBackend { kOsmesa };

/// "osmesa".
std::string ToString(RenderBackend backend);

/// A renderer of that backend. Throws std::runtime_error when the backend cannot create
/// its context (the message says what failed).
std::unique_ptr<Renderer> MakeRenderer(RenderBackend backend = RenderBackend::kOsmesa);

}  // namespace nudge::render
