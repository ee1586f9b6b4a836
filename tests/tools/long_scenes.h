#pragma once
// Scenes written at test time on which one step of a command takes far longer than the
// tests' limits, for the tests that the time limit and SIGINT/SIGTERM end every long loop
// (tests/tools/limits_test.cpp, signal_test.cpp):
// - SlabScene: a passive 40 x 40 x 1 slab across the whole bounds (40 x 40 x 60) between
//   the start and the goal of a unit cube robot (z = -25 to z = 25): no path exists, and
//   with `--resolution 1e-5 --range 100` one motion check makes millions of poses
//   (seconds each, below the 1e8 poses a motion may have), so only a stop polled inside
//   CheckMotion ends it in time;
// - ManyPartsScene: hundreds or thousands of small passive parts (a mesh file each, the
//   same box: a file named by several parts is read once, core/scene/scene_file.cpp;
//   each is parsed in its own child process: 1.3 ms a part on a machine with cheap forks,
//   10 ms to 80 ms on others), so reading the scene alone takes seconds to tens of seconds.
// Header-only: every tests/tools/*_test.cpp links into one executable.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace nudge::test {

/// An ASCII STL of the box [-hx, hx] x [-hy, hy] x [-hz, hz] (12 outward triangles).
inline void WriteBoxStl(const std::filesystem::path& file, double hx, double hy, double hz) {
  std::ofstream out(file);
  out << "solid box\n";
  const auto corner = [&](int i) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%.9g %.9g %.9g", (i & 1) ? hx : -hx, (i & 2) ? hy : -hy,
                  (i & 4) ? hz : -hz);
    return std::string(buffer);
  };
  // Each face as two triangles, corners counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces)
    for (const auto& t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int k : t) out << "   vertex " << corner(k) << "\n";
      out << "  endloop\n endfacet\n";
    }
  out << "endsolid box\n";
}

/// dir/slab.yaml (see the header comment).
inline std::filesystem::path SlabScene(const std::filesystem::path& dir) {
  WriteBoxStl(dir / "cube.stl", 0.5, 0.5, 0.5);
  WriteBoxStl(dir / "slab.stl", 20.0, 20.0, 0.5);
  const std::filesystem::path scene = dir / "slab.yaml";
  std::ofstream(scene) << "format: 1\nname: slab\nunits: mm\n"
                          "robot:\n  name: cube\n  mesh: cube.stl\n"
                          "  start:\n    position: [0, 0, -25]\n  goal:\n    position: [0, 0, 25]\n"
                          "parts:\n  - name: slab\n    mesh: slab.stl\n"
                          "bounds:\n  min: [-20, -20, -30]\n  max: [20, 20, 30]\n";
  return scene;
}

/// dir/many.yaml with `parts` small boxes on a grid beside the robot's straight path.
inline std::filesystem::path ManyPartsScene(const std::filesystem::path& dir, int parts) {
  WriteBoxStl(dir / "cube.stl", 0.5, 0.5, 0.5);
  for (int i = 0; i < parts; ++i) WriteBoxStl(dir / ("small" + std::to_string(i) + ".stl"), 0.2, 0.2, 0.2);
  const std::filesystem::path scene = dir / "many.yaml";
  std::ofstream out(scene);
  out << "format: 1\nname: many\nunits: mm\n"
         "robot:\n  name: cube\n  mesh: cube.stl\n"
         "  start:\n    position: [0, 0, -5]\n  goal:\n    position: [0, 0, 5]\n"
         "parts:\n";
  for (int i = 0; i < parts; ++i)
    out << "  - name: p" << i << "\n    mesh: small" << i << ".stl\n    pose:\n      position: [" << 10 + (i % 60) << ", "
        << (i / 60) % 60 << ", " << i / 3600 << "]\n";
  out << "bounds:\n  min: [-5, -5, -10]\n  max: [80, 70, 10]\n";
  return scene;
}

}  // namespace nudge::test
