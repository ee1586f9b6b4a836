#include "core/plan/shape_alignment.h"

#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace nudge {
namespace {

/// Covariance of the surface about its area centroid; nullopt for a mesh without area.
std::optional<Eigen::Matrix3d> SurfaceCovariance(const TriangleMesh& mesh) {
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double da = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d sum = a + b + c;
    area += da;
    first += da / 3.0 * sum;
    // The integral of x x^T over a triangle of area A: A / 12 (sum_i v_i v_i^T + s s^T).
    second += da / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  if (!(area > 0.0)) return std::nullopt;
  const Eigen::Vector3d centroid = first / area;
  return Eigen::Matrix3d(second / area - centroid * centroid.transpose());
}

double Angle(const Eigen::Quaterniond& q) { return 2.0 * std::acos(std::min(1.0, std::abs(q.w()))); }

/// The rotation turning unit `axis` onto the nearest signed frame axis, least turn.
Eigen::Quaterniond OntoNearestAxis(const Eigen::Vector3d& axis) {
  Eigen::Index k = 0;
  axis.cwiseAbs().maxCoeff(&k);
  const Eigen::Vector3d target = Eigen::Vector3d::Unit(k) * (axis[k] < 0.0 ? -1.0 : 1.0);
  return Eigen::Quaterniond::FromTwoVectors(axis, target);
}

/// The rotation mapping each column of `axes` (an orthonormal frame) onto a signed frame
/// axis that turns least: the signed permutation P with det P = det axes maximising trace.
Eigen::Quaterniond OntoFrame(const Eigen::Matrix3d& axes) {
  const std::array<std::array<int, 3>, 6> permutations{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double best_trace = -4.0;
  for (const auto& p : permutations)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d target = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) target(p[i], i) = (signs >> i) & 1 ? -1.0 : 1.0;
      const Eigen::Matrix3d s = target * axes.transpose();  // axes column i -> target column i
      if (s.determinant() < 0.0) continue;
      if (const double tr = s.trace(); tr > best_trace) {
        best_trace = tr;
        best = s;
      }
    }
  return Eigen::Quaterniond(best).normalized();
}

}  // namespace

std::optional<Eigen::Quaterniond> ShapeAlignment(const TriangleMesh& mesh) {
  const std::optional<Eigen::Matrix3d> cov = SurfaceCovariance(mesh);
  if (!cov) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(*cov);
  const Eigen::Vector3d l = eig.eigenvalues();  // ascending
  if (!(l[2] > 0.0)) return std::nullopt;
  const double tol = kShapeAxisDistinct * l[2];
  const bool gap01 = l[1] - l[0] > tol;
  const bool gap12 = l[2] - l[1] > tol;
  std::optional<Eigen::Quaterniond> s;
  if (gap01 && gap12)
    s = OntoFrame(eig.eigenvectors());
  else if (gap01)  // the smallest stands apart
    s = OntoNearestAxis(eig.eigenvectors().col(0));
  else if (gap12)  // the largest stands apart
    s = OntoNearestAxis(eig.eigenvectors().col(2));
  if (!s || Angle(*s) < kShapeAligned) return std::nullopt;
  return s->normalized();
}

}  // namespace nudge
