#include "render/camera.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace nudge::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Frame {
  Eigen::Vector3d r, u, f;
};

Frame MakeFrame(const Eigen::Vector3d& forward, const Eigen::Vector3d& up) {
  assert(forward.norm() > 0.0);
  Frame frame;
  frame.f = forward.normalized();
  Eigen::Vector3d r = frame.f.cross(up);
  if (r.norm() < 1e-9 * std::max(1.0, up.norm())) {
    // up parallel to the view: any perpendicular will do (documented as a caller error,
    // kept safe here).
    r = frame.f.cross(std::abs(frame.f.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX());
  }
  frame.r = r.normalized();
  frame.u = frame.r.cross(frame.f);
  return frame;
}

}  // namespace

Eigen::Vector3d Camera::Forward() const { return MakeFrame(target - eye, up).f; }
Eigen::Vector3d Camera::Right() const { return MakeFrame(target - eye, up).r; }
Eigen::Vector3d Camera::TrueUp() const { return MakeFrame(target - eye, up).u; }

Eigen::Matrix4d Camera::ViewMatrix() const {
  const Frame fr = MakeFrame(target - eye, up);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = fr.r.transpose();
  v.block<1, 3>(1, 0) = fr.u.transpose();
  v.block<1, 3>(2, 0) = -fr.f.transpose();
  v(0, 3) = -fr.r.dot(eye);
  v(1, 3) = -fr.u.dot(eye);
  v(2, 3) = fr.f.dot(eye);
  return v;
}

Eigen::Matrix4d Camera::ProjectionMatrix(double aspect) const {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double n = near, f = far;
  if (projection == Projection::kOrthographic) {
    const double t = half_height, r = half_height * aspect;
    p(0, 0) = 1.0 / r;
    p(1, 1) = 1.0 / t;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  } else {
    const double t = std::tan(0.5 * vertical_fov_deg * kPi / 180.0);
    p(0, 0) = 1.0 / (t * aspect);
    p(1, 1) = 1.0 / t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
  }
  return p;
}

Eigen::Vector3d Camera::ToPixel(const Eigen::Vector3d& p_W, int width, int height) const {
  const double aspect = static_cast<double>(width) / height;
  const Eigen::Vector4d clip = ProjectionMatrix(aspect) * ViewMatrix() * p_W.homogeneous();
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height, (p_W - eye).dot(Forward())};
}

double Camera::PixelsPerUnit(const Eigen::Vector3d& p_W, int height) const {
  if (projection == Projection::kOrthographic) return height / (2.0 * half_height);
  const double depth = (p_W - eye).dot(Forward());
  const double t = std::tan(0.5 * vertical_fov_deg * kPi / 180.0);
  return height / (2.0 * t * std::max(depth, 1e-12));
}

Camera FrameCamera(const std::vector<Eigen::Vector3d>& points_W, const Eigen::Vector3d& view_direction,
                   const Eigen::Vector3d& up, double aspect, const FramingOptions& options) {
  assert(!points_W.empty() && aspect > 0.0);
  const Frame fr = MakeFrame(view_direction, up);
  const FrameMargins& m = options.margins;
  const double wf = 1.0 - m.left - m.right;  // inner rectangle, fractions of the image
  const double hf = 1.0 - m.top - m.bottom;
  assert(wf > 0.0 && hf > 0.0);
  const double xc = m.left - m.right;  // its centre in normalised device coordinates
  const double yc = m.bottom - m.top;

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points_W) {
    const Eigen::Vector3d q(p.dot(fr.r), p.dot(fr.u), p.dot(fr.f));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double span = std::max((hi - lo).maxCoeff(), 1e-9 * std::max(1.0, hi.cwiseAbs().maxCoeff()));

  Camera camera;
  camera.up = fr.u;
  camera.projection = options.projection;
  camera.vertical_fov_deg = options.vertical_fov_deg;
  if (options.projection == Projection::kOrthographic) {
    const double su = std::max(hi.y() - lo.y(), 1e-3 * span);
    const double sr = std::max(hi.x() - lo.x(), 1e-3 * span);
    const double h = std::max(su / (2.0 * hf), sr / (2.0 * aspect * wf));
    const double tr = 0.5 * (lo.x() + hi.x()) - xc * h * aspect;
    const double tu = 0.5 * (lo.y() + hi.y()) - yc * h;
    const double tf = 0.5 * (lo.z() + hi.z());
    const double back = 0.5 * (hi.z() - lo.z()) + span;  // eye this far behind the middle
    camera.half_height = h;
    camera.target = tr * fr.r + tu * fr.u + tf * fr.f;
    camera.eye = camera.target - back * fr.f;
    camera.near = 0.5 * span;
    camera.far = back + 0.5 * (hi.z() - lo.z()) + 0.5 * span;
    return camera;
  }

  // Perspective: each side of the inner rectangle is a plane through the eye with a fixed
  // normal; put each plane through the extreme point on its side. Left and right fix the
  // eye's (r, f) coordinates, top and bottom its (u, f) ones; the eye takes the further
  // back of the two f values and is centred in the looser direction.
  const double tv = std::tan(0.5 * options.vertical_fov_deg * kPi / 180.0);
  const double th = tv * aspect;
  const auto solve = [&](int axis, double c, double half, double t, double* e_axis, double* e_f) {
    const double a1 = t * (c + half), a2 = t * (c - half);
    double m1 = -std::numeric_limits<double>::infinity(), m2 = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : points_W) {
      const double pa = axis == 0 ? p.dot(fr.r) : p.dot(fr.u), pf = p.dot(fr.f);
      m1 = std::max(m1, pa - a1 * pf);
      m2 = std::min(m2, pa - a2 * pf);
    }
    *e_f = (m2 - m1) / (a1 - a2);
    // e_axis is computed for the final e_f by the caller through these bounds.
    e_axis[0] = m1;
    e_axis[1] = m2;
    e_axis[2] = a1;
    e_axis[3] = a2;
  };
  double bx[4], by[4], efx = 0.0, efy = 0.0;
  solve(0, xc, wf, th, bx, &efx);
  solve(1, yc, hf, tv, by, &efy);
  double ef = std::min(efx, efy) - 1e-6 * span;
  const double er = 0.5 * ((bx[0] + bx[2] * ef) + (bx[1] + bx[3] * ef));
  const double eu = 0.5 * ((by[0] + by[2] * ef) + (by[1] + by[3] * ef));
  camera.eye = er * fr.r + eu * fr.u + ef * fr.f;
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0.0;
  for (const Eigen::Vector3d& p : points_W) {
    const double d = (p - camera.eye).dot(fr.f);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  camera.target = camera.eye + 0.5 * (dmin + dmax) * fr.f;
  camera.far = 1.5 * dmax + span;
  camera.near = std::max(0.5 * dmin, 1e-5 * camera.far);
  return camera;
}

}  // namespace nudge::render
