#pragma once
// Exact triangle-triangle separation by the separating axis theorem, the narrowphase of the
// Bullet backend (collision/tree_query.h).
//
// Two triangles are disjoint exactly when one of 17 axes separates their projections: the
// two normals, the 9 cross products of an edge of one with an edge of the other, and (for
// coplanar pairs) the 6 in-plane edge normals n x e. Testing all 17 is correct in every
// case (any separating axis proves separation) and complete (coplanar pairs are covered by
// the in-plane axes). Axes of zero length (parallel edges) are skipped.
//
// The gap along a unit axis is a lower bound on the distance between the triangles, so
// the largest gap over the axes is one too (used to skip poses along a motion).

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace nudge::collision {

namespace detail {

/// Gap between the projections of a and b on axis L (not normalised): > 0 when separated.
inline double ProjectionGap(const Eigen::Vector3d* a, const Eigen::Vector3d* b,
                            const Eigen::Vector3d& L) {
  const double a0 = a[0].dot(L), a1 = a[1].dot(L), a2 = a[2].dot(L);
  const double b0 = b[0].dot(L), b1 = b[1].dot(L), b2 = b[2].dot(L);
  // Nested two-argument min and max, not the initializer-list overloads: the same values,
  // but those were calls to std::min_element in the sanitizer build (not inlined there),
  // 9 % of a min-play run's time.
  const double amin = std::min(a0, std::min(a1, a2)), amax = std::max(a0, std::max(a1, a2));
  const double bmin = std::min(b0, std::min(b1, b2)), bmax = std::max(b0, std::max(b1, b2));
  return std::max(bmin - amax, amin - bmax);
}

/// Calls visit(L) for the 17 candidate axes, stopping when it returns true.
template <typename Visit>
inline bool ForEachAxis(const Eigen::Vector3d* a, const Eigen::Vector3d* b, Visit&& visit) {
  const Eigen::Vector3d ea[3] = {a[1] - a[0], a[2] - a[1], a[0] - a[2]};
  const Eigen::Vector3d eb[3] = {b[1] - b[0], b[2] - b[1], b[0] - b[2]};
  const Eigen::Vector3d na = ea[0].cross(ea[1]);
  const Eigen::Vector3d nb = eb[0].cross(eb[1]);
  if (visit(na) || visit(nb)) return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (visit(ea[i].cross(eb[j]))) return true;
  for (int i = 0; i < 3; ++i)
    if (visit(na.cross(ea[i])) || visit(nb.cross(eb[i]))) return true;
  return false;
}

}  // namespace detail

/// True when some axis separates a and b by more than `tolerance` (>= 0): then the
/// triangles are more than `tolerance` apart. False means they touch or intersect, or are
/// closer than `tolerance`.
inline bool TrianglesSeparated(const Eigen::Vector3d* a, const Eigen::Vector3d* b,
                               double tolerance) {
  const double tol2 = tolerance * tolerance;
  return detail::ForEachAxis(a, b, [&](const Eigen::Vector3d& L) {
    const double l2 = L.squaredNorm();
    if (l2 == 0.0) return false;
    const double gap = detail::ProjectionGap(a, b, L);
    return gap > 0.0 && gap * gap > tol2 * l2;
  });
}

/// The largest gap over the 17 unit axes: > 0 is a lower bound on the distance between the
/// triangles; <= 0 means no axis separates them (they touch or intersect). Stops early once
/// the gap exceeds `enough`.
inline double TriangleGapLowerBound(const Eigen::Vector3d* a, const Eigen::Vector3d* b,
                                    double enough) {
  double best = -INFINITY;
  detail::ForEachAxis(a, b, [&](const Eigen::Vector3d& L) {
    const double l2 = L.squaredNorm();
    if (l2 == 0.0) return false;
    const double gap = detail::ProjectionGap(a, b, L);
    if (gap > 0.0) best = std::max(best, gap / std::sqrt(l2));
    return best > enough;
  });
  return best > -INFINITY ? best : 0.0;
}

}  // namespace nudge::collision
