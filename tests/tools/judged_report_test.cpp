// The tools tests' judge of a report folder (tests/tools/judged_report.h) can fail: a
// folder written by hand as `nudge plan` writes one, whose "solved" path goes straight
// through issue 18's slab, fails it naming the slab; the same folder with a path below the
// slab passes, and one that is not solved is not judged.

#include "tests/tools/judged_report.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::ExpectSolvedPathJudgedFree;
using nudge::test::FreshScratch;

/// An axis-aligned box centred at the origin as an OBJ file.
void WriteBoxObj(const fs::path& file, double hx, double hy, double hz) {
  std::ofstream out(file);
  for (int i = 0; i < 8; ++i)
    out << "v " << ((i & 1) ? hx : -hx) << " " << ((i & 2) ? hy : -hy) << " " << ((i & 4) ? hz : -hz) << "\n";
  for (const char* f : {"1 3 2", "2 3 4", "1 2 5", "2 6 5", "1 5 3", "3 5 7", "2 4 6", "4 8 6", "3 7 4", "4 7 8",
                        "5 6 7", "6 8 7"})
    out << "f " << f << "\n";
}

/// The slab scene of issue 18 (a 60 x 60 x 1 passive slab, a unit cube from z = -5 to 5)
/// and a report folder saying `status` with the robot path `rows` (path.csv rows after the
/// header).
fs::path SlabFolder(const fs::path& dir, const std::string& status, const std::string& rows) {
  WriteBoxObj(dir / "slab.obj", 30, 30, 0.5);
  WriteBoxObj(dir / "cube.obj", 0.5, 0.5, 0.5);
  std::ofstream(dir / "scene.yaml") << "format: 1\nname: slab\nunits: mm\nrobot:\n  name: cube\n  mesh: cube.obj\n"
                                    << "  start:\n    position: [0, 0, -5]\n  goal:\n    position: [0, 0, 5]\n"
                                    << "parts:\n  - name: slab\n    mesh: slab.obj\n"
                                    << "bounds:\n  min: [-30, -30, -5]\n  max: [30, 30, 5]\n";
  const fs::path out = dir / ("out-" + status);
  fs::create_directories(out);
  std::ofstream(out / "report.json") << "{\"status\": \"" << status
                                     << "\", \"planner\": {\"interpolation\": \"teleport\", \"resolution\": 0.1}}\n";
  std::ofstream(out / "path.csv") << "index,x,y,z,qw,qx,qy,qz\n" << rows;
  return out;
}

TEST(JudgedReport, ASolvedPathThroughTheSlabFailsNamingIt) {
  const fs::path dir = FreshScratch("judged_slab");
  const fs::path out = SlabFolder(dir, "solved", "0,0,0,-5,1,0,0,0\n1,0,0,5,1,0,0,0\n");
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(ExpectSolvedPathJudgedFree(dir / "scene.yaml", out)),
                          "the robot touches 'slab'");
  fs::remove_all(dir);
}

TEST(JudgedReport, AFreePathPassesAndAnUnsolvedRunIsNotJudged) {
  const fs::path dir = FreshScratch("judged_free");
  const std::string below = "0,0,0,-5,1,0,0,0\n1,10,0,-5,1,0,0,0\n";
  EXPECT_TRUE(ExpectSolvedPathJudgedFree(dir / "scene.yaml", SlabFolder(dir, "solved", below)));
  EXPECT_FALSE(ExpectSolvedPathJudgedFree(dir / "scene.yaml", SlabFolder(dir, "timeout", "")));
  fs::remove_all(dir);
}

}  // namespace
