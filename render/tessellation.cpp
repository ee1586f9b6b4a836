#include "render/tessellation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace nudge::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct PositionHash {
  std::size_t operator()(const Eigen::Vector3d& p) const {
    std::size_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      const double v = p[i] == 0.0 ? 0.0 : p[i];  // -0 and +0 alike
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

void Push(std::vector<float>& out, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                         static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())});
}

// Two unit vectors at right angles to `axis` (unit) and to each other.
void Perpendiculars(const Eigen::Vector3d& axis, Eigen::Vector3d* a, Eigen::Vector3d* b) {
  const Eigen::Vector3d helper = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *a = axis.cross(helper).normalized();
  *b = axis.cross(*a);
}

std::uint32_t AddVertex(TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p);
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

// A ring of `segments` vertices of radius r about centre in the plane (a, b).
std::uint32_t AddRing(TriangleMesh& m, const Eigen::Vector3d& centre, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double r, int segments) {
  const std::uint32_t first = static_cast<std::uint32_t>(m.vertices.size());
  for (int k = 0; k < segments; ++k) {
    const double t = 2.0 * kPi * k / segments;
    AddVertex(m, centre + r * (std::cos(t) * a + std::sin(t) * b));
  }
  return first;
}

void Band(TriangleMesh& m, std::uint32_t ring0, std::uint32_t ring1, int segments) {
  for (int k = 0; k < segments; ++k) {
    const std::uint32_t k1 = static_cast<std::uint32_t>((k + 1) % segments);
    m.triangles.push_back({ring0 + k, ring0 + k1, ring1 + k1});
    m.triangles.push_back({ring0 + k, ring1 + k1, ring1 + k});
  }
}

void Fan(TriangleMesh& m, std::uint32_t ring, std::uint32_t apex, int segments, bool reverse) {
  for (int k = 0; k < segments; ++k) {
    const std::uint32_t k1 = static_cast<std::uint32_t>((k + 1) % segments);
    if (reverse)
      m.triangles.push_back({ring + k1, ring + static_cast<std::uint32_t>(k), apex});
    else
      m.triangles.push_back({ring + static_cast<std::uint32_t>(k), ring + k1, apex});
  }
}

void Cylinder(TriangleMesh& m, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r, int segments) {
  const Eigen::Vector3d d = p1 - p0;
  if (d.norm() <= 0.0) return;
  Eigen::Vector3d a, b;
  Perpendiculars(d.normalized(), &a, &b);
  const std::uint32_t r0 = AddRing(m, p0, a, b, r, segments);
  const std::uint32_t r1 = AddRing(m, p1, a, b, r, segments);
  Band(m, r0, r1, segments);
}

void Ball(TriangleMesh& m, const Eigen::Vector3d& c, double r, int segments) {
  // A UV sphere with few rings: caps the joints of a tube.
  const int rings = std::max(3, segments / 2);
  const std::uint32_t north = AddVertex(m, c + r * Eigen::Vector3d::UnitZ());
  std::vector<std::uint32_t> starts;
  for (int i = 1; i < rings; ++i) {
    const double phi = kPi * i / rings;
    starts.push_back(AddRing(m, c + r * std::cos(phi) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                             Eigen::Vector3d::UnitY(), r * std::sin(phi), segments));
  }
  const std::uint32_t south = AddVertex(m, c - r * Eigen::Vector3d::UnitZ());
  Fan(m, starts.front(), north, segments, false);
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) Band(m, starts[i], starts[i + 1], segments);
  Fan(m, starts.back(), south, segments, true);
}

}  // namespace

std::vector<float> ShadedVertices(const TriangleMesh& mesh, Shading shading, double crease_angle_deg) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Eigen::Vector3d> face(n);  // area-weighted (length = 2 * area)
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    face[t] = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
  }
  const auto unit = [](const Eigen::Vector3d& v) {
    const double l = v.norm();
    return l > 0.0 ? Eigen::Vector3d(v / l) : Eigen::Vector3d::Zero();
  };
  std::vector<float> out;
  out.reserve(n * 18);
  if (shading == Shading::kFlat) {
    for (std::size_t t = 0; t < n; ++t) {
      const Eigen::Vector3d nrm = unit(face[t]);
      for (std::uint32_t i : mesh.triangles[t]) Push(out, mesh.vertices[i], nrm);
    }
    return out;
  }
  // Smooth: weld equal positions, list the triangles at each welded vertex.
  std::unordered_map<Eigen::Vector3d, std::uint32_t, PositionHash> ids;
  std::vector<std::uint32_t> weld(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    weld[i] = ids.emplace(mesh.vertices[i], static_cast<std::uint32_t>(ids.size())).first->second;
  std::vector<std::uint32_t> start(ids.size() + 1, 0);
  for (const auto& tri : mesh.triangles)
    for (std::uint32_t i : tri) ++start[weld[i] + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<std::uint32_t> at(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < n; ++t)
    for (std::uint32_t i : mesh.triangles[t]) at[fill[weld[i]]++] = static_cast<std::uint32_t>(t);
  const double cos_crease = std::cos(crease_angle_deg * kPi / 180.0);
  for (std::size_t t = 0; t < n; ++t) {
    const Eigen::Vector3d own = unit(face[t]);
    for (std::uint32_t i : mesh.triangles[t]) {
      const std::uint32_t w = weld[i];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t k = start[w]; k < start[w + 1]; ++k) {
        const Eigen::Vector3d& other = face[at[k]];
        // Triangles wound the other way still count: compare orientation-free.
        const Eigen::Vector3d other_unit = unit(other);
        const double c = own.dot(other_unit);
        if (c >= cos_crease) sum += other;
        else if (-c >= cos_crease) sum -= other;
      }
      Push(out, mesh.vertices[i], sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : own);
    }
  }
  return out;
}

TriangleMesh ArrowMesh(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int segments) {
  TriangleMesh m;
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (length <= 0.0 || radius <= 0.0) return m;
  const Eigen::Vector3d axis = d / length;
  Eigen::Vector3d a, b;
  Perpendiculars(axis, &a, &b);
  const double head = std::min(0.4 * length, 8.0 * radius);
  const Eigen::Vector3d neck = to - head * axis;
  const std::uint32_t tail_ring = AddRing(m, from, a, b, radius, segments);
  const std::uint32_t tail_centre = AddVertex(m, from);
  Fan(m, tail_ring, tail_centre, segments, true);
  const std::uint32_t neck_ring = AddRing(m, neck, a, b, radius, segments);
  Band(m, tail_ring, neck_ring, segments);
  const std::uint32_t head_ring = AddRing(m, neck, a, b, 2.5 * radius, segments);
  Band(m, neck_ring, head_ring, segments);
  const std::uint32_t tip = AddVertex(m, to);
  Fan(m, head_ring, tip, segments, false);
  return m;
}

TriangleMesh TubeMesh(const std::vector<Eigen::Vector3d>& points, double radius, int segments) {
  TriangleMesh m;
  if (points.empty() || radius <= 0.0) return m;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) Cylinder(m, points[i], points[i + 1], radius, segments);
  for (const Eigen::Vector3d& p : points) Ball(m, p, radius, segments);
  return m;
}

}  // namespace nudge::render
