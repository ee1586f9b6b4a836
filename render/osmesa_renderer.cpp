#include "render/osmesa_renderer.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_scene_drawer.h"
#include "render/osmesa_library.h"

namespace nudge::render {
namespace {

class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer() : osmesa_(Osmesa()) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 24,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,
                              0};
    context_ = osmesa_.create_context_attribs(attributes, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    MakeCurrent();
    try {
      drawer_ = std::make_unique<GlSceneDrawer>(osmesa_.get_proc_address);
    } catch (const std::runtime_error& e) {
      osmesa_.destroy_context(context_);
      throw std::runtime_error(std::string("OSMesa: ") + e.what());
    }
    description_ = "OSMesa: " + drawer_->Renderer() + ", OpenGL " + drawer_->Version();
    max_size_ = drawer_->MaxImageSize();
    max_samples_ = drawer_->MaxSamples();
  }

  ~OsmesaRenderer() override {
    MakeCurrent();
    drawer_.reset();
    osmesa_.destroy_context(context_);
  }

 private:
  void MakeCurrent() {
    // The picture goes to framebuffer objects; the context's own buffer is a token 1x1.
    if (!osmesa_.make_current(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }

  Image DoRender(const RenderScene& scene, const RenderSettings& settings) override {
    MakeCurrent();
    return drawer_->Draw(scene, settings.width, settings.height, settings.samples);
  }
  std::string DoDescription() const override { return description_; }
  int DoMaxImageSize() const override { return max_size_; }
  int DoMaxSamples() const override { return max_samples_; }
  void DoReleaseCachedMeshes() override {
    MakeCurrent();
    drawer_->ReleaseMeshes();
  }

  const OsmesaLibrary& osmesa_;
  OSMesaContext context_ = nullptr;
  unsigned char pixel_[4] = {0, 0, 0, 0};
  std::unique_ptr<GlSceneDrawer> drawer_;
  std::string description_;
  int max_size_ = 0;
  int max_samples_ = 1;
};

}  // namespace

std::unique_ptr<Renderer> MakeOsmesaRenderer() { return std::make_unique<OsmesaRenderer>(); }

}  // namespace nudge::render
