#pragma once
// Internal to render/: draws a RenderScene with OpenGL 3.3 core through a GlApi, into
// framebuffer objects of its own (multisampled when asked), and reads the picture back.
// Any backend that can make a GL 3.3 context current uses it; the context must be current
// on the calling thread for the drawer's whole life.
//
// Order: opaque objects with depth test and depth writes; then translucent ones sorted
// back to front by the depth of their box centre, depth test on and depth writes off,
// each drawn twice (back faces, then front faces) so a closed translucent part shows its
// far side through its near side. Lighting: two directional lights fixed to the camera
// plus ambient and a little specular, normals turned towards the viewer (meshes need no
// consistent winding). Objects and arrows marked on_top come last, over
// everything (depth cleared first; opaque, then translucent back to front).

// This header includes no GL header, so that a backend may include its own (osmesa.h
// pulls in GL/gl.h, which does not mix with GL/glcorearb.h).

#include <memory>
#include <string>

#include "render/image.h"
#include "render/render_scene.h"

namespace nudge::render {

/// A backend's GetProcAddress: OSMesaGetProcAddress, eglGetProcAddress.
using GetProcFunction = void (*(*)(const char*))();

class GlSceneDrawer {
 public:
  /// Loads the GL functions with `get_proc` and compiles the shaders, for the context
  /// current now. Throws std::runtime_error naming a missing function; aborts with the
  /// compiler's log if the shaders fail (a broken build).
  explicit GlSceneDrawer(GetProcFunction get_proc);
  ~GlSceneDrawer();
  GlSceneDrawer(const GlSceneDrawer&) = delete;
  GlSceneDrawer& operator=(const GlSceneDrawer&) = delete;

  /// A width x height picture (sizes within MaxImageSize(), samples >= 1, clamped to
  /// MaxSamples()).
  Image Draw(const RenderScene& scene, int width, int height, int samples);

  /// Meshes are uploaded once and kept, keyed by their content and shading, for later
  /// draws (up to a few hundred MB, least recently used dropped first); this drops them.
  void ReleaseMeshes();
  std::size_t CachedMeshes() const;

  std::string Renderer() const;  ///< GL_RENDERER
  std::string Version() const;   ///< GL_VERSION
  int MaxImageSize() const;      ///< GL_MAX_RENDERBUFFER_SIZE, at most 16384
  int MaxSamples() const;        ///< GL_MAX_SAMPLES, at least 1

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nudge::render
