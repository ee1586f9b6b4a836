#include "collision/depth_post_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "collision/mesh_identity.h"

namespace nudge::collision {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool BoxesOverlap(const Aabb& a, const Aabb& b) {
  return (a.min.array() < b.max.array()).all() && (b.min.array() < a.max.array()).all();
}

/// Whether box b moved by s u for some s in [0, s_max] overlaps box a (closed boxes).
bool SweptBoxesMeet(const Aabb& a, const Aabb& b, const Vector3d& u, double s_max) {
  double lo = 0.0, hi = s_max;
  for (int k = 0; k < 3; ++k) {
    // b.min + s u <= a.max and b.max + s u >= a.min.
    const double uk = u[k];
    if (uk == 0.0) {
      if (b.min[k] > a.max[k] || b.max[k] < a.min[k]) return false;
      continue;
    }
    double s1 = (a.max[k] - b.min[k]) / uk, s2 = (a.min[k] - b.max[k]) / uk;
    if (uk < 0.0) std::swap(s1, s2);
    hi = std::min(hi, s1);
    lo = std::max(lo, s2);
    if (lo > hi) return false;
  }
  return true;
}

/// A box holding `box` under x -> R x + p (conservative: the box of the rotated box).
Aabb BoxUnder(const Aabb& box, const Matrix3d& R, const Vector3d& p) {
  Aabb out;
  if (box.Empty()) return out;
  const Vector3d centre = R * box.Centre() + p;
  const Vector3d half = R.cwiseAbs() * (0.5 * box.Size());
  out.min = centre - half;
  out.max = centre + half;
  return out;
}

struct Body {
  std::vector<ConvexPolytope> pieces;
  Aabb box;
};

/// A body's convex pieces, decomposed on first use: until then its mesh (a copy, released
/// once decomposed) and a box that holds every piece the decomposition can give (the
/// mesh's box, grown by a millionth of its diagonal for the rounding of cut vertices).
/// Bodies of equal meshes share one.
struct LazyBody {
  std::string name;  ///< the first body's name, for on_decompose
  std::unique_ptr<const TriangleMesh> mesh;
  std::size_t triangles = 0;
  Aabb bound;
  std::optional<Body> body;
};

std::shared_ptr<LazyBody> MakeLazy(const std::string& name, const TriangleMesh& mesh) {
  auto lazy = std::make_shared<LazyBody>();
  lazy->name = name;
  lazy->triangles = mesh.TriangleCount();
  lazy->bound = mesh.Bounds();
  if (!lazy->bound.Empty()) {
    const double pad = 1e-6 * lazy->bound.Size().norm() + 1e-300;
    lazy->bound.min.array() -= pad;
    lazy->bound.max.array() += pad;
  }
  lazy->mesh = std::make_unique<const TriangleMesh>(mesh);
  return lazy;
}

class DepthPostPass final : public PenetrationDepthAnalyser {
 public:
  DepthPostPass(const Scene& scene, const CollisionChecker& checker, const PostPassOptions& options)
      : PenetrationDepthAnalyser(scene), options_(options), checker_(checker.Clone()) {
    // The checker's stop (the command's deadline and interrupt) ends the decomposition too.
    options_.decomposition.stop = checker.Stop();
    robot_ = MakeLazy(scene.robot.name, scene.robot.mesh);
    parts_.resize(scene.parts.size());
    poses_.resize(scene.parts.size());
    std::unordered_multimap<std::size_t, std::size_t> first_with_hash;  // mesh hash -> part
    for (const std::size_t i : ActiveParts()) {
      const TriangleMesh& mesh = scene.parts[i].mesh;
      const std::size_t hash = MeshHash(mesh);
      const auto [begin, end] = first_with_hash.equal_range(hash);
      for (auto it = begin; it != end && !parts_[i]; ++it)
        if (SameMesh(scene.parts[it->second].mesh, mesh)) parts_[i] = parts_[it->second];
      if (!parts_[i]) {
        parts_[i] = MakeLazy(scene.parts[i].name, mesh);
        first_with_hash.emplace(hash, i);
      }
      poses_[i] = scene.parts[i].pose;
    }
    tolerance_ = checker_->ContactTolerance();
    scene_size_ = SceneSize(scene);
  }

 private:
  PartDepth DoDepth(const Configuration& c, std::size_t part_index, std::size_t slot,
                    DepthDetail detail) override {
    DepthOptions depth_options = options_.depth;
    depth_options.run_epa = depth_options.run_epa && detail == DepthDetail::kFull;
    PartDepth out;
    const Pose& X_WP = poses_[part_index];
    const Matrix3d R_WP = X_WP.rotation.toRotationMatrix();
    const Matrix3d R_PR = R_WP.transpose() * c.robot.rotation.toRotationMatrix();
    const Vector3d p_PR = R_WP.transpose() * (c.robot.position - X_WP.position);

    // A cheap rejection on the whole body first (most samples of a path are far from most
    // parts): the robot's box moved into the part's frame, 8 corners' worth of work; the
    // bodies' bounds until they are decomposed, so that a part the path never comes near
    // is never decomposed.
    if (!BoxesOverlap(BoxUnder(Bound(*robot_), R_PR, p_PR), Bound(*parts_[part_index]))) return out;
    const Body* robot = Decomposed(*robot_);
    const Body* decomposed = robot ? Decomposed(*parts_[part_index]) : nullptr;
    if (!decomposed) return Unknown();
    const Body& part = *decomposed;
    if (!BoxesOverlap(BoxUnder(robot->box, R_PR, p_PR), part.box)) return out;
    PlaceRobot(R_PR, p_PR);

    double lower = 0.0;
    std::vector<Vector3d> candidates;
    Vector3d single_direction = Vector3d::Zero();
    double single_upper = 0.0;
    for (std::size_t ia = 0; ia < robot->pieces.size(); ++ia) {
      if (!BoxesOverlap(robot_boxes_[ia], part.box)) continue;
      const ConvexPolytope& a = Placed(ia);
      if (!BoxesOverlap(a.box, part.box)) continue;
      for (const ConvexPolytope& b : part.pieces) {
        if (!BoxesOverlap(a.box, b.box)) continue;
        const PairDepth d = PenetrationDepth(a, b, depth_options);
        if (!d.penetrating) continue;
        ++out.penetrating_pairs;
        if (!d.certified) ++out.uncertified_pairs;
        if (d.epa.status != EpaRecord::Status::kNotRun) {
          out.epa_runs += d.epa.tries;
          if (!Reliable(d.epa.status)) ++out.epa_unreliable;
          if (!d.epa.raw_consistent) ++out.epa_inconsistent;
          const double tol = kBulletEpaAccuracy + 1e-9 * scene_size_;
          if (d.certified && std::abs(d.epa.raw_depth - d.lower) > tol) ++out.epa_corrected;
          if (d.certified && !d.epa.agrees) ++out.epa_still_wrong;
        }
        lower = std::max(lower, d.lower);
        if (d.direction.norm() > 0.5) candidates.push_back(d.direction);
        single_direction = d.direction;
        single_upper = d.upper;
      }
    }
    if (out.penetrating_pairs == 0) return out;
    out.lower = lower;

    double upper = kInf;
    Vector3d direction = Vector3d::Zero();
    if (out.penetrating_pairs == 1 && robot->pieces.size() == 1 && part.pieces.size() == 1) {
      upper = single_upper;
      direction = single_direction;
    } else {
      const Vector3d used = c.offsets[slot];
      if (used.norm() > 0.0) candidates.push_back(R_WP.transpose() * used.normalized());
      for (int k = 0; k < 3; ++k) {
        candidates.push_back(Vector3d::Unit(k));
        candidates.push_back(-Vector3d::Unit(k));
      }
      slabs_.clear();
      slab_index_.assign(robot_in_part_.size() * part.pieces.size(), -1);
      for (const Vector3d& u : candidates) {
        // A part of many pieces takes a while per direction: the stop is polled here too.
        if (options_.decomposition.stop.Stopped()) return Unknown();
        const double s = ClearingLength(part, u, upper);
        if (s < upper) {
          upper = s;
          direction = u;
        }
      }
    }
    out.upper = std::max(upper, lower);
    out.escape_direction = R_WP * direction;
    out.confirmed = false;  // not asked: kBracket
    if (options_.confirm && detail == DepthDetail::kFull) Confirm(c, part_index, slot, out);
    return out;
  }

  /// The robot's pieces in the part's frame, placed lazily: each piece's conservative box
  /// (its box under the motion) first, the piece itself only where that box reaches the
  /// part (or, in ClearingLength, the part's swept box).
  void PlaceRobot(const Matrix3d& R_PR, const Vector3d& p_PR) {
    const Body& robot = *robot_->body;
    R_PR_ = R_PR;
    p_PR_ = p_PR;
    robot_boxes_.resize(robot.pieces.size());
    robot_in_part_.resize(robot.pieces.size());
    placed_.assign(robot.pieces.size(), 0);
    for (std::size_t ia = 0; ia < robot.pieces.size(); ++ia)
      robot_boxes_[ia] = BoxUnder(robot.pieces[ia].box, R_PR, p_PR);
  }

  /// A box holding the body's pieces: their own box once decomposed, else its bound.
  static const Aabb& Bound(const LazyBody& lazy) { return lazy.body ? lazy.body->box : lazy.bound; }

  /// The body's pieces, decomposed now if they were not yet; null when the stop ended the
  /// decomposition (the body stays undecomposed).
  const Body* Decomposed(LazyBody& lazy) {
    if (lazy.body) return &*lazy.body;
    if (options_.on_decompose) options_.on_decompose(lazy.name, lazy.triangles);
    try {
      Body body;
      body.pieces = DecomposeConvex(*lazy.mesh, options_.decomposition).pieces;
      for (const ConvexPolytope& p : body.pieces) body.box.Extend(p.box);
      lazy.body = std::move(body);
    } catch (const StopRequested&) {
      return nullptr;
    }
    lazy.mesh.reset();
    return &*lazy.body;
  }

  /// The answer of a query the stop cut short (its body could not be decomposed): nothing
  /// known, [0, infinity), unconfirmed. The caller polls the same stop and drops it.
  static PartDepth Unknown() {
    PartDepth out;
    out.upper = kInf;
    out.confirmed = false;
    return out;
  }

  /// The part displaced by its offset is the part at its pose with the robot moved by
  /// minus the offset (a translation): the robot is placed at c.robot.position - offset.
  double DoClearingAlong(const Configuration& c, std::size_t part_index, std::size_t slot,
                         const Vector3d& u, double cap) override {
    const Pose& X_WP = poses_[part_index];
    const Matrix3d R_WP = X_WP.rotation.toRotationMatrix();
    const Matrix3d R_PR = R_WP.transpose() * c.robot.rotation.toRotationMatrix();
    const Vector3d p_PR = R_WP.transpose() * (c.robot.position - c.offsets[slot] - X_WP.position);
    const Vector3d u_P = R_WP.transpose() * u;
    // Nothing to clear unless some robot piece's box meets the part's box swept along u
    // (the bounds first: a body far from the query is never decomposed).
    if (!SweptBoxesMeet(BoxUnder(Bound(*robot_), R_PR, p_PR), Bound(*parts_[part_index]), u_P, 0.0)) return 0.0;
    const Body* robot = Decomposed(*robot_);
    const Body* decomposed = robot ? Decomposed(*parts_[part_index]) : nullptr;
    if (!decomposed) return cap;  // stopped: no clearing is known below cap
    const Body& part = *decomposed;
    if (!SweptBoxesMeet(BoxUnder(robot->box, R_PR, p_PR), part.box, u_P, 0.0)) return 0.0;
    PlaceRobot(R_PR, p_PR);
    slabs_.clear();
    slab_index_.assign(robot_in_part_.size() * part.pieces.size(), -1);
    return ClearingLength(part, u_P, cap);
  }

  /// Smallest s >= 0 with the part moved by s u clear of every robot piece, or `cap` when
  /// that is not below cap.
  double ClearingLength(const Body& part, const Vector3d& u, double cap) {
    intervals_.clear();
    const std::size_t nb = part.pieces.size();
    for (std::size_t ia = 0; ia < robot_in_part_.size(); ++ia)
      for (std::size_t ib = 0; ib < nb; ++ib) {
        const ConvexPolytope& b = part.pieces[ib];
        if (!SweptBoxesMeet(robot_boxes_[ia], b.box, u, cap)) continue;
        const ConvexPolytope& a = Placed(ia);
        if (!SweptBoxesMeet(a.box, b.box, u, cap)) continue;
        // The pair's slabs, computed once per query and reused for every direction.
        const std::size_t key = ia * nb + ib;
        if (slab_index_[key] < 0) {
          slab_index_[key] = static_cast<int>(slabs_.size());
          slabs_.push_back(ComputeSlabs(a, b));
        }
        const OverlapInterval i = OverlapAlong(slabs_[static_cast<std::size_t>(slab_index_[key])], u);
        if (!i.empty && i.hi > 0.0) intervals_.emplace_back(i.lo, i.hi);
      }
    std::sort(intervals_.begin(), intervals_.end());
    double s = 0.0;
    for (const auto& [lo, hi] : intervals_) {
      if (lo >= s) break;  // s lies outside this and every later interval
      s = std::max(s, hi);
      if (s >= cap) return cap;
    }
    return s;
  }

  /// Robot piece `ia` in the part's frame of the current query (placed on first use).
  const ConvexPolytope& Placed(std::size_t ia) {
    if (!placed_[ia]) {
      robot_in_part_[ia] = robot_->body->pieces[ia].Transformed(R_PR_, p_PR_);
      placed_[ia] = 1;
    }
    return robot_in_part_[ia];
  }

  void Confirm(const Configuration& c, std::size_t part_index, std::size_t slot, PartDepth& out) {
    const double delta = 4.0 * tolerance_ + 1e-12 * scene_size_;
    Configuration moved = c;
    const auto clear = [&](double s) {
      moved.offsets[slot] = s * out.escape_direction;
      return !checker_->TouchesPart(moved, part_index);
    };
    if (clear(out.upper + delta)) {
      out.confirmed = true;
      return;
    }
    // The pieces' answer does not clear the mesh: search along the direction with the
    // exact query.
    double lo = out.upper + delta, hi = 2.0 * lo;
    while (!clear(hi)) {
      lo = hi;
      hi *= 2.0;
      if (hi > 4.0 * scene_size_) {
        out.confirmed = false;
        return;
      }
    }
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (clear(mid) ? hi : lo) = mid;
    }
    out.upper = hi;
    out.upper_from_checker = true;
    out.confirmed = true;
  }

  PostPassOptions options_;
  std::unique_ptr<CollisionChecker> checker_;
  std::shared_ptr<LazyBody> robot_;
  std::vector<std::shared_ptr<LazyBody>> parts_;  ///< index-aligned with Scene::parts (null: passive)
  std::vector<Pose> poses_;
  double tolerance_ = 0.0;
  double scene_size_ = 1.0;
  std::vector<ConvexPolytope> robot_in_part_;            ///< scratch: placed pieces
  std::vector<Aabb> robot_boxes_;                        ///< scratch: their conservative boxes
  std::vector<char> placed_;                             ///< scratch: robot_in_part_[i] valid
  Matrix3d R_PR_ = Matrix3d::Identity();                 ///< the current query's placement
  Vector3d p_PR_ = Vector3d::Zero();
  std::vector<std::pair<double, double>> intervals_;     ///< scratch
  std::vector<PairSlabs> slabs_;                         ///< scratch: per piece pair
  std::vector<int> slab_index_;                          ///< pair -> slabs_ index, -1 if none
};

}  // namespace

std::unique_ptr<PenetrationDepthAnalyser> MakePenetrationAnalyser(const Scene& scene,
                                                                  const CollisionChecker& checker,
                                                                  const PostPassOptions& options) {
  return std::make_unique<DepthPostPass>(scene, checker, options);
}

}  // namespace nudge::collision
