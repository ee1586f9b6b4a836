#pragma once
// A camera looking at a scene, and automatic framing: the camera that shows a set of
// points whole, inside the image minus its margins.
//
// Conventions: pixel coordinates have x to the right and y down, origin at the top-left
// corner of the image, pixel (i, j) covering [i, i + 1) x [j, j + 1). The view looks from
// `eye` towards `target`; `up` need not be orthogonal to the view direction (it must not
// be parallel to it). Orthographic cameras show `half_height` scene units above and below
// the target, so a scale bar is exact everywhere in the picture; perspective ones have a
// vertical field of view.

#include <vector>

#include <Eigen/Core>

namespace nudge::render {

enum class Projection { kOrthographic, kPerspective };

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0, -10, 0);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Projection projection = Projection::kOrthographic;
  double half_height = 1.0;        ///< orthographic: scene units from the centre to the top edge
  double vertical_fov_deg = 30.0;  ///< perspective: full vertical angle
  double near = 0.1;               ///< distances along the view direction, 0 < near < far
  double far = 100.0;

  /// Unit vectors of the view frame in world coordinates: right, up (orthogonalised),
  /// forward (towards the target).
  Eigen::Vector3d Forward() const;
  Eigen::Vector3d Right() const;
  Eigen::Vector3d TrueUp() const;
  /// World to view (OpenGL: camera at the origin looking down -z).
  Eigen::Matrix4d ViewMatrix() const;
  /// View to clip space for an image of this aspect (width / height).
  Eigen::Matrix4d ProjectionMatrix(double aspect) const;
  /// Pixel coordinates (x, y) and the distance along the view direction (z) of a world
  /// point in a width x height image.
  Eigen::Vector3d ToPixel(const Eigen::Vector3d& p_W, int width, int height) const;
  /// Image pixels per scene unit for a length at right angles to the view, at the depth
  /// of p_W (the same everywhere for orthographic cameras).
  double PixelsPerUnit(const Eigen::Vector3d& p_W, int height) const;
};

/// Margins of the framed region, as fractions of the image width (left, right) and
/// height (top, bottom).
struct FrameMargins {
  double left = 0.06, right = 0.06, top = 0.08, bottom = 0.16;
};

struct FramingOptions {
  Projection projection = Projection::kOrthographic;
  double vertical_fov_deg = 30.0;
  FrameMargins margins;
};

/// The camera looking along `view_direction` (non-zero) with `up` (not parallel to it)
/// that shows every point (non-empty list) inside the image of aspect width / height,
/// minus the margins: the points' projections lie in the inner rectangle and touch it on
/// at least one side, and their span is centred in it. near and far hold every point
/// with room to spare.
Camera FrameCamera(const std::vector<Eigen::Vector3d>& points_W, const Eigen::Vector3d& view_direction,
                   const Eigen::Vector3d& up, double aspect, const FramingOptions& options = {});

}  // namespace nudge::render
