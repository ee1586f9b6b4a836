#pragma once
// Separating-axis tests between two tree boxes in different frames (Gottschalk's OBB test
// as given in Ericson, Real-Time Collision Detection, 4.4.1): a robot node's box, placed
// in the part frame once per query, against a part node's box. Near-parallel axes are made
// conservative by adding 1e-12 to |R|.

#include <cmath>

#include <Eigen/Core>

#include "collision/mesh_tree.h"

namespace nudge::collision {

/// X_PR: maps robot-frame points into the part frame, p_P = R p_R + t.
struct RelativePose {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;

  RelativePose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
      : R(rotation), t(translation) {}
  Eigen::Vector3d Apply(const Eigen::Vector3d& p_R) const { return R * p_R + t; }
  Eigen::Vector3d ApplyInverse(const Eigen::Vector3d& p_P) const { return R.transpose() * (p_P - t); }
};

/// A robot node's box placed in the part frame: axes (columns) and centre, and the half
/// extents of the axis-aligned box (part frame, about the same centre) that holds it.
struct PlacedBox {
  Eigen::Matrix3d axes;
  Eigen::Vector3d centre;
  Eigen::Vector3d extent;
};

inline PlacedBox Place(const TreeNode& robot, const RelativePose& X) {
  PlacedBox out{X.R * robot.axes, X.Apply(robot.box_centre), Eigen::Vector3d::Zero()};
  // |axes| + 1e-12 as in BoxesSeparated: rounding can only make the hull larger.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.extent[i] += (std::abs(out.axes(i, j)) + 1e-12) * robot.box_half[j];
  return out;
}

/// The placed robot box's axis-aligned hull against the axis-aligned hull of a part node's
/// box (both in the part frame; the node's own box when it is axis-aligned): true when they
/// are more than `tolerance` apart along an axis. Three comparisons: a cheap first test
/// before the 15 axes, exact in the same way (each hull holds the box it bounds; the nodes
/// keep one box each, collision/mesh_tree.h, so an oriented node's hull is made here).
inline bool HullsSeparated(const PlacedBox& robot, const TreeNode& part, double tolerance) {
  for (int i = 0; i < 3; ++i) {
    double part_half = part.box_half[i];
    if (!part.aligned) {
      part_half = 0.0;
      for (int j = 0; j < 3; ++j) part_half += (std::abs(part.axes(i, j)) + 1e-12) * part.box_half[j];
    }
    if (std::abs(robot.centre[i] - part.box_centre[i]) > part_half + robot.extent[i] + tolerance) return true;
  }
  return false;
}

namespace detail {

/// |R| + eps, coefficient-wise, as plain scalars: the Eigen expression it replaces was a
/// call of its own in the sanitizer build (not inlined there), 4 % of a min-play run's time.
struct AbsMatrix {
  double m[3][3];
  double operator()(int i, int j) const { return m[i][j]; }
};

inline AbsMatrix Abs(const Eigen::Matrix3d& R, double eps) {
  AbsMatrix A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A.m[i][j] = std::abs(R(i, j)) + eps;
  return A;
}

}  // namespace detail

/// Box b (half extents `b`, axes R in a's frame, centre T in a's frame) against box a
/// (half extents `a`, centred at the origin of its own frame): true when one of the 15
/// axes separates them by more than `tolerance`.
inline bool BoxesSeparated(const Eigen::Matrix3d& R, const Eigen::Vector3d& T,
                           const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance) {
  const detail::AbsMatrix A = detail::Abs(R, 1e-12);
  for (int i = 0; i < 3; ++i)
    if (std::abs(T[i]) > a[i] + b[0] * A(i, 0) + b[1] * A(i, 1) + b[2] * A(i, 2) + tolerance)
      return true;
  for (int i = 0; i < 3; ++i)
    if (std::abs(T[0] * R(0, i) + T[1] * R(1, i) + T[2] * R(2, i)) >
        a[0] * A(0, i) + a[1] * A(1, i) + a[2] * A(2, i) + b[i] + tolerance)
      return true;
  // Edge axes A_i x B_j; their length is <= 1, so adding the tolerance unscaled keeps the
  // test conservative.
  if (std::abs(T[2] * R(1, 0) - T[1] * R(2, 0)) >
      a[1] * A(2, 0) + a[2] * A(1, 0) + b[1] * A(0, 2) + b[2] * A(0, 1) + tolerance) return true;
  if (std::abs(T[2] * R(1, 1) - T[1] * R(2, 1)) >
      a[1] * A(2, 1) + a[2] * A(1, 1) + b[0] * A(0, 2) + b[2] * A(0, 0) + tolerance) return true;
  if (std::abs(T[2] * R(1, 2) - T[1] * R(2, 2)) >
      a[1] * A(2, 2) + a[2] * A(1, 2) + b[0] * A(0, 1) + b[1] * A(0, 0) + tolerance) return true;
  if (std::abs(T[0] * R(2, 0) - T[2] * R(0, 0)) >
      a[0] * A(2, 0) + a[2] * A(0, 0) + b[1] * A(1, 2) + b[2] * A(1, 1) + tolerance) return true;
  if (std::abs(T[0] * R(2, 1) - T[2] * R(0, 1)) >
      a[0] * A(2, 1) + a[2] * A(0, 1) + b[0] * A(1, 2) + b[2] * A(1, 0) + tolerance) return true;
  if (std::abs(T[0] * R(2, 2) - T[2] * R(0, 2)) >
      a[0] * A(2, 2) + a[2] * A(0, 2) + b[0] * A(1, 1) + b[1] * A(1, 0) + tolerance) return true;
  if (std::abs(T[1] * R(0, 0) - T[0] * R(1, 0)) >
      a[0] * A(1, 0) + a[1] * A(0, 0) + b[1] * A(2, 2) + b[2] * A(2, 1) + tolerance) return true;
  if (std::abs(T[1] * R(0, 1) - T[0] * R(1, 1)) >
      a[0] * A(1, 1) + a[1] * A(0, 1) + b[0] * A(2, 2) + b[2] * A(2, 0) + tolerance) return true;
  if (std::abs(T[1] * R(0, 2) - T[0] * R(1, 2)) >
      a[0] * A(1, 2) + a[1] * A(0, 2) + b[0] * A(2, 1) + b[1] * A(2, 0) + tolerance) return true;
  return false;
}

/// The largest gap along the 6 face axes (unit vectors) for the same arguments: when > 0,
/// a lower bound on the distance between anything inside the two boxes.
inline double BoxGap(const Eigen::Matrix3d& R, const Eigen::Vector3d& T, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b) {
  const detail::AbsMatrix A = detail::Abs(R, 0.0);
  double gap = -INFINITY;
  for (int i = 0; i < 3; ++i)
    gap = std::max(gap, std::abs(T[i]) - (a[i] + b[0] * A(i, 0) + b[1] * A(i, 1) + b[2] * A(i, 2)));
  for (int i = 0; i < 3; ++i)
    gap = std::max(gap, std::abs(T[0] * R(0, i) + T[1] * R(1, i) + T[2] * R(2, i)) -
                            (a[0] * A(0, i) + a[1] * A(1, i) + a[2] * A(2, i) + b[i]));
  return gap;
}

/// R and T of a placed robot box in the frame of a part node's box.
inline void InPartBox(const PlacedBox& robot, const TreeNode& part, Eigen::Matrix3d& R,
                      Eigen::Vector3d& T) {
  if (part.aligned) {
    R = robot.axes;
    T = robot.centre - part.box_centre;
  } else {
    R.noalias() = part.axes.transpose() * robot.axes;
    T.noalias() = part.axes.transpose() * (robot.centre - part.box_centre);
  }
}

}  // namespace nudge::collision
