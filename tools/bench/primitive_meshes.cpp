#include "tools/bench/primitive_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

namespace nudge::bench {
namespace {

using Eigen::Vector3d;
constexpr double kTau = 2.0 * std::numbers::pi;

std::uint32_t Add(TriangleMesh& m, const Vector3d& p) {
  m.vertices.push_back(p);
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

/// Flips every triangle when the enclosed volume is negative (the grids below are wound
/// consistently, so one test orients the whole surface outward).
void FaceOutward(TriangleMesh& m) {
  double volume = 0.0;
  for (const auto& t : m.triangles)
    volume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  if (volume < 0.0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

/// Quads (a, b, c, d) in order around as two triangles.
void Quad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

}  // namespace

TriangleMesh SphereMesh(double radius, int rings, int segments) {
  TriangleMesh m;
  const std::uint32_t top = Add(m, Vector3d(0, 0, radius));
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = kTau * j / segments;
      Add(m, radius * Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  const std::uint32_t bottom = Add(m, Vector3d(0, 0, -radius));
  const auto at = [segments](int ring, int j) {  // ring 1..rings-1
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (j % segments));
  };
  for (int j = 0; j < segments; ++j) {
    m.triangles.push_back({top, at(1, j), at(1, j + 1)});
    m.triangles.push_back({bottom, at(rings - 1, j + 1), at(rings - 1, j)});
    for (int i = 1; i + 1 < rings; ++i) Quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  }
  FaceOutward(m);
  return m;
}

TriangleMesh CylinderMesh(double radius, double height, int segments, int stacks) {
  TriangleMesh m;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j < segments; ++j) {
      const double phi = kTau * j / segments;
      Add(m, Vector3d(radius * std::cos(phi), radius * std::sin(phi), height * i / stacks));
    }
  const std::uint32_t bottom = Add(m, Vector3d(0, 0, 0));
  const std::uint32_t top = Add(m, Vector3d(0, 0, height));
  const auto at = [segments](int i, int j) { return static_cast<std::uint32_t>(i * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) {
    m.triangles.push_back({bottom, at(0, j + 1), at(0, j)});
    m.triangles.push_back({top, at(stacks, j), at(stacks, j + 1)});
    for (int i = 0; i < stacks; ++i) Quad(m, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
  }
  FaceOutward(m);
  return m;
}

TriangleMesh TorusMesh(double major, double minor, int u, int v) {
  TriangleMesh m;
  for (int i = 0; i < u; ++i)
    for (int j = 0; j < v; ++j) {
      const double a = kTau * i / u, b = kTau * j / v;
      const double r = major + minor * std::cos(b);
      Add(m, Vector3d(r * std::cos(a), r * std::sin(a), minor * std::sin(b)));
    }
  const auto at = [u, v](int i, int j) { return static_cast<std::uint32_t>((i % u) * v + (j % v)); };
  for (int i = 0; i < u; ++i)
    for (int j = 0; j < v; ++j) Quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  FaceOutward(m);
  return m;
}

TriangleMesh BoxMesh(const Eigen::Vector3d& size, int n) {
  TriangleMesh m;
  // Face (axis, side): a grid over the other two axes; a point's coordinates come from
  // (i, j, k) on the n-grid of the box, so points shared by two faces are equal.
  const auto coord = [&](int axis, int step) { return size[axis] * step / n; };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Vector3d p;
          p[axis] = side == 0 ? 0.0 : size[axis];
          p[a] = coord(a, i);
          p[b] = coord(b, j);
          Add(m, p);
        }
      const auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(i * (n + 1) + j); };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          // (a, b, axis) is right-handed: a, then b, turns about +axis.
          if (side == 1) Quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
          else Quad(m, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
        }
    }
  return m;
}

bool WriteBinaryStl(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  char header[80] = "nudge-bench: a generated part";
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  std::vector<char> buffer;
  buffer.reserve(mesh.triangles.size() * 50);
  for (const auto& t : mesh.triangles) {
    float data[12] = {};  // normal (left zero), three corners
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) data[3 + 3 * k + c] = static_cast<float>(mesh.vertices[t[k]][c]);
    const char* bytes = reinterpret_cast<const char*>(data);
    buffer.insert(buffer.end(), bytes, bytes + sizeof data);
    buffer.push_back(0);
    buffer.push_back(0);
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  return static_cast<bool>(out);
}

}  // namespace nudge::bench
