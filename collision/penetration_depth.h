#pragma once
// Exact translational penetration depth of two convex polytopes, with Bullet's GJK/EPA run
// alongside and checked against it (issue 5, "Penetration depth post-pass").
//
// Contract: the certified value is the minimum over the separating axes (the face normals
// of A and of B, the cross products of their edge directions) of depth(u) = h_A(u) + h_B(-u),
// which for polytopes is the penetration depth exactly; rounded polytopes add their radii.
// EPA's answer is validated, never reported unchecked: its raw depth, status, corrected
// answer and whether it agrees with the certified value are returned (EpaRecord). Pairs
// above DepthOptions::max_sat_work fall back to EPA's validated upper bound with lower
// bound 0 and `certified` false. Why the separating axes give the exact depth, EPA's
// measured traps and the cost: docs/algorithms.md, "Exact penetration depth of convex
// polytopes".

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/triangle_mesh.h"

namespace nudge::collision {

/// Bullet's EPA stops when the support lies within this of its closest face (absolute,
/// scene units: EPA_ACCURACY in btGjkEpa2.cpp and btGjkEpa3.h).
inline constexpr double kBulletEpaAccuracy = 1e-4;

/// A convex polytope, optionally rounded by `radius`, in some frame.
struct ConvexPolytope {
  std::vector<Eigen::Vector3d> vertices;         ///< the hull's vertices
  std::vector<Eigen::Vector3d> face_normals;     ///< unit, outward, distinct
  std::vector<Eigen::Vector3d> edge_directions;  ///< unit, distinct up to sign
  double radius = 0.0;                           ///< >= 0
  Aabb box;                                      ///< of the vertices, grown by radius

  /// h(u) = max over vertices of u.v, plus radius |u|.
  double Support(const Eigen::Vector3d& u) const;
  /// The polytope under x -> R x + p.
  ConvexPolytope Transformed(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) const;
};

/// The convex hull of `points` (Bullet's btConvexHullComputer, no shrink), rounded by
/// `radius`. Handles fewer than four points and flat sets (then face normals are the two
/// sides of the plane, or none). `points` must not be empty.
ConvexPolytope MakeConvexPolytope(const std::vector<Eigen::Vector3d>& points, double radius = 0.0);

/// Computes the face normals, edge directions and box of a polytope whose vertices and
/// faces are known (faces as vertex loops, counter-clockwise seen from outside), without a
/// hull computation: for cells whose planes are exact already.
ConvexPolytope MakeConvexPolytopeFromFaces(const std::vector<Eigen::Vector3d>& vertices,
                                           const std::vector<std::vector<int>>& faces);

/// Bullet's EPA as run on one pair, for the record.
struct EpaRecord {
  enum class Status {
    kNotRun,          ///< the pair does not penetrate, or is handled without EPA
    kGjkSeparated,    ///< GJK found the cores apart although the SAT says they overlap
    kGjkFailed,
    kAccuracyReached, ///< EPA's normal termination
    kIterationLimit,  ///< EPA ran out of iterations (Bullet leaves the status "valid")
    kTouching,
    kDegenerated,
    kNonConvex,
    kInvalidHull,
    kOutOfFaces,
    kOutOfVertices,
    kFallBack,
    kFailed,
  };
  Status status = Status::kNotRun;  ///< of the first, unperturbed run
  double raw_depth = 0.0;           ///< EPA's depth of the first run
  Eigen::Vector3d raw_normal = Eigen::Vector3d::Zero();  ///< its normal (B's escape direction)
  double validated = 0.0;           ///< smallest depth(n) over the tries' normals (an upper bound)
  int tries = 0;                    ///< EPA runs (1 + retries)
  /// The raw run was trustworthy: status kAccuracyReached and |raw_depth - depth(raw normal)|
  /// within EPA's accuracy. Otherwise it was retried.
  bool raw_consistent = false;
  /// The corrected answer equals the certified depth (within tolerance); only meaningful
  /// when the pair's depth is certified.
  bool agrees = false;
};
std::string ToString(EpaRecord::Status status);
/// Whether a status is a normal EPA termination (kAccuracyReached).
bool Reliable(EpaRecord::Status status);

struct DepthOptions {
  bool run_epa = true;          ///< run Bullet's EPA on penetrating pairs (for the record)
  double max_sat_work = 5e7;    ///< axes times vertices above which the SAT is skipped
};

/// The penetration depth of a pair: B must move at least `lower` and moving it `upper`
/// along `direction` separates it from A (the two then touch).
struct PairDepth {
  bool penetrating = false;     ///< interiors overlap (depth > 0)
  double lower = 0.0;
  double upper = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit; zero when not penetrating
  bool certified = true;        ///< lower == upper == PD (the SAT ran, or no overlap)
  EpaRecord epa;
};

/// PD of A and B given in the same frame (see the header comment).
PairDepth PenetrationDepth(const ConvexPolytope& a, const ConvexPolytope& b,
                           const DepthOptions& options = {});

/// The open interval (s_lo, s_hi) of s for which B moved by s u overlaps A's interior
/// (both cores, radius 0; u need not be unit), or empty = true. Exact: the interval is the
/// intersection of the line s u with D's interior, bounded by the SAT axes' slabs.
struct OverlapInterval {
  bool empty = true;
  double lo = 0.0;
  double hi = 0.0;
};
OverlapInterval OverlapAlong(const ConvexPolytope& a, const ConvexPolytope& b,
                             const Eigen::Vector3d& u);

/// The SAT axes of a pair with both polytopes' projections on each: what OverlapAlong
/// needs, computed once for the many directions a post-pass tries.
struct PairSlabs {
  std::vector<Eigen::Vector3d> axes;
  std::vector<double> a_lo, a_hi, b_lo, b_hi;
};
PairSlabs ComputeSlabs(const ConvexPolytope& a, const ConvexPolytope& b);
OverlapInterval OverlapAlong(const PairSlabs& slabs, const Eigen::Vector3d& u);

/// Distinct-up-to-sign axes whose slabs bound D = A - B: A's and B's face normals and the
/// normalised cross products of their edge directions.
std::vector<Eigen::Vector3d> SeparatingAxes(const ConvexPolytope& a, const ConvexPolytope& b);

}  // namespace nudge::collision
