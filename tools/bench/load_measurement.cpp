#include "tools/bench/load_measurement.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <numbers>

#include "core/scene/scene_loader.h"

namespace nudge::bench {

std::size_t WriteSphereStl(const std::filesystem::path& file, int rings, int segments, double radius) {
  std::ofstream out(file, std::ios::binary);
  char header[80] = "nudge load measurement: a closed UV sphere";
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(2 * (rings - 1) * segments);
  out.write(reinterpret_cast<const char*>(&count), 4);
  auto point = [&](int i, int j, float* p) {
    const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / segments;
    const double s = (i == 0 || i == rings) ? 0.0 : std::sin(theta);
    p[0] = static_cast<float>(radius * s * std::cos(phi));
    p[1] = static_cast<float>(radius * s * std::sin(phi));
    p[2] = static_cast<float>(i == 0 ? radius : i == rings ? -radius : radius * std::cos(theta));
  };
  std::size_t written = 0;
  auto triangle = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    float data[12] = {};  // normal (left zero), three corners
    point(i0, j0, data + 3);
    point(i1, j1, data + 6);
    point(i2, j2, data + 9);
    out.write(reinterpret_cast<const char*>(data), sizeof data);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
    ++written;
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int jn = (j + 1) % segments;
      if (i > 0) triangle(i, j, i + 1, j, i, jn);               // none at the top pole
      if (i < rings - 1) triangle(i, jn, i + 1, j, i + 1, jn);  // nor at the bottom one
    }
  return written;
}

std::filesystem::path WriteSceneWithPart(const std::filesystem::path& dir, const std::string& stem,
                                         const std::filesystem::path& robot_mesh,
                                         const std::filesystem::path& part_mesh) {
  const std::filesystem::path scene = dir / (stem + ".yaml");
  std::ofstream(scene) << "format: 1\nunits: mm\nrobot:\n  name: probe\n  mesh: " << robot_mesh.string()
                       << "\n  start: {position: [0, 0, -40]}\n  goal: {position: [0, 0, 40]}\n"
                       << "parts:\n  - {name: ball, mesh: " << part_mesh.string() << ", play: 1}\n";
  return scene;
}

LoadMeasurement MeasureSceneLoad(const std::filesystem::path& scene, std::size_t triangles) {
  LoadMeasurement m;
  std::fflush(nullptr);
  const auto began = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    int code = 3;
    try {
      const Scene loaded = LoadScene(scene);
      code = loaded.parts.at(0).mesh.TriangleCount() == triangles ? 0 : 4;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "loading %s failed: %s\n", scene.c_str(), e.what());
    }
    _exit(code);
  }
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return m;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) m.peak_rss_kb = usage.ru_maxrss;
  return m;
}

}  // namespace nudge::bench
