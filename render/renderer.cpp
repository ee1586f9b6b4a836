#include "render/renderer.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "core/util/demand.h"

namespace nudge::render {
namespace {

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void CheckColour(const Colour& c, const std::string& what) {
  for (double v : {c.r, c.g, c.b, c.a})
    if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument(what + ": colour components must lie in [0, 1]");
}

void CheckScene(const RenderScene& scene) {
  const Camera& c = scene.camera;
  if (!Finite(c.eye) || !Finite(c.target) || !Finite(c.up) || (c.target - c.eye).norm() <= 0.0)
    throw std::invalid_argument("camera: eye, target and up must be finite, eye != target");
  if (c.up.cross(c.target - c.eye).norm() <= 1e-12 * c.up.norm() * (c.target - c.eye).norm())
    throw std::invalid_argument("camera: up must not be parallel to the view direction");
  if (!(c.near > 0.0 && c.far > c.near && std::isfinite(c.far)))
    throw std::invalid_argument("camera: need 0 < near < far, finite");
  if (c.projection == Projection::kOrthographic && !(c.half_height > 0.0 && std::isfinite(c.half_height)))
    throw std::invalid_argument("camera: half_height must be positive");
  if (c.projection == Projection::kPerspective && !(c.vertical_fov_deg > 0.0 && c.vertical_fov_deg < 180.0))
    throw std::invalid_argument("camera: vertical_fov_deg must lie in (0, 180)");
  CheckColour(scene.background, "background");
  if (scene.section && (scene.section->Empty() || !Finite(scene.section->min) || !Finite(scene.section->max)))
    throw std::invalid_argument("section: the box must be finite and not empty");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const RenderObject& o = scene.objects[i];
    const std::string what = "objects[" + std::to_string(i) + "]";
    if (o.mesh >= scene.meshes.size()) throw std::invalid_argument(what + ": no such mesh");
    if (!Finite(o.pose.position) || !o.pose.rotation.coeffs().allFinite() ||
        std::abs(o.pose.rotation.norm() - 1.0) > 1e-6)
      throw std::invalid_argument(what + ": pose must be finite with a unit quaternion");
    CheckColour(o.colour, what);
  }
  for (const Arrow& a : scene.arrows) {
    if (!Finite(a.from) || !Finite(a.to) || !(a.radius > 0.0 && std::isfinite(a.radius)))
      throw std::invalid_argument("arrow: ends must be finite, radius positive");
    CheckColour(a.colour, "arrow");
  }
  for (const Polyline& l : scene.polylines) {
    for (const Eigen::Vector3d& p : l.points)
      if (!Finite(p)) throw std::invalid_argument("polyline: points must be finite");
    if (!(l.radius > 0.0 && std::isfinite(l.radius))) throw std::invalid_argument("polyline: radius must be positive");
    CheckColour(l.colour, "polyline");
  }
}

}  // namespace

Image Renderer::Render(const RenderScene& scene, const RenderSettings& settings) {
  const int max_size = MaxImageSize();
  if (settings.width < 1 || settings.height < 1 || settings.width > max_size || settings.height > max_size)
    throw std::invalid_argument("image size " + std::to_string(settings.width) + "x" +
                                std::to_string(settings.height) + " outside 1.." + std::to_string(max_size));
  if (settings.samples < 1) throw std::invalid_argument("samples must be >= 1");
  CheckScene(scene);
  Image image = DoRender(scene, settings);
  NUDGE_DEMAND(image.width == settings.width && image.height == settings.height,
               "Renderer: the backend returned " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " for " + std::to_string(settings.width) + "x" +
                   std::to_string(settings.height));
  return image;
}

}  // namespace nudge::render
