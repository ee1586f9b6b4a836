// The bundled scenes (models/): tools/generate_models.py must reproduce them byte for byte,
// every mesh must be closed and outward, and each scene's README ground truth must hold on
// the committed meshes: start and goal free, the witness path free of the passive parts and
// of the active parts at their witness offsets (each within its minimal play + 0.25 mm),
// and at each binding pose the part needing the stated displacement along its escape
// direction, and touching the robot when moved a little less in any of 26 directions.
//
// Geometry here is the test's own: an ASCII STL reader for the mesh checks, and exact
// separating-axis tests between the convex robot and each triangle of a part. Each scene's
// witness.csv (the README's witness path in path.csv's format) is read back with
// ReadPathCsv and judged free by FCL (tests/support/fcl_path_judge.h), a second geometry.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/pose.h"
#include "core/path/path_csv.h"
#include "core/scene/scene.h"
#include "core/scene/scene_file.h"
#include "core/geometry/triangle_mesh.h"
#include "tests/support/fcl_path_judge.h"
#include "tests/tools/nudge_process.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

const std::vector<std::string> kSceneNames = {"fig1-screws",   "slot-tab", "pins-1",    "pins-2",
                                              "pins-4",        "pins-8",   "rotate-slot", "channel-bends",
                                              "key-turn",      "decoys-16", "bugtrap-flap"};

fs::path SourceDir() { return fs::path(NUDGE_SOURCE_DIR); }
fs::path ModelsDir() { return SourceDir() / "models"; }

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Regular files under dir, as generic paths relative to it.
std::set<std::string> FilesUnder(const fs::path& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) out.insert(fs::relative(entry.path(), dir).generic_string());
  return out;
}

std::string Quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs a shell command; returns its exit status (127: not found) and its output.
std::pair<int, std::string> RunShell(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string FirstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "same lines, different bytes (line endings?)";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ": generated \"" + (ga ? la : "<end>") +
             "\", committed \"" + (gb ? lb : "<end>") + "\"";
  }
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += "\n  " + item;
  return out;
}

TEST(BundledModels, GeneratorReproducesTheCommittedFilesByteForByte) {
  char pattern[] = "/tmp/nudge-models-XXXXXX";
  ASSERT_NE(mkdtemp(pattern), nullptr);
  const fs::path out(pattern);
  const auto [status, output] =
      RunShell("python3 " + Quote((SourceDir() / "tools" / "generate_models.py").string()) + " " +
          Quote(out.string()) + " 2>&1");
  if (status == 127) {
    fs::remove_all(out);
    GTEST_SKIP() << "python3 is not installed: " << output;
  }
  ASSERT_EQ(status, 0) << output;

  const std::set<std::string> generated = FilesUnder(out);
  // models/gearbox is a STEP assembly, written by `nudge-bench gearbox-step` and `nudge import`,
  // not by the Python generator (tests/tools/gearbox_model_test.cpp checks it).
  std::set<std::string> committed = FilesUnder(ModelsDir());
  std::erase_if(committed, [](const std::string& file) { return file.rfind("gearbox/", 0) == 0; });
  std::vector<std::string> not_committed, not_generated, differing;
  for (const auto& file : generated) {
    if (!committed.count(file)) {
      not_committed.push_back(file);
      continue;
    }
    const std::string a = ReadText(out / file), b = ReadText(ModelsDir() / file);
    if (a != b) differing.push_back(file + ": " + FirstDifference(a, b));
  }
  for (const auto& file : committed)
    if (!generated.count(file)) not_generated.push_back(file);
  fs::remove_all(out);

  EXPECT_GT(generated.size(), 40u);
  const std::string fix = "\n(regenerate with: python3 tools/generate_models.py models)";
  EXPECT_TRUE(not_committed.empty()) << "generated but missing in models/:" << Join(not_committed) << fix;
  EXPECT_TRUE(not_generated.empty()) << "in models/ but not generated:" << Join(not_generated) << fix;
  EXPECT_TRUE(differing.empty()) << "generated and committed files differ:" << Join(differing) << fix;
}

// The search-needed scenes (issue 20), which the planner tests do not all plan yet: the
// generator's numeric check of their ground truth (witness path free with exact convex
// overlap depths, the binding depths to 1e-6, and sampled and locally optimised poses at
// each lower-bound cut never needing less than the minimal play) must pass. The other
// scenes' checks run as `python3 tools/generate_models.py --check` (36 s for all).
TEST(BundledModels, GeneratorCheckHoldsForTheSearchNeededScenes) {
  const auto [status, output] =
      RunShell("python3 " + Quote((SourceDir() / "tools" / "generate_models.py").string()) +
               " --check channel-bends key-turn decoys-16 bugtrap-flap 2>&1");
  if (status == 127) GTEST_SKIP() << "python3 is not installed: " << output;
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("all checks passed"), std::string::npos) << output;
  for (const char* name : {"channel-bends", "key-turn", "decoys-16", "bugtrap-flap"})
    EXPECT_NE(output.find(std::string(name) + ": witness path free"), std::string::npos) << name << "\n" << output;
}

TEST(BundledModels, TheSceneFoldersAreTheTestedOnes) {
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(ModelsDir()))
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  folders.erase("gearbox");  // the STEP assembly: tests/tools/gearbox_model_test.cpp
  EXPECT_EQ(folders, std::set<std::string>(kSceneNames.begin(), kSceneNames.end()));
}

// ---------------------------------------------------------------------- ASCII STL

struct StlMesh {
  /// Each corner as its text ("x y z"), so shared vertices match exactly as written.
  std::vector<std::array<std::string, 3>> corner_text;
  std::vector<std::array<Vector3d, 3>> corners;
  std::vector<Vector3d> normals;  ///< as written in the file
};

/// Reads an ASCII STL strictly: facet normal, outer loop, three vertices, endloop, endfacet.
StlMesh ReadAsciiStl(const fs::path& file, std::string& error) {
  StlMesh mesh;
  std::istringstream in(ReadText(file));
  std::string word;
  in >> word;
  if (word != "solid") {
    error = "does not start with 'solid'";
    return mesh;
  }
  std::getline(in, word);
  while (in >> word) {
    if (word == "endsolid") return mesh;
    Vector3d n;
    std::string normal, outer, loop;
    if (word != "facet" || !(in >> normal >> n.x() >> n.y() >> n.z() >> outer >> loop) ||
        normal != "normal" || outer != "outer" || loop != "loop") {
      error = "malformed facet " + std::to_string(mesh.corners.size());
      return mesh;
    }
    std::array<std::string, 3> text;
    std::array<Vector3d, 3> corners;
    for (int i = 0; i < 3; ++i) {
      std::string vertex, x, y, z;
      if (!(in >> vertex >> x >> y >> z) || vertex != "vertex") {
        error = "malformed vertex in facet " + std::to_string(mesh.corners.size());
        return mesh;
      }
      text[i] = x + " " + y + " " + z;
      corners[i] = Vector3d(std::stod(x), std::stod(y), std::stod(z));
    }
    std::string endloop, endfacet;
    if (!(in >> endloop >> endfacet) || endloop != "endloop" || endfacet != "endfacet") {
      error = "facet " + std::to_string(mesh.corners.size()) + " not closed";
      return mesh;
    }
    mesh.corner_text.push_back(text);
    mesh.corners.push_back(corners);
    mesh.normals.push_back(n);
  }
  error = "no 'endsolid'";
  return mesh;
}

std::vector<fs::path> CommittedMeshes() {
  std::vector<fs::path> out;
  for (const auto& file : FilesUnder(ModelsDir()))
    if (fs::path(file).extension() == ".stl") out.push_back(ModelsDir() / file);
  return out;
}

TEST(BundledModels, EveryMeshIsClosedConsistentlyOrientedAndOutward) {
  const std::vector<fs::path> meshes = CommittedMeshes();
  ASSERT_GT(meshes.size(), 30u);
  for (const fs::path& file : meshes) {
    SCOPED_TRACE(file.string());
    std::string error;
    const StlMesh mesh = ReadAsciiStl(file, error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_FALSE(mesh.corners.empty());

    std::map<std::pair<std::string, std::string>, int> directed;
    for (std::size_t t = 0; t < mesh.corners.size(); ++t) {
      const auto& c = mesh.corners[t];
      const Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]);
      ASSERT_GT(n.norm(), 1e-9) << "degenerate facet " << t;
      EXPECT_GT(n.normalized().dot(mesh.normals[t]), 0.999) << "facet " << t << "'s normal disagrees with its winding";
      for (int i = 0; i < 3; ++i) ++directed[{mesh.corner_text[t][i], mesh.corner_text[t][(i + 1) % 3]}];
    }
    int bad = 0;
    for (const auto& [edge, count] : directed) {
      const auto reverse = directed.find({edge.second, edge.first});
      if (count != 1 || reverse == directed.end() || reverse->second != 1) {
        if (++bad <= 3)
          ADD_FAILURE() << "edge " << edge.first << " -> " << edge.second << " appears " << count
                        << " times, its reverse "
                        << (reverse == directed.end() ? 0 : reverse->second)
                        << " times: not shared by exactly two opposite triangles";
      }
    }
    EXPECT_EQ(bad, 0);

    // Connected components (through shared corners), each of positive volume: outward.
    std::map<std::string, std::string> parent;
    const auto find = [&](std::string x) {
      while (parent.count(x) && parent[x] != x) x = parent[x];
      return x;
    };
    for (const auto& text : mesh.corner_text) {
      for (const auto& corner : text)
        if (!parent.count(corner)) parent[corner] = corner;
      const std::string root = find(text[0]);
      for (int i = 1; i < 3; ++i) {
        const std::string other = find(text[i]);
        if (other != root) parent[other] = root;
      }
    }
    std::map<std::string, double> volume;
    for (std::size_t t = 0; t < mesh.corners.size(); ++t) {
      const auto& c = mesh.corners[t];
      volume[find(mesh.corner_text[t][0])] += c[0].dot(c[1].cross(c[2])) / 6.0;
    }
    for (const auto& [root, v] : volume) EXPECT_GT(v, 0.0) << "an inward-facing component at " << root;
  }
}

// ---------------------------------------------------------------------- README tables

using Row = std::vector<std::string>;

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

Row Cells(const std::string& line) {
  Row cells;
  std::string cell;
  std::istringstream in(line.substr(1));
  while (std::getline(in, cell, '|')) cells.push_back(Trim(cell));
  return cells;
}

/// The rows of the table whose header line is exactly `header`; empty when there is none.
std::vector<Row> Table(const std::string& text, const std::string& header) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line == header) break;
  if (!in) return rows;
  std::getline(in, line);  // | --- | ... |
  const std::size_t columns = Cells(header).size();
  while (std::getline(in, line) && !line.empty() && line[0] == '|') {
    rows.push_back(Cells(line));
    EXPECT_EQ(rows.back().size(), columns) << line;
  }
  return rows;
}

double Number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_TRUE(!text.empty() && end != nullptr && *end == '\0') << "not a number: \"" << text << "\"";
  return v;
}

Vector3d Vec(const std::string& text) {
  std::vector<double> v;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) v.push_back(Number(Trim(item)));
  EXPECT_EQ(v.size(), 3u) << "not three numbers: \"" << text << "\"";
  v.resize(3, 0.0);
  return {v[0], v[1], v[2]};
}

/// R = Rz(yaw) Ry(pitch) Rx(roll), degrees: the scene format's rpy_deg, computed here.
Eigen::Quaterniond Rpy(const Vector3d& deg) {
  const Vector3d r = deg * std::numbers::pi / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(r.y(), Vector3d::UnitY()) *
                            Eigen::AngleAxisd(r.x(), Vector3d::UnitX()));
}

struct Truth {
  bool must_move = false;
  double minimal_play = 0.0;
  double play = 0.0;
};

struct Waypoint {
  Vector3d position;
  Eigen::Quaterniond rotation;
};

struct Binding {
  std::string part;
  Waypoint pose;
  Vector3d direction;
  double needed = 0.0;
};

struct Readme {
  std::map<std::string, Truth> truth;
  std::vector<Waypoint> witness;
  std::map<std::string, Vector3d> offsets;
  std::vector<Binding> bindings;
};

Readme ParseReadme(const std::string& text) {
  Readme r;
  for (const Row& row : Table(text, "| part | must move | minimal play (mm) | play (mm) |")) {
    EXPECT_TRUE(row[1] == "yes" || row[1] == "no") << row[1];
    EXPECT_FALSE(r.truth.count(row[0])) << "part listed twice: " << row[0];
    r.truth[row[0]] = {row[1] == "yes", Number(row[2]), Number(row[3])};
  }
  for (const Row& row : Table(text, "| step | robot position (mm) | robot rpy (deg) |"))
    r.witness.push_back({Vec(row[1]), Rpy(Vec(row[2]))});
  for (const Row& row : Table(text, "| part | witness offset (mm) |")) r.offsets[row[0]] = Vec(row[1]);
  for (const Row& row :
       Table(text, "| part | binding robot position (mm) | binding robot rpy (deg) | escape direction | "
                   "needed there (mm) |"))
    r.bindings.push_back({row[0], {Vec(row[1]), Rpy(Vec(row[2]))}, Vec(row[3]), Number(row[4])});
  return r;
}

// ---------------------------------------------------------------------- geometry

struct Triangle {
  std::array<Vector3d, 3> p;
  Aabb box;
};

/// A part's triangles in the world, at its pose plus an offset.
std::vector<Triangle> Place(const TriangleMesh& mesh, const Pose& pose, const Vector3d& offset) {
  std::vector<Triangle> out;
  for (const auto& t : mesh.triangles) {
    Triangle w;
    for (int i = 0; i < 3; ++i) {
      w.p[i] = pose * mesh.vertices[t[i]] + offset;
      w.box.Extend(w.p[i]);
    }
    out.push_back(w);
  }
  return out;
}

/// Directions up to sign, without near-repeats.
void AddDirection(std::vector<Vector3d>& dirs, const Vector3d& d) {
  if (d.norm() < 1e-12) return;
  const Vector3d u = d.normalized();
  for (const Vector3d& e : dirs)
    if (std::abs(e.dot(u)) > 1.0 - 1e-12) return;
  dirs.push_back(u);
}

/// The robot as a convex polytope: what the separating axis theorem needs.
struct Convex {
  std::vector<Vector3d> vertices, normals, edges;
  Aabb box;
};

Convex MakeConvex(const TriangleMesh& mesh) {
  Convex c;
  c.vertices = mesh.vertices;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d& b = mesh.vertices[t[1]];
    const Vector3d& d = mesh.vertices[t[2]];
    AddDirection(c.normals, (b - a).cross(d - a));
    AddDirection(c.edges, b - a);
    AddDirection(c.edges, d - b);
    AddDirection(c.edges, a - d);
  }
  return c;
}

bool IsConvex(const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    const Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
    for (const Vector3d& v : mesh.vertices)
      if (n.dot(v - a) > 1e-9) return false;
  }
  return true;
}

Convex Transformed(const Convex& local, const Waypoint& pose) {
  Convex c;
  const Eigen::Matrix3d R = pose.rotation.toRotationMatrix();
  for (const Vector3d& v : local.vertices) {
    c.vertices.push_back(R * v + pose.position);
    c.box.Extend(c.vertices.back());
  }
  for (const Vector3d& n : local.normals) c.normals.push_back(R * n);
  for (const Vector3d& e : local.edges) c.edges.push_back(R * e);
  return c;
}

/// Minimum over the separating axes of the overlap of the robot's and the triangle's
/// projections: > 0 exactly when the triangle meets the robot's interior.
double Overlap(const Convex& robot, const Triangle& t) {
  std::vector<Vector3d> axes = robot.normals;
  const std::array<Vector3d, 3> e = {t.p[1] - t.p[0], t.p[2] - t.p[1], t.p[0] - t.p[2]};
  axes.push_back(e[0].cross(e[1]));
  for (const Vector3d& r : robot.edges)
    for (const Vector3d& s : e) axes.push_back(r.cross(s));
  double best = std::numeric_limits<double>::infinity();
  for (const Vector3d& axis : axes) {
    if (axis.norm() < 1e-12) continue;
    const Vector3d n = axis.normalized();
    double rmin = std::numeric_limits<double>::infinity(), rmax = -rmin;
    for (const Vector3d& v : robot.vertices) {
      rmin = std::min(rmin, n.dot(v));
      rmax = std::max(rmax, n.dot(v));
    }
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    for (const Vector3d& v : t.p) {
      tmin = std::min(tmin, n.dot(v));
      tmax = std::max(tmax, n.dot(v));
    }
    best = std::min(best, std::min(rmax - tmin, tmax - rmin));
    if (best <= 0.0) return best;
  }
  return best;
}

bool BoxesOverlap(const Aabb& a, const Aabb& b) {
  return (a.min.array() < b.max.array()).all() && (b.min.array() < a.max.array()).all();
}

/// Whether the point is inside the closed mesh: parity of crossings of a ray in a fixed
/// direction that no face or edge of these meshes is parallel to.
bool Inside(const Vector3d& p, const std::vector<Triangle>& mesh) {
  const Vector3d dir = Vector3d(0.5377, 0.2691, 0.7991).normalized();
  int crossings = 0;
  for (const Triangle& t : mesh) {
    const Vector3d e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
    const Vector3d h = dir.cross(e2);
    const double a = e1.dot(h);
    if (std::abs(a) < 1e-14) continue;
    const Vector3d s = p - t.p[0];
    const double u = s.dot(h) / a;
    if (u < 0.0 || u > 1.0) continue;
    const Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / a;
    if (v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(q) / a > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

/// Whether the convex robot and the closed part share interior points: a triangle of the
/// part meets the robot's interior (which also catches a part inside the robot), or, with
/// check_inside, the robot lies wholly inside the part.
bool Touches(const Convex& robot, const std::vector<Triangle>& part, bool check_inside) {
  for (const Triangle& t : part)
    if (BoxesOverlap(robot.box, t.box) && Overlap(robot, t) > 1e-9) return true;
  return check_inside && Inside(robot.vertices[0], part);
}

// ---------------------------------------------------------------------- per scene

class BundledScene : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const fs::path dir = ModelsDir() / GetParam();
    scene_ = LoadSceneFile(dir / "scene.yaml");
    readme_ = ParseReadme(ReadText(dir / "README.md"));
    ASSERT_TRUE(IsConvex(scene_.robot.mesh)) << "these checks need a convex robot";
    robot_ = MakeConvex(scene_.robot.mesh);
    radius_ = scene_.robot.BoundingRadius();
  }

  Convex RobotAt(const Waypoint& pose) const { return Transformed(robot_, pose); }
  std::vector<Triangle> PartAt(const Part& part, const Vector3d& offset) const {
    return Place(part.mesh, part.pose, offset);
  }

  Scene scene_;
  Readme readme_;
  Convex robot_;
  double radius_ = 0.0;
};

TEST_P(BundledScene, ReadmeTableMatchesTheScene) {
  EXPECT_TRUE(scene_.bounds.from_file) << "every bundled scene sets its bounds";
  EXPECT_EQ(scene_.planner.seed, 1u);
  EXPECT_EQ(scene_.units, Units::kMillimetre);
  EXPECT_EQ(scene_.name, GetParam());
  ASSERT_FALSE(readme_.truth.empty()) << "no ground-truth table";
  int must_move = 0;
  for (const std::size_t i : scene_.ActivePartIndices()) {
    const Part& part = scene_.parts[i];
    SCOPED_TRACE(part.name);
    ASSERT_TRUE(readme_.truth.count(part.name)) << "active part missing from the README table";
    const Truth& t = readme_.truth.at(part.name);
    EXPECT_EQ(t.play, part.play);
    EXPECT_EQ(t.must_move, t.minimal_play > 0.0);
    EXPECT_LT(t.minimal_play, part.play) << "the part must be able to move enough";
    must_move += t.must_move;
  }
  EXPECT_GT(must_move, 0);
  for (const auto& [name, t] : readme_.truth) {
    const int index = scene_.FindPart(name);
    ASSERT_GE(index, 0) << name << " is in the README but not in the scene";
    EXPECT_TRUE(scene_.parts[static_cast<std::size_t>(index)].Active()) << name;
  }
}

TEST_P(BundledScene, StartAndGoalAreFreeAndInBounds) {
  for (const Pose& pose : {scene_.robot.start, scene_.robot.goal}) {
    EXPECT_TRUE((pose.position.array() >= scene_.bounds.min.array()).all() &&
                (pose.position.array() <= scene_.bounds.max.array()).all());
    const Convex robot = RobotAt({pose.position, pose.rotation});
    for (const Part& part : scene_.parts) {
      const std::vector<Triangle> placed = PartAt(part, Vector3d::Zero());
      EXPECT_FALSE(Touches(robot, placed, /*check_inside=*/true))
          << "the robot at " << pose.position.transpose() << " touches " << part.name;
    }
  }
}

TEST_P(BundledScene, WitnessPathIsFreeWithOffsetsWithinTheMinimalPlays) {
  ASSERT_GE(readme_.witness.size(), 2u);
  const Waypoint& first = readme_.witness.front();
  const Waypoint& last = readme_.witness.back();
  EXPECT_LT((first.position - scene_.robot.start.position).norm(), 1e-9);
  EXPECT_LT(first.rotation.angularDistance(scene_.robot.start.rotation), 1e-9);
  EXPECT_LT((last.position - scene_.robot.goal.position).norm(), 1e-9);
  EXPECT_LT(last.rotation.angularDistance(scene_.robot.goal.rotation), 1e-9);

  std::vector<std::vector<Triangle>> placed;
  for (const Part& part : scene_.parts) {
    Vector3d offset = Vector3d::Zero();
    if (part.Active()) {
      SCOPED_TRACE(part.name);
      EXPECT_TRUE(readme_.offsets.count(part.name)) << "no witness offset";
      EXPECT_TRUE(readme_.truth.count(part.name));
      offset = readme_.offsets[part.name];
      const Truth& t = readme_.truth[part.name];
      if (t.must_move) {
        EXPECT_GE(offset.norm(), t.minimal_play);
        EXPECT_LE(offset.norm(), t.minimal_play + 0.25);
      } else {
        EXPECT_EQ(offset.norm(), 0.0);
      }
      EXPECT_LE(offset.norm(), part.play);
    }
    placed.push_back(PartAt(part, offset));
  }

  // Steps small enough that no robot point moves more than 0.02 mm between checked poses.
  std::size_t poses = 0;
  for (std::size_t w = 0; w + 1 < readme_.witness.size(); ++w) {
    const Waypoint& a = readme_.witness[w];
    const Waypoint& b = readme_.witness[w + 1];
    const double motion = (b.position - a.position).norm() + radius_ * a.rotation.angularDistance(b.rotation);
    const int steps = std::max(1, static_cast<int>(std::ceil(motion / 0.02)));
    for (int i = 0; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      const Waypoint pose{a.position + s * (b.position - a.position), a.rotation.slerp(s, b.rotation)};
      ++poses;
      ASSERT_TRUE((pose.position.array() >= scene_.bounds.min.array() - 1e-9).all() &&
                  (pose.position.array() <= scene_.bounds.max.array() + 1e-9).all())
          << "witness leaves the bounds at " << pose.position.transpose();
      const Convex robot = RobotAt(pose);
      for (std::size_t p = 0; p < scene_.parts.size(); ++p)
        ASSERT_FALSE(Touches(robot, placed[p], /*check_inside=*/false))
            << "witness step " << w << " at " << pose.position.transpose() << " touches "
            << scene_.parts[p].name;
    }
  }
  EXPECT_GT(poses, 1000u);
}

TEST_P(BundledScene, BindingPosesNeedTheStatedDisplacement) {
  std::set<std::string> bound;
  for (const Binding& b : readme_.bindings) {
    SCOPED_TRACE(b.part);
    const int index = scene_.FindPart(b.part);
    ASSERT_GE(index, 0);
    const Part& part = scene_.parts[static_cast<std::size_t>(index)];
    ASSERT_TRUE(readme_.truth.count(b.part));
    EXPECT_NEAR(b.needed, readme_.truth[b.part].minimal_play + 0.1, 1e-6);
    EXPECT_NEAR(b.direction.norm(), 1.0, 1e-12);
    bound.insert(b.part);

    const Convex robot = RobotAt(b.pose);
    for (const Part& other : scene_.parts) {
      if (other.Active()) continue;
      EXPECT_FALSE(Touches(robot, PartAt(other, Vector3d::Zero()), /*check_inside=*/true))
          << "the binding pose touches " << other.name;
    }
    EXPECT_FALSE(Touches(robot, PartAt(part, (b.needed + 0.02) * b.direction), true))
        << "moving the part by the stated amount along its escape direction does not clear it";
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z) {
          if (x == 0 && y == 0 && z == 0) continue;
          const Vector3d u = Vector3d(x, y, z).normalized();
          EXPECT_TRUE(Touches(robot, PartAt(part, (b.needed - 0.02) * u), true))
              << "a shorter offset along " << u.transpose() << " already clears the robot";
        }
  }
  for (const auto& [name, t] : readme_.truth) {
    if (t.must_move) {
      EXPECT_TRUE(bound.count(name)) << name << " has no binding pose";
    }
  }
}

// `nudge check` reads the scene, finds every mesh closed and start and goal free.
TEST_P(BundledScene, NudgeCheckFindsItValid) {
  const test::RunResult run =
      test::RunNudgeArgs({"check", (ModelsDir() / GetParam() / "scene.yaml").string()},
                         test::FreshScratch("models_check_" + GetParam()));
  ASSERT_TRUE(run.exited) << run.Describe();
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  for (const char* line : {"meshes: all closed", "  start: free", "  goal: free"})
    EXPECT_NE(run.out.find(line), std::string::npos) << line << "\n" << run.out;
}

// witness.csv is the README's witness path, row for row, with every active part at its
// witness offset; path.csv's reader takes it, and FCL finds it free (poses 0.05 mm apart,
// the judge's tenth of 0.5, where the path keeps 0.1 mm from everything; teleportation:
// the offsets never change along it).
TEST_P(BundledScene, WitnessCsvIsTheReadmePathAndFclFindsItFree) {
  const fs::path file = ModelsDir() / GetParam() / "witness.csv";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  const PathTable table = ReadPathCsv(in, file.string());
  const judge::FclPathJudge judge(scene_);
  ASSERT_EQ(table.part_names, judge.ActivePartNames());
  ASSERT_EQ(table.path.size(), readme_.witness.size());
  for (std::size_t i = 0; i < table.path.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const Configuration& c = table.path[i];
    EXPECT_LT((c.robot.position - readme_.witness[i].position).norm(), 1e-9);
    EXPECT_LT(c.robot.rotation.angularDistance(readme_.witness[i].rotation), 1e-9);
    ASSERT_EQ(c.offsets.size(), table.part_names.size());
    for (std::size_t p = 0; p < c.offsets.size(); ++p)
      EXPECT_EQ(c.offsets[p], readme_.offsets[table.part_names[p]]) << table.part_names[p];
  }
  const judge::PathVerdict verdict = judge.Judge(table.path, ObstacleInterpolation::kTeleport, 0.5);
  EXPECT_TRUE(verdict.free) << verdict.failure;
  EXPECT_GT(verdict.poses, 1000u);
}

INSTANTIATE_TEST_SUITE_P(Models, BundledScene, ::testing::ValuesIn(kSceneNames),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace nudge
