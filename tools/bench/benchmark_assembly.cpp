#include "tools/bench/benchmark_assembly.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tools/bench/primitive_meshes.h"

namespace nudge::bench {
namespace {

using Eigen::Vector3d;

constexpr int kCellsX = 16, kCellsY = 10;
constexpr double kCell = 25.0;                       // mm
constexpr double kWallHeight = 90.0, kWall = 8.0;    // mm
constexpr int kGapX = 8, kGapY = 5;                  // the dipstick's cell
const PrimitiveShape kBolt{Solid::kCylinder, Vector3d(2.5, 16.0, 0.0), {48, 40}};

PrimitiveShape Shape(Solid solid, const Vector3d& size, int a, int b) {
  PrimitiveShape s;
  s.solid = solid;
  s.size = size;
  s.resolution[0] = std::max(a, 1);
  s.resolution[1] = std::max(b, 1);
  return s;
}

Pose At(const Vector3d& p) {
  Pose pose;
  pose.position = p;
  return pose;
}

/// Grid part `index` in cell (i, j) with about `triangles` triangles.
AssemblyPart GridPart(int i, int j, int index, double triangles) {
  const double cx = kCell * (i + 0.5), cy = kCell * (j + 0.5);
  const double vary = 0.1 * (index % 10);  // sizes differ: every grid part has a mesh of its own
  AssemblyPart p;
  p.mesh = "cell_" + std::to_string(i) + "_" + std::to_string(j);
  switch ((3 * i + j) % 4) {
    case 0: {
      const int s = static_cast<int>(std::lround(std::sqrt(triangles)));
      const double h = 40.0 + 5.0 * (index % 5);
      p.name = "shaft_" + std::to_string(index);
      p.shape = Shape(Solid::kCylinder, Vector3d(8.0 + vary, h, 0), std::max(s, 3),
                      static_cast<int>(std::lround(triangles / (2.0 * s))) - 1);
      p.pose = At(Vector3d(cx, cy, 0.0));
      break;
    }
    case 1: {
      const int r = static_cast<int>(std::lround(std::sqrt(triangles / 4.0)));
      const double radius = 9.0 + vary;
      p.name = "bearing_" + std::to_string(index);
      p.shape = Shape(Solid::kSphere, Vector3d(radius, 0, 0), std::max(r, 2), std::max(2 * r, 3));
      p.pose = At(Vector3d(cx, cy, radius));
      break;
    }
    case 2: {
      const int v = static_cast<int>(std::lround(std::sqrt(triangles / 4.0)));
      p.name = "gear_ring_" + std::to_string(index);
      p.shape = Shape(Solid::kTorus, Vector3d(7.5 + 0.05 * (index % 10), 3.5, 0), std::max(2 * v, 3), std::max(v, 3));
      p.pose = At(Vector3d(cx, cy, 3.5 + 10.0 * (index % 3)));
      break;
    }
    default: {
      const int n = static_cast<int>(std::lround(std::sqrt(triangles / 12.0)));
      const Vector3d size(16.0 + vary, 16.0, 30.0 + 5.0 * (index % 4));
      p.name = "block_" + std::to_string(index);
      p.shape = Shape(Solid::kBox, size, n, n);
      p.pose = At(Vector3d(cx - size.x() / 2, cy - size.y() / 2, 0.0));
      break;
    }
  }
  return p;
}

std::size_t ShapeTriangles(const PrimitiveShape& s) {
  const auto a = static_cast<std::size_t>(s.resolution[0]), b = static_cast<std::size_t>(s.resolution[1]);
  switch (s.solid) {
    case Solid::kSphere: return 2 * (a - 1) * b;
    case Solid::kCylinder: return 2 * a * (b + 1);
    case Solid::kTorus: return 2 * a * b;
    case Solid::kBox: return 12 * a * a;
  }
  return 0;
}

std::string Vec(const Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

}  // namespace

AssemblyLayout GearboxLayout(std::size_t target_triangles, std::size_t parts) {
  const std::size_t grid = kCellsX * kCellsY - 1, housing = 5, clip = 1;
  if (parts < grid + housing + clip + 14) throw std::invalid_argument("GearboxLayout: at least 180 parts");
  const std::size_t bolts = parts - grid - housing - clip;
  AssemblyLayout layout;
  const Vector3d inner(kCell * kCellsX, kCell * kCellsY, kWallHeight);
  const Vector3d gap(kCell * (kGapX + 0.5), kCell * (kGapY + 0.5), 0.0);

  layout.robot.name = "dipstick";
  layout.robot.mesh = "dipstick";
  layout.robot.shape = Shape(Solid::kCylinder, Vector3d(4.0, 70.0, 0), 64, 16);
  layout.robot.pose = At(gap + Vector3d(0, 0, 2.0));
  layout.robot_goal = At(gap + Vector3d(0, 0, kWallHeight + 50.0));

  const auto box = [](const std::string& name, const Vector3d& from, const Vector3d& size) {
    AssemblyPart p;
    p.name = p.mesh = name;
    p.shape = Shape(Solid::kBox, size, 8, 8);
    p.pose = At(from);
    return p;
  };
  layout.parts.push_back(box("floor", Vector3d(-kWall, -kWall, -kWall), Vector3d(inner.x() + 2 * kWall, inner.y() + 2 * kWall, kWall)));
  layout.parts.push_back(box("wall_front", Vector3d(-kWall, -kWall, 0), Vector3d(inner.x() + 2 * kWall, kWall, kWallHeight)));
  layout.parts.push_back(box("wall_back", Vector3d(-kWall, inner.y(), 0), Vector3d(inner.x() + 2 * kWall, kWall, kWallHeight)));
  layout.parts.push_back(box("wall_left", Vector3d(-kWall, 0, 0), Vector3d(kWall, inner.y(), kWallHeight)));
  layout.parts.push_back(box("wall_right", Vector3d(inner.x(), 0, 0), Vector3d(kWall, inner.y(), kWallHeight)));
  AssemblyPart clip_part = box("clip", gap + Vector3d(-9.0, -9.0, 74.0), Vector3d(18.0, 18.0, 4.0));
  clip_part.play = 14.0;  // 9 + 4 sideways frees the dipstick
  layout.parts.push_back(clip_part);

  std::size_t fixed = ShapeTriangles(layout.robot.shape) + bolts * ShapeTriangles(kBolt);
  for (const AssemblyPart& p : layout.parts) fixed += ShapeTriangles(p.shape);
  const double wanted = std::max(200.0 * grid, static_cast<double>(target_triangles) - static_cast<double>(fixed));
  // The resolutions round to whole numbers: the grid's count is met by scaling the
  // per-part request until it reaches the target (a few rounds).
  std::vector<AssemblyPart> cells;
  for (double per_part = wanted / static_cast<double>(grid), got = 0.0; got < wanted; per_part *= 1.0 + (wanted - got) / wanted + 1e-3) {
    cells.clear();
    got = 0.0;
    int index = 0;
    for (int j = 0; j < kCellsY; ++j)
      for (int i = 0; i < kCellsX; ++i) {
        if (i == kGapX && j == kGapY) continue;
        AssemblyPart p = GridPart(i, j, index++, per_part);
        const bool beside_gap = j == kGapY && (i == kGapX - 1 || i == kGapX + 1);
        const bool far_corner = (i == 0 && j == 0) || (i == kCellsX - 1 && j == kCellsY - 1);
        if (beside_gap || far_corner) p.play = 1.0;
        got += static_cast<double>(ShapeTriangles(p.shape));
        cells.push_back(p);
      }
  }
  layout.parts.insert(layout.parts.end(), cells.begin(), cells.end());
  // Bolts evenly along the rim (the walls' centre line), all one mesh.
  const double perimeter = 2.0 * (inner.x() + inner.y() + 2 * kWall);
  for (std::size_t b = 0; b < bolts; ++b) {
    double s = perimeter * (static_cast<double>(b) + 0.5) / static_cast<double>(bolts);
    const double lx = inner.x() + kWall, ly = inner.y() + kWall, h = -kWall / 2;
    Vector3d p;
    if (s < lx) p = Vector3d(h + s, h, kWallHeight);
    else if ((s -= lx) < ly) p = Vector3d(h + lx, h + s, kWallHeight);
    else if ((s -= ly) < lx) p = Vector3d(h + lx - s, h + ly, kWallHeight);
    else p = Vector3d(h, h + ly - (s - lx), kWallHeight);
    AssemblyPart bolt;
    bolt.name = "bolt_" + std::to_string(b);
    bolt.mesh = "bolt";
    bolt.shape = kBolt;
    bolt.pose = At(p);
    layout.parts.push_back(bolt);
  }
  return layout;
}

TriangleMesh ShapeMesh(const PrimitiveShape& s) {
  switch (s.solid) {
    case Solid::kSphere: return SphereMesh(s.size.x(), s.resolution[0], s.resolution[1]);
    case Solid::kCylinder: return CylinderMesh(s.size.x(), s.size.y(), s.resolution[0], s.resolution[1]);
    case Solid::kTorus: return TorusMesh(s.size.x(), s.size.y(), s.resolution[0], s.resolution[1]);
    case Solid::kBox: return BoxMesh(s.size, s.resolution[0]);
  }
  return {};
}

WrittenAssembly WriteAssemblyMeshes(const AssemblyLayout& layout, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir / "meshes");
  WrittenAssembly out;
  std::map<std::string, std::size_t> written;  // mesh stem -> triangles
  const auto mesh_of = [&](const AssemblyPart& p) {
    auto it = written.find(p.mesh);
    if (it == written.end()) {
      const TriangleMesh mesh = ShapeMesh(p.shape);
      if (!WriteBinaryStl(mesh, dir / "meshes" / (p.mesh + ".stl")))
        throw std::runtime_error("cannot write " + (dir / "meshes" / (p.mesh + ".stl")).string());
      it = written.emplace(p.mesh, mesh.TriangleCount()).first;
      out.unique_triangles += mesh.TriangleCount();
      ++out.files;
    }
    out.triangles += it->second;
    return "meshes/" + p.mesh + ".stl";
  };
  std::ostringstream yaml;
  yaml << "# nudge-bench load: a generated gearbox-like assembly (tools/bench/benchmark_assembly.h)\n"
       << "format: 1\nunits: mm\nrobot:\n  name: " << layout.robot.name << "\n  mesh: " << mesh_of(layout.robot)
       << "\n  start: {position: " << Vec(layout.robot.pose.position) << "}\n  goal: {position: "
       << Vec(layout.robot_goal.position) << "}\nparts:\n";
  for (const AssemblyPart& p : layout.parts) {
    yaml << "  - {name: " << p.name << ", mesh: " << mesh_of(p) << ", pose: {position: " << Vec(p.pose.position)
         << "}";
    if (p.play > 0.0) yaml << ", play: " << p.play;
    yaml << "}\n";
  }
  out.parts = layout.parts.size();
  out.scene = dir / "scene.yaml";
  std::ofstream(out.scene) << yaml.str();
  if (!fs::exists(out.scene)) throw std::runtime_error("cannot write " + out.scene.string());
  return out;
}

}  // namespace nudge::bench
