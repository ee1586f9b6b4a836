#include "collision/penetration_depth.h"

// Bullet's GJK/EPA as a header template (the same algorithm as btGjkEpaSolver2, see the
// header comment). It defines macros and the global typedefs U and U1: included here only.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa3.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

#include <Eigen/Geometry>

#include "core/util/demand.h"

namespace nudge::collision {
namespace {

using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEpaAccuracy = kBulletEpaAccuracy;

void AddDistinct(std::vector<Vector3d>& list, const Vector3d& d, bool up_to_sign) {
  for (const Vector3d& e : list) {
    const double c = e.dot(d);
    if (c > 1.0 - 1e-12 || (up_to_sign && c < -1.0 + 1e-12)) return;
  }
  list.push_back(d);
}

Vector3d NewellNormal(const std::vector<Vector3d>& loop) {
  Vector3d n = Vector3d::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vector3d& p = loop[i];
    const Vector3d& q = loop[(i + 1) % loop.size()];
    n += Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                  (p.x() - q.x()) * (p.y() + q.y()));
  }
  return n;
}

void FinishBox(ConvexPolytope& c) {
  c.box = Aabb{};
  for (const Vector3d& v : c.vertices) c.box.Extend(v);
  c.box.min.array() -= c.radius;
  c.box.max.array() += c.radius;
}

/// min and max of u.v over the vertices.
void Project(const std::vector<Vector3d>& vertices, const Vector3d& u, double& lo, double& hi) {
  lo = kInf;
  hi = -kInf;
  for (const Vector3d& v : vertices) {
    const double x = u.dot(v);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

/// depth(u) = h_A(u) + h_B(-u) for the cores.
double CoreDepthAlong(const ConvexPolytope& a, const ConvexPolytope& b, const Vector3d& u) {
  double alo, ahi, blo, bhi;
  Project(a.vertices, u, alo, ahi);
  Project(b.vertices, u, blo, bhi);
  return ahi - blo;
}

double PairSize(const ConvexPolytope& a, const ConvexPolytope& b) {
  Aabb box = a.box;
  box.Extend(b.box);
  return std::max(box.Size().norm(), 1e-300);
}

// ------------------------------------------------------------------ Bullet's EPA

/// The convex template btGjkEpa3.h asks for: a vertex list with an optional margin.
struct EpaShape {
  const std::vector<Vector3d>* vertices = nullptr;
  double margin = 0.0;
  btTransform transform = btTransform::getIdentity();

  btVector3 getLocalSupportWithMargin(const btVector3& d) const {
    const Vector3d u(d.x(), d.y(), d.z());
    const Vector3d* best = &vertices->front();
    double best_dot = -kInf;
    for (const Vector3d& v : *vertices) {
      const double x = u.dot(v);
      if (x > best_dot) {
        best_dot = x;
        best = &v;
      }
    }
    Vector3d s = *best;
    const double l = u.norm();
    if (margin > 0.0 && l > 0.0) s += (margin / l) * u;
    return btVector3(s.x(), s.y(), s.z());
  }
  const btTransform& getWorldTransform() const { return transform; }
};

EpaRecord::Status FromBullet(eEpaStatus s) {
  switch (s) {
    case eEpaValid: return EpaRecord::Status::kIterationLimit;
    case eEpaTouching: return EpaRecord::Status::kTouching;
    case eEpaDegenerated: return EpaRecord::Status::kDegenerated;
    case eEpaNonConvex: return EpaRecord::Status::kNonConvex;
    case eEpaInvalidHull: return EpaRecord::Status::kInvalidHull;
    case eEpaOutOfFaces: return EpaRecord::Status::kOutOfFaces;
    case eEpaOutOfVertices: return EpaRecord::Status::kOutOfVertices;
    case eEpaAccuraryReached: return EpaRecord::Status::kAccuracyReached;
    case eEpaFallBack: return EpaRecord::Status::kFallBack;
    case eEpaFailed: return EpaRecord::Status::kFailed;
  }
  return EpaRecord::Status::kFailed;
}

struct EpaRun {
  EpaRecord::Status status = EpaRecord::Status::kFailed;
  double depth = 0.0;
  Vector3d normal = Vector3d::Zero();  ///< B's escape direction, in the shapes' frame
};

/// One GJK + EPA run as btGjkEpaSolver2::Penetration does it (margins included in the
/// supports, the guess from B's to A's centre), keeping EPA's status.
EpaRun RunEpa(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b, double margin) {
  EpaShape sa{&a, margin, btTransform::getIdentity()};
  EpaShape sb{&b, margin, btTransform::getIdentity()};
  Vector3d ca = Vector3d::Zero(), cb = Vector3d::Zero();
  for (const Vector3d& v : a) ca += v;
  for (const Vector3d& v : b) cb += v;
  const Vector3d g = ca / static_cast<double>(a.size()) - cb / static_cast<double>(b.size());
  const btVector3 guess = g.norm() > 0.0 ? btVector3(g.x(), g.y(), g.z()) : btVector3(1, 0, 0);

  MinkowskiDiff<EpaShape> shape(sa, sb);
  btGjkEpaSolver3::sResults results;
  Initialize(sa, sb, results, shape);
  GJK<EpaShape> gjk(sa, sb);
  const eGjkStatus gjk_status = gjk.Evaluate(shape, -guess);
  EpaRun run;
  if (gjk_status == eGjkValid) {
    run.status = EpaRecord::Status::kGjkSeparated;
    return run;
  }
  if (gjk_status == eGjkFailed) {
    run.status = EpaRecord::Status::kGjkFailed;
    return run;
  }
  EPA<EpaShape> epa;
  run.status = FromBullet(epa.Evaluate(gjk, -guess));
  run.depth = epa.m_depth;
  // EPA's normal is the outward normal of D = A - B at its closest face, in A's frame
  // (here the common frame): depth(n) = h_A(n) + h_B(-n), B escapes along +n.
  run.normal = Vector3d(epa.m_normal.x(), epa.m_normal.y(), epa.m_normal.z());
  return run;
}

/// B's vertices turned by `angle` about `axis` through their centroid.
std::vector<Vector3d> Jittered(const std::vector<Vector3d>& b, const Vector3d& axis, double angle) {
  Vector3d c = Vector3d::Zero();
  for (const Vector3d& v : b) c += v;
  c /= static_cast<double>(b.size());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  std::vector<Vector3d> out;
  out.reserve(b.size());
  for (const Vector3d& v : b) out.push_back(R * (v - c) + c);
  return out;
}

EpaRecord ValidatedEpa(const ConvexPolytope& a, const ConvexPolytope& b) {
  EpaRecord record;
  const double size = PairSize(a, b);
  const double tolerance = kEpaAccuracy + 1e-9 * size;
  const auto validate = [&](const EpaRun& run) {
    if (run.normal.norm() < 0.5) return kInf;  // no usable normal
    return CoreDepthAlong(a, b, run.normal.normalized());
  };
  const EpaRun first = RunEpa(a.vertices, b.vertices, 0.0);
  record.tries = 1;
  record.status = first.status;
  record.raw_depth = first.depth;
  record.raw_normal = first.normal;
  record.validated = validate(first);
  record.raw_consistent = Reliable(first.status) && std::abs(record.validated - first.depth) <= tolerance;
  if (record.raw_consistent) return record;
  // Retries: a 1e-7 rad jitter of B about two axes, and a margin of 1e-4 of the pair's size.
  // Each normal is validated on the unperturbed shapes.
  const std::array<Vector3d, 2> axes = {Vector3d(0.267, 0.534, 0.802), Vector3d(-0.802, 0.267, 0.534)};
  for (const Vector3d& axis : axes) {
    const std::vector<Vector3d> jb = Jittered(b.vertices, axis, 1e-7);
    record.validated = std::min(record.validated, validate(RunEpa(a.vertices, jb, 0.0)));
    ++record.tries;
  }
  record.validated = std::min(record.validated, validate(RunEpa(a.vertices, b.vertices, 1e-4 * size)));
  ++record.tries;
  return record;
}

// ------------------------------------------------------------------ core distance

/// Closest point to the origin of the simplex conv(w[0..n)), trying every sub-simplex.
Vector3d ClosestOnSimplex(const std::vector<Vector3d>& w) {
  Vector3d best = w.front();
  double best_norm = kInf;
  const int n = static_cast<int>(w.size());
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<Vector3d> s;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) s.push_back(w[i]);
    const int k = static_cast<int>(s.size());
    // Minimise |s0 + sum_i l_i (s_i - s0)|: normal equations.
    Eigen::MatrixXd E(3, k - 1);
    for (int i = 1; i < k; ++i) E.col(i - 1) = s[i] - s[0];
    Eigen::VectorXd l = Eigen::VectorXd::Zero(k - 1);
    if (k > 1) {
      const Eigen::MatrixXd G = E.transpose() * E;
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
      if (ldlt.info() != Eigen::Success || std::abs(G.determinant()) < 1e-300) continue;
      l = ldlt.solve(-E.transpose() * s[0]);
    }
    if ((l.array() < 0.0).any() || l.sum() > 1.0) continue;
    const Vector3d p = s[0] + (k > 1 ? Vector3d(E * l) : Vector3d::Zero());
    if (p.norm() < best_norm) {
      best_norm = p.norm();
      best = p;
    }
  }
  return best;
}

/// Distance bracket of the cores (which must not overlap) and the direction v from B's
/// closest point to A's (unit), from GJK's final simplex.
struct CoreDistance {
  double lower = 0.0, upper = 0.0;
  Vector3d direction = Vector3d::UnitX();
};

CoreDistance DistanceOfCores(const ConvexPolytope& a, const ConvexPolytope& b) {
  EpaShape sa{&a.vertices, 0.0, btTransform::getIdentity()};
  EpaShape sb{&b.vertices, 0.0, btTransform::getIdentity()};
  MinkowskiDiff<EpaShape> shape(sa, sb);
  btGjkEpaSolver3::sResults results;
  Initialize(sa, sb, results, shape);
  GJK<EpaShape> gjk(sa, sb);
  const Vector3d g = a.box.Centre() - b.box.Centre();
  const btVector3 guess = g.norm() > 0.0 ? btVector3(g.x(), g.y(), g.z()) : btVector3(1, 0, 0);
  CoreDistance out;
  if (gjk.Evaluate(shape, guess) != eGjkValid) return out;  // touching or failed: 0
  std::vector<Vector3d> w;
  for (U i = 0; i < gjk.m_simplex->rank; ++i) {
    const btVector3& p = gjk.m_simplex->c[i]->w;
    w.emplace_back(p.x(), p.y(), p.z());
  }
  const Vector3d v = ClosestOnSimplex(w);  // a point of D = A - B
  out.upper = v.norm();
  if (out.upper <= 0.0) return out;
  out.direction = v / out.upper;
  // Every x in D has direction.x >= -h_D(-direction): a certified lower bound.
  out.lower = std::max(0.0, -CoreDepthAlong(a, b, -out.direction));
  out.lower = std::min(out.lower, out.upper);
  return out;
}

}  // namespace

// ------------------------------------------------------------------ ConvexPolytope

double ConvexPolytope::Support(const Vector3d& u) const {
  double best = -kInf;
  for (const Vector3d& v : vertices) best = std::max(best, u.dot(v));
  return best + radius * u.norm();
}

ConvexPolytope ConvexPolytope::Transformed(const Eigen::Matrix3d& R, const Vector3d& p) const {
  ConvexPolytope out;
  out.radius = radius;
  out.vertices.reserve(vertices.size());
  for (const Vector3d& v : vertices) out.vertices.push_back(R * v + p);
  out.face_normals.reserve(face_normals.size());
  for (const Vector3d& n : face_normals) out.face_normals.push_back(R * n);
  out.edge_directions.reserve(edge_directions.size());
  for (const Vector3d& e : edge_directions) out.edge_directions.push_back(R * e);
  FinishBox(out);
  return out;
}

ConvexPolytope MakeConvexPolytope(const std::vector<Vector3d>& points, double radius) {
  NUDGE_DEMAND(!points.empty() && radius >= 0.0, "MakeConvexPolytope: no points or a negative radius");
  ConvexPolytope c;
  c.radius = radius;
  std::vector<Vector3d> distinct;
  for (const Vector3d& p : points)
    if (std::none_of(distinct.begin(), distinct.end(), [&](const Vector3d& q) { return q == p; }))
      distinct.push_back(p);

  btConvexHullComputer hull;
  if (distinct.size() >= 4)
    hull.compute(distinct.front().data(), static_cast<int>(sizeof(Vector3d)),
                 static_cast<int>(distinct.size()), 0.0, 0.0);
  if (distinct.size() < 4 || hull.faces.size() == 0) {
    // Points, segments, triangles: the vertices are the points; edges and the flat normal
    // by hand (a degenerate hull of many collinear points keeps only its two ends).
    c.vertices = distinct;
    if (hull.vertices.size() > 0 && hull.vertices.size() < static_cast<int>(distinct.size())) {
      c.vertices.clear();
      for (int i = 0; i < hull.vertices.size(); ++i) c.vertices.push_back(distinct[hull.original_vertex_index[i]]);
    }
    for (std::size_t i = 0; i < c.vertices.size(); ++i)
      for (std::size_t j = i + 1; j < c.vertices.size(); ++j) {
        const Vector3d e = c.vertices[j] - c.vertices[i];
        if (e.norm() > 0.0) AddDistinct(c.edge_directions, e.normalized(), true);
      }
    if (c.vertices.size() >= 3) {
      const Vector3d n = (c.vertices[1] - c.vertices[0]).cross(c.vertices[2] - c.vertices[0]);
      if (n.norm() > 0.0) {
        c.face_normals.push_back(n.normalized());
        c.face_normals.push_back(-n.normalized());
      }
    }
    FinishBox(c);
    return c;
  }
  // Hull vertices in input order (support ties then break as btConvexHullShape's do, which
  // keeps its points in input order: our EPA run reproduces btGjkEpaSolver2's numbers).
  std::vector<int> order(static_cast<std::size_t>(hull.vertices.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return hull.original_vertex_index[x] < hull.original_vertex_index[y];
  });
  std::vector<int> position(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    position[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
    c.vertices.push_back(distinct[static_cast<std::size_t>(hull.original_vertex_index[order[k]])]);
  }
  const auto vertex = [&](int hull_index) -> const Vector3d& {
    return c.vertices[static_cast<std::size_t>(position[static_cast<std::size_t>(hull_index)])];
  };
  Vector3d centroid = Vector3d::Zero();
  for (const Vector3d& v : c.vertices) centroid += v;
  centroid /= static_cast<double>(c.vertices.size());
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    std::vector<Vector3d> loop;
    do {
      loop.push_back(vertex(e->getTargetVertex()));
      e = e->getNextEdgeOfFace();
    } while (e != first && loop.size() <= c.vertices.size());
    Vector3d n = NewellNormal(loop);
    if (n.norm() <= 0.0) continue;
    n.normalize();
    Vector3d mean = Vector3d::Zero();
    for (const Vector3d& p : loop) mean += p;
    mean /= static_cast<double>(loop.size());
    if (n.dot(mean - centroid) < 0.0) n = -n;  // outward (flat hulls keep both sides)
    AddDistinct(c.face_normals, n, false);
  }
  for (int i = 0; i < hull.edges.size(); ++i) {
    const Vector3d d = vertex(hull.edges[i].getTargetVertex()) - vertex(hull.edges[i].getSourceVertex());
    if (d.norm() > 0.0) AddDistinct(c.edge_directions, d.normalized(), true);
  }
  FinishBox(c);
  return c;
}

ConvexPolytope MakeConvexPolytopeFromFaces(const std::vector<Vector3d>& vertices,
                                           const std::vector<std::vector<int>>& faces) {
  ConvexPolytope c;
  c.vertices = vertices;
  for (const std::vector<int>& face : faces) {
    std::vector<Vector3d> loop;
    for (int i : face) loop.push_back(vertices[static_cast<std::size_t>(i)]);
    const Vector3d n = NewellNormal(loop);
    if (n.norm() > 0.0) AddDistinct(c.face_normals, n.normalized(), false);
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3d d = loop[(i + 1) % loop.size()] - loop[i];
      if (d.norm() > 0.0) AddDistinct(c.edge_directions, d.normalized(), true);
    }
  }
  FinishBox(c);
  return c;
}

// ------------------------------------------------------------------ queries

std::string ToString(EpaRecord::Status status) {
  switch (status) {
    case EpaRecord::Status::kNotRun: return "not_run";
    case EpaRecord::Status::kGjkSeparated: return "gjk_separated";
    case EpaRecord::Status::kGjkFailed: return "gjk_failed";
    case EpaRecord::Status::kAccuracyReached: return "accuracy_reached";
    case EpaRecord::Status::kIterationLimit: return "iteration_limit";
    case EpaRecord::Status::kTouching: return "touching";
    case EpaRecord::Status::kDegenerated: return "degenerated";
    case EpaRecord::Status::kNonConvex: return "non_convex";
    case EpaRecord::Status::kInvalidHull: return "invalid_hull";
    case EpaRecord::Status::kOutOfFaces: return "out_of_faces";
    case EpaRecord::Status::kOutOfVertices: return "out_of_vertices";
    case EpaRecord::Status::kFallBack: return "fall_back";
    case EpaRecord::Status::kFailed: return "failed";
  }
  return "failed";
}

bool Reliable(EpaRecord::Status status) { return status == EpaRecord::Status::kAccuracyReached; }

std::vector<Vector3d> SeparatingAxes(const ConvexPolytope& a, const ConvexPolytope& b) {
  std::vector<Vector3d> axes;
  axes.reserve(a.face_normals.size() + b.face_normals.size() +
               a.edge_directions.size() * b.edge_directions.size());
  axes.insert(axes.end(), a.face_normals.begin(), a.face_normals.end());
  axes.insert(axes.end(), b.face_normals.begin(), b.face_normals.end());
  for (const Vector3d& ea : a.edge_directions)
    for (const Vector3d& eb : b.edge_directions) {
      const Vector3d c = ea.cross(eb);
      const double l = c.norm();
      if (l > 1e-12) axes.push_back(c / l);
    }
  return axes;
}

PairDepth PenetrationDepth(const ConvexPolytope& a, const ConvexPolytope& b,
                           const DepthOptions& options) {
  PairDepth out;
  const double r = a.radius + b.radius;
  const double work = static_cast<double>(a.face_normals.size() + b.face_normals.size() +
                                          a.edge_directions.size() * b.edge_directions.size()) *
                      static_cast<double>(a.vertices.size() + b.vertices.size());
  // Quick rejection on the boxes (they include the radii).
  if ((a.box.max.array() <= b.box.min.array()).any() || (b.box.max.array() <= a.box.min.array()).any())
    return out;

  if (work > options.max_sat_work) {
    // Too large for the SAT: EPA's validated upper bound only.
    out.epa = ValidatedEpa(a, b);
    if (out.epa.status == EpaRecord::Status::kGjkSeparated) return out;
    out.penetrating = true;
    out.certified = false;
    out.lower = 0.0;
    out.upper = out.epa.validated + r;
    out.direction = out.epa.raw_normal.normalized();
    return out;
  }

  // The SAT over the cores.
  double core_depth = kInf;
  Vector3d best = Vector3d::Zero();
  for (const Vector3d& n : SeparatingAxes(a, b)) {
    double alo, ahi, blo, bhi;
    Project(a.vertices, n, alo, ahi);
    Project(b.vertices, n, blo, bhi);
    const double plus = ahi - blo;   // B escapes along +n
    const double minus = bhi - alo;  // B escapes along -n
    if (plus < core_depth) {
      core_depth = plus;
      best = n;
    }
    if (minus < core_depth) {
      core_depth = minus;
      best = -n;
    }
    if (core_depth <= 0.0) break;
  }
  const bool cores_overlap = core_depth > 0.0 && core_depth < kInf;
  if (cores_overlap) {
    out.penetrating = true;
    out.lower = out.upper = core_depth + r;
    out.direction = best;
    if (options.run_epa) {
      out.epa = ValidatedEpa(a, b);
      const double tolerance = kEpaAccuracy + 1e-9 * PairSize(a, b);
      out.epa.agrees = std::abs(out.epa.validated - core_depth) <= tolerance;
    }
    return out;
  }
  if (r <= 0.0) return out;  // polytopes touching or apart
  const CoreDistance d = DistanceOfCores(a, b);
  if (d.upper >= r) return out;
  out.penetrating = true;
  out.lower = std::max(0.0, r - d.upper);
  out.upper = r - d.lower;
  out.certified = out.upper - out.lower <= 1e-12 * PairSize(a, b);
  out.direction = -d.direction;  // B escapes away from A
  return out;
}

PairSlabs ComputeSlabs(const ConvexPolytope& a, const ConvexPolytope& b) {
  PairSlabs slabs;
  slabs.axes = SeparatingAxes(a, b);
  const std::size_t n = slabs.axes.size();
  slabs.a_lo.resize(n);
  slabs.a_hi.resize(n);
  slabs.b_lo.resize(n);
  slabs.b_hi.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Project(a.vertices, slabs.axes[i], slabs.a_lo[i], slabs.a_hi[i]);
    Project(b.vertices, slabs.axes[i], slabs.b_lo[i], slabs.b_hi[i]);
  }
  return slabs;
}

OverlapInterval OverlapAlong(const PairSlabs& slabs, const Vector3d& u) {
  OverlapInterval out;
  if (slabs.axes.empty()) return out;
  double lo = -kInf, hi = kInf;
  const double scale = u.norm();
  for (std::size_t i = 0; i < slabs.axes.size(); ++i) {
    const double alo = slabs.a_lo[i], ahi = slabs.a_hi[i], blo = slabs.b_lo[i], bhi = slabs.b_hi[i];
    const double k = slabs.axes[i].dot(u);
    // Interiors overlap along the axis: blo + s k < ahi and bhi + s k > alo.
    if (std::abs(k) <= 1e-15 * scale) {
      if (!(blo < ahi && bhi > alo)) return out;
      continue;
    }
    const double s1 = (ahi - blo) / k, s2 = (alo - bhi) / k;
    if (k > 0.0) {
      hi = std::min(hi, s1);
      lo = std::max(lo, s2);
    } else {
      hi = std::min(hi, s2);
      lo = std::max(lo, s1);
    }
    if (lo >= hi) return out;
  }
  out.empty = false;
  out.lo = lo;
  out.hi = hi;
  return out;
}

OverlapInterval OverlapAlong(const ConvexPolytope& a, const ConvexPolytope& b, const Vector3d& u) {
  return OverlapAlong(ComputeSlabs(a, b), u);
}

}  // namespace nudge::collision
