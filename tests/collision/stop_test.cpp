// The collision structures' long loops end at their StopSignal (core/space/stop_condition.h):
// building the trees of one part of half a million triangles (MakeChecker: welding, the
// tree, the oriented boxes; seconds) and the convex decomposition of a torus of 51 200
// triangles (the depth analyser's; about 2 s) throw StopRequested once the deadline
// passes or the interrupt is set, within 5% of the time given plus 0.5 s (times
// NUDGE_TEST_TIME_FACTOR, as the tools' limit tests). A case passes only when the stop
// ended the work (StopRequested), so the work was still running when the stop came; before
// the polling inside one mesh, the checker was built and the decomposition finished.

#include <gtest/gtest.h>

#include <time.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "collision/convex_decomposition.h"
#include "collision/make_checker.h"
#include "core/space/stop_condition.h"
#include "tests/collision/test_scenes.h"
#include "tests/support/test_time.h"

namespace nudge::collision {
namespace {

using testing::BoxMesh;
using testing::MakePart;
using testing::MakeScene;
using Clock = std::chrono::steady_clock;

using test::TestTimeFactor;

/// A closed torus (radii R > r) of 2 * n * m triangles.
TriangleMesh Torus(int n, int m, double R, double r) {
  TriangleMesh t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      t.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      t.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return t;
}

/// A closed UV sphere of radius r with 2 * rings * segments triangles (about).
TriangleMesh Sphere(int rings, int segments, double r) {
  TriangleMesh m;
  m.vertices.push_back({0, 0, r});
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      m.vertices.push_back({r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                            r * std::cos(theta)});
    }
  }
  m.vertices.push_back({0, 0, -r});
  const auto at = [&](int ring, int j) {  // ring 1..rings-1
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (j % segments));
  };
  const auto south = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, at(1, j), at(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  return m;
}

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The half second allowed after a deadline is work until the next poll of the stop,
/// stretched by the machine's load (test::LoadStretch).
double AfterDeadlineAllowance(double wall_s, double cpu_s) {
  return 0.5 * TestTimeFactor() * test::LoadStretch(cpu_s, wall_s);
}

TEST(CollisionStop, TreeBuildingEndsAtTheDeadline) {
  const Scene scene = MakeScene(BoxMesh({0.5, 0.5, 0.5}), {MakePart("big", Sphere(500, 500, 10.0), testing::At(0, 0, 0))});
  for (const Backend backend : {Backend::kBullet, Backend::kFcl}) {
    CheckerOptions options;
    options.stop = StopSignal::After(0.2);
    const auto began = Clock::now();
    const double cpu_began = ProcessCpuSeconds();
    try {
      (void)MakeChecker(scene, backend, options);
      ADD_FAILURE() << ToString(backend) << ": the checker was built; no stop";
    } catch (const StopRequested& e) {
      EXPECT_EQ(e.Status(), PlanStatus::kTimeout);
    }
    const double took = Seconds(began);
    const double cpu = ProcessCpuSeconds() - cpu_began;
    std::printf("%s: tree building stopped after %.3f s, %.3f s of CPU (deadline 0.2 s)\n",
                ToString(backend).c_str(), took, cpu);
    EXPECT_LE(took, 0.2 * 1.05 + AfterDeadlineAllowance(took, cpu)) << ToString(backend);
  }
}

TEST(CollisionStop, TreeBuildingEndsOnTheInterrupt) {
  const Scene scene = MakeScene(BoxMesh({0.5, 0.5, 0.5}), {MakePart("big", Sphere(500, 500, 10.0), testing::At(0, 0, 0))});
  std::atomic<bool> interrupt{false};
  CheckerOptions options;
  options.stop = StopSignal(&interrupt, std::nullopt);
  std::thread signaller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    interrupt.store(true);
  });
  const auto began = Clock::now();
  bool stopped = false;
  try {
    (void)MakeChecker(scene, Backend::kBullet, options);
  } catch (const StopRequested& e) {
    stopped = e.Status() == PlanStatus::kInterrupted;
  }
  signaller.join();
  EXPECT_TRUE(stopped);
  EXPECT_LE(Seconds(began), 0.2 + 1.0 * TestTimeFactor());
}

TEST(CollisionStop, ConvexDecompositionEndsAtTheDeadline) {
  DecompositionOptions options;
  options.stop = StopSignal::After(0.2);
  const auto began = Clock::now();
  try {
    (void)DecomposeConvex(Torus(160, 160, 10.0, 3.0), options);
    ADD_FAILURE() << "the decomposition ended; no stop";
  } catch (const StopRequested& e) {
    EXPECT_EQ(e.Status(), PlanStatus::kTimeout);
  }
  const double took = Seconds(began);
  std::printf("convex decomposition stopped after %.3f s (deadline 0.2 s)\n", took);
  EXPECT_LE(took, 0.2 * 1.05 + 0.5 * TestTimeFactor());
}

}  // namespace
}  // namespace nudge::collision
