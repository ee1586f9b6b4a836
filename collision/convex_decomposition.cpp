#include "collision/convex_decomposition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>
#include <utility>

#include <Eigen/Geometry>

#include "core/geometry/mesh_closure.h"
#include "core/geometry/vertex_weld.h"

namespace nudge::collision {
namespace {

using Eigen::Vector3d;

struct Plane {
  Vector3d n;  ///< unit, outward of the solid for a mesh face
  double c = 0.0;
  double Distance(const Vector3d& p) const { return n.dot(p) - c; }
};

struct Polygon {
  std::vector<Vector3d> points;
  Plane plane;
};

struct Face {
  std::vector<Vector3d> points;  ///< counter-clockwise seen from outside the cell
  Plane plane;
};

using Cell = std::vector<Face>;

int Side(double d, double eps) { return d > eps ? 1 : (d < -eps ? -1 : 0); }

/// Splits a polygon by a plane into its front (d >= 0) and back (d <= 0) parts.
void Split(const std::vector<Vector3d>& points, const Plane& plane, double eps,
           std::vector<Vector3d>* front, std::vector<Vector3d>* back,
           std::vector<Vector3d>* on_plane) {
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d& p = points[i];
    const Vector3d& q = points[(i + 1) % n];
    const double dp = plane.Distance(p), dq = plane.Distance(q);
    const int sp = Side(dp, eps), sq = Side(dq, eps);
    if (sp >= 0 && front) front->push_back(p);
    if (sp <= 0 && back) back->push_back(p);
    if (sp == 0 && on_plane) on_plane->push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
      const Vector3d x = p + (q - p) * (dp / (dp - dq));
      if (front) front->push_back(x);
      if (back) back->push_back(x);
      if (on_plane) on_plane->push_back(x);
    }
  }
}

double CellVolume(const Cell& cell) {
  double v = 0.0;
  for (const Face& f : cell)
    for (std::size_t i = 1; i + 1 < f.points.size(); ++i)
      v += f.points[0].dot(f.points[i].cross(f.points[i + 1]));
  return v / 6.0;
}

/// The part of a convex cell on the back side of `plane` (d <= 0), with its cap.
Cell Clip(const Cell& cell, const Plane& plane, double eps) {
  Cell out;
  std::vector<Vector3d> cut;
  for (const Face& f : cell) {
    Face g;
    g.plane = f.plane;
    Split(f.points, plane, eps, nullptr, &g.points, &cut);
    if (g.points.size() >= 3) out.push_back(std::move(g));
  }
  // The cap: the cut points (a convex polygon in the plane), ordered about their centroid.
  std::vector<Vector3d> unique;
  for (const Vector3d& p : cut)
    if (std::none_of(unique.begin(), unique.end(), [&](const Vector3d& q) { return (p - q).norm() <= 4 * eps; }))
      unique.push_back(p);
  if (unique.size() >= 3) {
    Vector3d centre = Vector3d::Zero();
    for (const Vector3d& p : unique) centre += p;
    centre /= static_cast<double>(unique.size());
    const Vector3d e1 = plane.n.unitOrthogonal();
    const Vector3d e2 = plane.n.cross(e1);
    std::sort(unique.begin(), unique.end(), [&](const Vector3d& a, const Vector3d& b) {
      return std::atan2((a - centre).dot(e2), (a - centre).dot(e1)) <
             std::atan2((b - centre).dot(e2), (b - centre).dot(e1));
    });
    out.push_back(Face{unique, plane});  // counter-clockwise about +n: outward of the back cell
  }
  if (out.size() < 4) out.clear();
  return out;
}

Plane Flipped(const Plane& p) { return Plane{-p.n, -p.c}; }

/// Nodes of at least this many polygons poll the stop once per candidate plane too: the
/// top nodes of a mesh of a million triangles take most of a second each.
constexpr std::size_t kPollAbove = 4096;

class Bsp {
 public:
  Bsp(double eps, double min_volume, int candidates, const StopSignal& stop, ConvexDecomposition& out)
      : eps_(eps), min_volume_(min_volume), candidates_(candidates), stop_(stop), out_(out) {}

  void Build(std::vector<Polygon> polygons, const Cell& cell) {
    if (cell.empty()) return;
    stop_.ThrowIfStopped();  // a node scans its polygons: the clock costs nothing beside
    const Plane splitter = polygons[ChooseSplitter(polygons)].plane;
    if (!AnyInFront(polygons, splitter)) {
      Peel(std::move(polygons), cell, splitter);
      return;
    }
    std::vector<Polygon> front, back;
    for (Polygon& poly : polygons) {
      int nf = 0, nb = 0;
      for (const Vector3d& p : poly.points) {
        const int s = Side(splitter.Distance(p), eps_);
        nf += s > 0;
        nb += s < 0;
      }
      if (nf == 0 && nb == 0) continue;  // on the splitter: consumed here
      if (nb == 0) {
        front.push_back(std::move(poly));
      } else if (nf == 0) {
        back.push_back(std::move(poly));
      } else {
        Polygon f{{}, poly.plane}, b{{}, poly.plane};
        Split(poly.points, splitter, eps_, &f.points, &b.points, nullptr);
        if (f.points.size() >= 3) front.push_back(std::move(f));
        if (b.points.size() >= 3) back.push_back(std::move(b));
      }
    }
    polygons.clear();
    polygons.shrink_to_fit();
    // Front with no faces left: outside. Back with no faces left: inside.
    if (!front.empty()) Build(std::move(front), Clip(cell, Flipped(splitter), eps_));
    const Cell back_cell = Clip(cell, splitter, eps_);
    if (!back.empty()) {
      Build(std::move(back), back_cell);
    } else {
      Emit(back_cell);
    }
  }

 private:
  bool AnyInFront(const std::vector<Polygon>& polygons, const Plane& plane) const {
    for (const Polygon& poly : polygons)
      for (const Vector3d& p : poly.points)
        if (Side(plane.Distance(p), eps_) > 0) return true;
    return false;
  }

  bool OnPlane(const Polygon& poly, const Plane& plane) const {
    return std::all_of(poly.points.begin(), poly.points.end(),
                       [&](const Vector3d& p) { return Side(plane.Distance(p), eps_) == 0; });
  }

  /// A split by `first`, which has every polygon behind or on it: the cell in front holds no
  /// face, so it is outside. Taken one such plane per level, the convex stretches of a part
  /// (the outer side of a torus) became chains thousands of levels deep, each level copying
  /// the node's polygons: 3.4 s and 847 MB for a 51 200-triangle torus. So up to kPeelSamples
  /// other planes of the node's polygons that also have every polygon behind them are taken
  /// in the same step. Clipping the cell by them one after another is what those single
  /// splits would do (each still has every remaining polygon behind it), so the pieces still
  /// tile the solid: 1.7 s and 108 MB for that torus, the same volume.
  void Peel(std::vector<Polygon> polygons, const Cell& cell, const Plane& first) {
    constexpr std::size_t kPeelSamples = 64;
    std::vector<Plane> planes = {first};
    const std::size_t n = polygons.size();
    const std::size_t k = std::min(n, kPeelSamples);
    for (std::size_t c = 0; c < k; ++c) {
      if (n >= kPollAbove) stop_.ThrowIfStopped();  // each sample scans every polygon
      const Plane& plane = polygons[c * n / k].plane;
      const bool known = std::any_of(planes.begin(), planes.end(), [&](const Plane& q) {
        return (q.n - plane.n).norm() <= 1e-12 && std::abs(q.c - plane.c) <= eps_;
      });
      if (!known && !AnyInFront(polygons, plane)) planes.push_back(plane);
    }
    std::vector<Polygon> back;
    back.reserve(n);
    for (Polygon& poly : polygons)
      if (std::none_of(planes.begin(), planes.end(), [&](const Plane& q) { return OnPlane(poly, q); }))
        back.push_back(std::move(poly));
    polygons.clear();
    polygons.shrink_to_fit();
    Cell clipped = cell;
    for (const Plane& q : planes) {
      clipped = Clip(clipped, q, eps_);
      if (clipped.empty()) return;
    }
    if (back.empty()) {
      Emit(clipped);
    } else {
      Build(std::move(back), clipped);
    }
  }

  std::size_t ChooseSplitter(const std::vector<Polygon>& polygons) const {
    const std::size_t n = polygons.size();
    const std::size_t k = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, candidates_)));
    std::size_t best = 0;
    long best_score = -1;
    for (std::size_t c = 0; c < k; ++c) {
      if (n >= kPollAbove) stop_.ThrowIfStopped();  // each candidate scans every polygon
      const std::size_t index = c * n / k;
      const Plane& plane = polygons[index].plane;
      long spans = 0, fronts = 0, backs = 0;
      for (const Polygon& poly : polygons) {
        int nf = 0, nb = 0;
        for (const Vector3d& p : poly.points) {
          const int s = Side(plane.Distance(p), eps_);
          nf += s > 0;
          nb += s < 0;
        }
        if (nf && nb) ++spans;
        else if (nf) ++fronts;
        else if (nb) ++backs;
      }
      const long score = 8 * spans + std::labs(fronts - backs);
      if (best_score < 0 || score < best_score) {
        best_score = score;
        best = index;
      }
      if (spans == 0 && fronts == 0) break;  // a supporting plane: nothing better
    }
    return best;
  }

  void Emit(const Cell& cell) {
    if (cell.empty()) return;
    const double volume = CellVolume(cell);
    if (volume <= min_volume_) return;  // a sliver of rounding width
    std::vector<Vector3d> vertices;
    std::vector<std::vector<int>> faces;
    for (const Face& f : cell) {
      std::vector<int> loop;
      for (const Vector3d& p : f.points) {
        int index = -1;
        for (std::size_t i = 0; i < vertices.size(); ++i)
          if ((vertices[i] - p).norm() <= 4 * eps_) {
            index = static_cast<int>(i);
            break;
          }
        if (index < 0) {
          index = static_cast<int>(vertices.size());
          vertices.push_back(p);
        }
        if (loop.empty() || loop.back() != index) loop.push_back(index);
      }
      if (loop.size() >= 2 && loop.front() == loop.back()) loop.pop_back();
      if (loop.size() >= 3) faces.push_back(std::move(loop));
    }
    out_.pieces.push_back(MakeConvexPolytopeFromFaces(vertices, faces));
    out_.volumes.push_back(volume);
  }

  double eps_;
  double min_volume_;
  int candidates_;
  StopSignal stop_;
  ConvexDecomposition& out_;
};

using Triangle = std::array<std::uint32_t, 3>;

}  // namespace

bool PieceContains(const ConvexPolytope& piece, const Vector3d& p, double tolerance) {
  for (const Vector3d& n : piece.face_normals)
    if (n.dot(p) > piece.Support(n) + tolerance) return false;
  return true;
}

ConvexDecomposition DecomposeConvex(const TriangleMesh& mesh, const DecompositionOptions& options) {
  ConvexDecomposition out;
  // Weld by exact position (a hash: core/geometry/vertex_weld.h).
  options.stop.ThrowIfStopped();
  std::vector<Vector3d> vertices;
  std::vector<std::uint32_t> remap;
  WeldByPosition(mesh.vertices, remap, &vertices);
  // Components are the shells (core/geometry/mesh_closure.h), so that solids touching along a face
  // (each holding one copy of it) are decomposed apart; each keeps one copy of a triangle
  // repeated within it (a solid written with both windings of every face).
  const MeshClosure closure = AnalyseClosure(mesh, options.stop);
  std::map<std::uint32_t, std::vector<Triangle>> components;
  std::set<std::pair<std::uint32_t, Triangle>> seen;
  for (std::size_t i = 0; i < closure.shell_of.size(); ++i) {
    const std::uint32_t shell = closure.shell_of[i];
    if (shell == kNoShell) continue;  // degenerate
    const auto& t = i < mesh.triangles.size() ? mesh.triangles[i] : mesh.reversed_copies[i - mesh.triangles.size()];
    const Triangle w = {remap[t[0]], remap[t[1]], remap[t[2]]};
    Triangle key = w;
    std::sort(key.begin(), key.end());
    if (!seen.emplace(shell, key).second) continue;
    components[shell].push_back(w);
  }
  if (components.empty()) return out;
  out.components = components.size();

  for (auto& [root, tris] : components) {
    (void)root;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    double volume6 = 0.0;
    Aabb box;
    for (const Triangle& t : tris) {
      for (int k = 0; k < 3; ++k) {
        ++directed[{t[k], t[(k + 1) % 3]}];
        box.Extend(vertices[t[k]]);
      }
      volume6 += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
    }
    bool oriented_closed = true;
    for (const auto& [edge, count] : directed) {
      const auto reverse = directed.find({edge.second, edge.first});
      if (reverse == directed.end() || reverse->second != count) {
        oriented_closed = false;
        break;
      }
    }
    const double size = std::max(box.Size().norm(), 1e-300);
    if (!oriented_closed || std::abs(volume6) <= 1e-12 * size * size * size) {
      ++out.open_components;
      for (const Triangle& t : tris) {
        out.pieces.push_back(MakeConvexPolytope({vertices[t[0]], vertices[t[1]], vertices[t[2]]}));
        out.volumes.push_back(0.0);
      }
      continue;
    }
    if (volume6 < 0.0) {
      ++out.flipped_components;
      for (Triangle& t : tris) std::swap(t[1], t[2]);
      volume6 = -volume6;
    }
    out.solid_volume += volume6 / 6.0;

    std::vector<Polygon> polygons;
    polygons.reserve(tris.size());
    for (const Triangle& t : tris) {
      const Vector3d& a = vertices[t[0]];
      const Vector3d n = (vertices[t[1]] - a).cross(vertices[t[2]] - a).normalized();
      polygons.push_back(Polygon{{a, vertices[t[1]], vertices[t[2]]}, Plane{n, n.dot(a)}});
    }
    // The starting cell: the component's box grown by 1 % of its size on every side.
    const Vector3d lo = box.min.array() - 0.01 * size, hi = box.max.array() + 0.01 * size;
    Cell cell;
    const auto corner = [&](int i) {
      return Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    };
    // Faces counter-clockwise seen from outside.
    const std::array<std::array<int, 4>, 6> box_faces = {{{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
    const std::array<Vector3d, 6> normals = {-Vector3d::UnitX(), Vector3d::UnitX(), -Vector3d::UnitY(),
                                             Vector3d::UnitY(), -Vector3d::UnitZ(), Vector3d::UnitZ()};
    for (int f = 0; f < 6; ++f) {
      Face face;
      for (int i : box_faces[f]) face.points.push_back(corner(i));
      face.plane = Plane{normals[f], normals[f].dot(face.points[0])};
      cell.push_back(face);
    }
    const double eps = options.relative_epsilon * size;
    Bsp bsp(eps, 1e-12 * size * size * size, options.splitter_candidates, options.stop, out);
    bsp.Build(std::move(polygons), cell);
  }
  return out;
}

}  // namespace nudge::collision
