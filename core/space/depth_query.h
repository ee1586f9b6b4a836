#pragma once
// The penetration depth of the robot into one active part at one configuration (issue 5),
// the per-pose query under the post-pass over a path (core/analysis/penetration_analysis.h), the
// run turn and the local optimisation. collision/ implements it (collision/depth_post_pass.h,
// Bullet's GJK/EPA checked by an exact test); no Bullet type appears here.
//
// Depth of part p at configuration c: PD = min |t| over translations t of p (from its
// original pose, the robot at c.robot) that leave p's interior clear of the robot's. It is
// given as a bracket [lower, upper]: lower <= PD <= upper, equal when the computation is
// exact (convex robot and part, or convex pieces that reach the same answer).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/space/configuration.h"
#include "core/scene/scene.h"

namespace nudge {

/// The depth of one active part at one configuration.
struct PartDepth {
  double lower = 0.0;
  double upper = 0.0;
  /// Unit world direction along which moving the part by `upper` clears it; zero when
  /// the part is not penetrated.
  Eigen::Vector3d escape_direction = Eigen::Vector3d::Zero();
  /// An exact collision query (the checker's, at upper plus a few contact tolerances along
  /// escape_direction) confirmed that the translation clears the part. True when the part
  /// is not penetrated; false when not checked (DepthDetail::kBracket).
  bool confirmed = true;
  /// The pieces' translation did not clear the part in the exact query and `upper` comes
  /// from a search along escape_direction with that query instead.
  bool upper_from_checker = false;
  int penetrating_pairs = 0;   ///< convex piece pairs (robot piece, part piece) overlapping
  int uncertified_pairs = 0;   ///< pairs too large for the exact test (lower bound 0 there)
  int epa_runs = 0;            ///< Bullet EPA runs, retries included
  int epa_unreliable = 0;      ///< first runs that ended other than "accuracy reached"
                               ///< (fell back, ran out of vertices, invalid hull, ...)
  int epa_inconsistent = 0;    ///< first runs whose depth disagreed with their own normal
  int epa_corrected = 0;       ///< pairs where EPA's raw depth was off the certified one
  int epa_still_wrong = 0;     ///< pairs where even EPA's validated retries were off
};

/// How much of the work a depth query does: the exact bracket only (the sweep along a
/// path), or also Bullet's EPA on every penetrating pair for the record and the
/// confirmation of the upper bound by an exact collision query (kFull).
enum class DepthDetail { kBracket, kFull };

/// Computes PartDepth for a scene's active parts; one per thread (not thread-safe).
class PenetrationDepthAnalyser {
 public:
  virtual ~PenetrationDepthAnalyser() = default;
  PenetrationDepthAnalyser& operator=(const PenetrationDepthAnalyser&) = delete;

  /// Depth of the robot at c.robot into active part `part_index` (an index into
  /// Scene::parts) at its original pose. c.offsets must hold one offset per active part;
  /// the part's offset there is tried as an escape direction.
  PartDepth Depth(const Configuration& c, std::size_t part_index,
                  DepthDetail detail = DepthDetail::kFull);
  /// The exact smallest s >= 0 such that active part `part_index`, displaced by
  /// c.offsets[its slot] + s u (u: a unit world direction), leaves the robot at c.robot clear
  /// (interiors disjoint; the convex pieces' answer, no contact tolerance), or `cap` when
  /// that is not below cap. 0 when the displaced part does not penetrate the robot. Moving
  /// the robot by -s u instead clears the part just the same (a translation of either).
  /// Used by the local optimisation (core/analysis/local_optimiser.h) to push robot poses off a part
  /// along a chosen direction.
  double ClearingAlong(const Configuration& c, std::size_t part_index, const Eigen::Vector3d& u,
                       double cap);
  const std::vector<std::size_t>& ActiveParts() const { return active_parts_; }

 protected:
  explicit PenetrationDepthAnalyser(const Scene& scene);
  PenetrationDepthAnalyser(const PenetrationDepthAnalyser&) = default;

 private:
  /// `slot`: the part's index into c.offsets.
  virtual PartDepth DoDepth(const Configuration& c, std::size_t part_index, std::size_t slot,
                            DepthDetail detail) = 0;
  virtual double DoClearingAlong(const Configuration& c, std::size_t part_index, std::size_t slot,
                                 const Eigen::Vector3d& u, double cap) = 0;
  std::size_t CheckedSlot(const Configuration& c, std::size_t part_index, const char* what) const;

  std::vector<std::size_t> active_parts_;
  std::size_t part_count_ = 0;
};

}  // namespace nudge
