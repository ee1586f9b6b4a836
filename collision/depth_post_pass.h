#pragma once
// The penetration-depth post-pass's per-configuration depth on Bullet (implements
// core/space/depth_query.h; AnalysePathPenetration in core/analysis/penetration_analysis.h walks the path).
//
// The robot and the active parts are decomposed into convex pieces
// (collision/convex_decomposition.h: exact, union = the solid), each on the first query
// whose configuration brings the robot's box into the part's box (the bodies' mesh boxes
// until then): a part the path never comes near is never decomposed, the decomposition
// growing as n^1.6 in a body's triangles (17.8 s for 204,800). Parts of equal meshes share
// one decomposition (collision/mesh_identity.h). At a configuration the
// robot's pieces are placed in the part's frame (the part at its original pose), piece
// pairs whose boxes overlap get their exact pairwise depth with Bullet's EPA checked
// against it (collision/penetration_depth.h), and:
// - lower = the largest pairwise depth (each piece lies in its body, so clearing the body
//   clears every pair);
// - upper = the shortest translation found that clears every pair: for each candidate
//   direction u (every penetrating pair's escape direction, the direction of the offset the
//   path used there, and the part frame's six axis directions) the exact smallest s >= 0
//   with B + s u clear of every robot piece (the union of the pairs' open overlap
//   intervals along u, collision/penetration_depth.h OverlapAlong, stepped over from
//   s = 0), minimised over the candidates. A convex robot and a convex part give one pair
//   and lower == upper.
// - the translation upper * u is confirmed with the collision checker's exact query
//   (TouchesPart with the part displaced by (upper + 4 contact tolerances) u): `confirmed`.
//   If it still touches (pieces and triangles disagree, e.g. a self-intersecting mesh),
//   the checker itself is searched along u (doubling, then 40 bisections), and that clear
//   length becomes `upper` (`upper_from_checker`).
// Cost: most samples of a path are far from most parts, so each query first compares the
// robot's box moved into the part's frame (8 corners' worth) with the part's box and stops
// there; the robot's pieces are then placed lazily, only those whose moved box reaches the
// part (or, in the clearing search, the part's swept box). Measured on pins-4 (5 paths,
// 1569 configurations each, best of 3): 0.67 -> 0.41 us per configuration, identical
// answers.
// DepthDetail::kBracket skips EPA and the confirmation (`confirmed` false: not checked).
// With the used offset as a candidate, upper <= |used offset| wherever that offset clears
// the part, so lower <= PD <= upper <= used displacement <= play on a valid path.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "collision/convex_decomposition.h"
#include "collision/penetration_depth.h"
#include "core/space/collision_checker.h"
#include "core/space/depth_query.h"
#include "core/scene/scene.h"

namespace nudge::collision {

struct PostPassOptions {
  DepthOptions depth;
  DecompositionOptions decomposition;
  /// Confirm each upper bound with the checker's exact query (and search with it when the
  /// pieces' answer does not clear).
  bool confirm = true;
  /// Called before a body (the robot, or an active part by the first of its name) is
  /// decomposed, with its triangle count: for progress lines, and for tests.
  std::function<void(const std::string& body, std::size_t triangles)> on_decompose;
};

/// An analyser for `scene`; `checker` (built from the same scene) is cloned for the
/// confirmation queries. Copies the robot's and the active parts' meshes, decomposed when a
/// query first needs them (above). The checker's stop at construction (the command's
/// deadline and interrupt) ends a decomposition, or a query's search over the escape
/// directions: the query answers "nothing known" (depth
/// in [0, infinity), unconfirmed; ClearingAlong: `cap`), and the body is decomposed by a
/// later query if the stop allows; the callers poll the same stop and drop such answers.
std::unique_ptr<PenetrationDepthAnalyser> MakePenetrationAnalyser(const Scene& scene,
                                                                  const CollisionChecker& checker,
                                                                  const PostPassOptions& options = {});

}  // namespace nudge::collision
