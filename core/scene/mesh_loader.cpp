// Mesh reading through assimp (see core/scene/mesh_loader.h for the contract).
//
// Every file goes through ImportScene: the raw file is checked for damage assimp would read
// without a word (core/scene/mesh_file_checks.h), then assimp reads it with no post-processing step,
// every vertex coordinate is checked for finiteness there (a later JoinIdenticalVertices
// would silently fold NaN vertices away, and triangulating a NaN polygon is undefined),
// the COLLADA <unit> factor is removed from the root node, and only then are the
// requested post-processing steps applied. LoadMeshFile asks
// for aiProcess_Triangulate only and flattens the node hierarchy itself, in double
// precision; OmplAppReferencePoint asks for OMPL.app's own flags.
//
// The COLLADA unit: assimp 5.2 has no switch to ignore <unit meter="s">. Its COLLADA
// loader multiplies diag(s, s, s) into the root node's transform, then the up-axis
// rotation R (root = diag(s) * R; the root node is the <visual_scene>, which carries no
// transform of its own), and records the factor nowhere else (scene->mMetaData holds only
// SourceAsset_Format and SourceAsset_FormatVersion). So for COLLADA files the root
// transform is divided by s, read as the norm of its first column, leaving R.
//
// Isolation: assimp 5.2 crashes on some damaged files (the mesh fuzz target finds them),
// so LoadMeshFile and OmplAppReferencePoint read in a child process (core/util/isolated_call.h)
// and get the result back as raw bytes; a crash or a reader stuck past a generous limit is
// an InputError naming the file. Without isolation (the fuzz targets) they read here. The
// answer crosses the pipe as core/scene/mesh_serialisation.h writes it.
//
// A plain binary STL (core/scene/binary_stl.h) is read here without assimp and without a
// child: the same corners reach the same cleaner (LoadPlainBinaryStl), and a test compares
// the two readers' meshes and counts.
//
// The cleanup of the triangles read (merging, degenerate triangles, duplicates) is
// core/scene/mesh_cleanup.h; each vertex of a mesh instance is transformed once, when a
// triangle first uses it.

#include "core/scene/mesh_loader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <assimp/Importer.hpp>
#include <assimp/commonMetaData.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/util/input_error.h"
#include "core/util/isolated_call.h"
#include "core/scene/binary_stl.h"
#include "core/scene/mesh_cleanup.h"
#include "core/scene/mesh_file_checks.h"
#include "core/scene/mesh_serialisation.h"

namespace nudge {

MeshLoadStats& MeshLoadStats::operator+=(const MeshLoadStats& o) {
  faces_in_file += o.faces_in_file;
  triangles_read += o.triangles_read;
  non_triangle_primitives += o.non_triangle_primitives;
  degenerate_dropped += o.degenerate_dropped;
  opposite_duplicates_merged += o.opposite_duplicates_merged;
  exact_duplicates_dropped += o.exact_duplicates_dropped;
  triangles_kept += o.triangles_kept;
  return *this;
}

namespace {

constexpr std::uint32_t kUnassigned = std::numeric_limits<std::uint32_t>::max();

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& message) {
  throw InputError(file.string(), std::nullopt, "", message);
}

std::string FormatPoint(double x, double y, double z) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << x << ", " << y << ", " << z << ")";
  return out.str();
}

std::string MeshLabel(const aiScene& scene, unsigned mesh_index) {
  const aiMesh& mesh = *scene.mMeshes[mesh_index];
  std::string label = "mesh " + std::to_string(mesh_index);
  if (mesh.mName.length > 0) label += " \"" + std::string(mesh.mName.C_Str()) + "\"";
  return label;
}

/// " face k" for the first face using vertex v, or "" when no face uses it.
std::string FaceUsing(const aiMesh& mesh, unsigned v) {
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    for (unsigned k = 0; k < face.mNumIndices; ++k)
      if (face.mIndices[k] == v) return ", face " + std::to_string(f);
  }
  return "";
}

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

bool IsCollada(const aiScene& scene, const std::filesystem::path& file) {
  if (scene.mMetaData != nullptr) {
    aiString format;
    if (scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format))
      return std::string(format.C_Str()).find("Collada") != std::string::npos;
  }
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".dae" || ext == ".zae";
}

/// Removes the factor of a COLLADA <unit> from the root node (see the file comment).
void UndoColladaUnit(aiScene& scene, const std::filesystem::path& file) {
  aiMatrix4x4& root = scene.mRootNode->mTransformation;
  const Eigen::Matrix4d m = ToEigen(root);
  const double s = m.block<3, 1>(0, 0).norm();
  // The norm cannot see a negative unit: diag(-1) R, a point reflection, has norm 1. The raw
  // file check refuses one in a .dae; this catches any other way it arrives.
  if (m.block<3, 3>(0, 0).determinant() < 0.0)
    Fail(file, "the COLLADA <unit> scale is negative: it would reflect the mesh through the "
               "origin");
  if (s == 1.0) return;
  if (!(s > 0.0) || !std::isfinite(s))
    Fail(file, "the COLLADA <unit> scale (" + std::to_string(s) + ") cannot be undone");
  const Eigen::Matrix3d rotation = m.block<3, 3>(0, 0) / s;
  if (!(rotation.transpose() * rotation).isIdentity(1e-6) || !m.block<3, 1>(0, 3).isZero(0.0))
    Fail(file,
         "unexpected COLLADA root transform from assimp: not a unit scale times an "
         "up-axis rotation, so the <unit> factor cannot be undone");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) root[r][c] = static_cast<ai_real>(rotation(r, c));
}

/// The pointers and indices the readers below follow, and every coordinate of every mesh
/// as assimp imported it, before any merging step.
void CheckStructure(const aiScene& scene, const std::filesystem::path& file) {
  if (scene.mNumMeshes > 0 && scene.mMeshes == nullptr) Fail(file, "assimp returned no mesh array");
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    if (scene.mMeshes[i] == nullptr) Fail(file, "assimp returned a null mesh " + std::to_string(i));
    const aiMesh& mesh = *scene.mMeshes[i];
    if ((mesh.mNumVertices > 0 && mesh.mVertices == nullptr) ||
        (mesh.mNumFaces > 0 && mesh.mFaces == nullptr))
      Fail(file, MeshLabel(scene, i) + " has no vertex or face array");
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0)
        Fail(file, MeshLabel(scene, i) + ", face " + std::to_string(f) +
                       " has no vertex (the file is truncated or corrupt)");
      if (face.mIndices == nullptr)
        Fail(file, MeshLabel(scene, i) + ", face " + std::to_string(f) + " has no index array");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          Fail(file, MeshLabel(scene, i) + ", face " + std::to_string(f) + ": vertex index " +
                         std::to_string(face.mIndices[k]) + " out of range (" +
                         std::to_string(mesh.mNumVertices) + " vertices)");
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
      Fail(file, "non-finite vertex coordinate " + FormatPoint(p.x, p.y, p.z) + " in " +
                     MeshLabel(scene, i) + FaceUsing(mesh, v) + ", vertex " + std::to_string(v) +
                     " (0-based, as assimp numbers them)");
    }
  }
}

/// Sets each mesh's mPrimitiveTypes from its faces. Readers of truncated files leave it
/// claiming polygons that are not there (an ASCII PLY or OFF cut short), and assimp's
/// Triangulate step, which trusts the flag, then fails an internal assertion that aborts
/// the process (Debian builds assimp with its assertions on).
void RecomputePrimitiveTypes(aiScene& scene) {
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    aiMesh& mesh = *scene.mMeshes[i];
    unsigned types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const unsigned n = mesh.mFaces[f].mNumIndices;
      types |= n == 1   ? aiPrimitiveType_POINT
               : n == 2 ? aiPrimitiveType_LINE
               : n == 3 ? aiPrimitiveType_TRIANGLE
                        : aiPrimitiveType_POLYGON;
    }
    mesh.mPrimitiveTypes = types;
  }
}

/// Visits every (mesh, accumulated transform) pair of the node hierarchy, depth first,
/// without recursion.
template <typename Visit>
void ForEachMeshInstance(const aiScene& scene, Visit&& visit) {
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack;
  stack.emplace_back(scene.mRootNode, ToEigen(scene.mRootNode->mTransformation));
  while (!stack.empty()) {
    const aiNode* node = stack.back().first;
    const Eigen::Matrix4d transform = stack.back().second;
    stack.pop_back();
    for (unsigned i = 0; node->mMeshes != nullptr && i < node->mNumMeshes; ++i) {
      const unsigned mesh_index = node->mMeshes[i];
      if (mesh_index >= scene.mNumMeshes) continue;  // no such mesh: nothing to instance
      visit(mesh_index, *node, transform);
    }
    for (unsigned c = node->mChildren != nullptr ? node->mNumChildren : 0; c-- > 0;)
      if (node->mChildren[c] != nullptr)
        stack.emplace_back(node->mChildren[c],
                           transform * ToEigen(node->mChildren[c]->mTransformation));
  }
}

/// Refuses a path that names no readable regular file, saying why in words: a missing
/// file, a symbolic link to nothing, a loop of symbolic links, a folder.
void CheckReadablePath(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec == std::errc::too_many_symbolic_link_levels)
    Fail(file, "cannot read mesh: too many levels of symbolic links (the links form a loop)");
  if (ec || !std::filesystem::exists(status)) {
    std::error_code link_ec;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(file, link_ec)))
      Fail(file, "cannot read mesh: it is a symbolic link to \"" +
                     std::filesystem::read_symlink(file, link_ec).string() +
                     "\", which does not exist");
    if (ec && ec != std::errc::no_such_file_or_directory)
      Fail(file, "cannot read mesh: " + ec.message());
    Fail(file, "cannot read mesh: no such file");
  }
  if (!std::filesystem::is_regular_file(status)) Fail(file, "cannot read mesh: not a regular file");
}

/// Reads the file into `importer`, checks coordinates, undoes the COLLADA unit, then
/// applies `post_flags`. Counts the faces as the file holds them into stats when given.
const aiScene& ImportScene(Assimp::Importer& importer, const std::filesystem::path& file,
                           unsigned post_flags, MeshLoadStats* stats) {
  CheckReadablePath(file);
  // Damage assimp reads without a word (a clamped index, a dropped vertex, a facet list
  // cut short) or only reports obscurely, refused naming the line (core/scene/mesh_file_checks.h).
  CheckMeshFile(file);

  // No aiProcess_ValidateDataStructure: it rejects files assimp reads by default (an OBJ
  // object of vertices only, a mesh with no faces); CheckStructure tests what this file
  // relies on instead.
  const aiScene* scene = importer.ReadFile(file.string(), 0u);
  if (scene == nullptr)
    Fail(file, std::string("assimp cannot read this mesh: ") + importer.GetErrorString());
  if (scene->mRootNode == nullptr) Fail(file, "assimp read no node hierarchy from this mesh");
  CheckStructure(*scene, file);
  // The importer owns the scene and lets post-processing steps edit it; so does this.
  RecomputePrimitiveTypes(*const_cast<aiScene*>(scene));
  if (IsCollada(*scene, file)) UndoColladaUnit(*const_cast<aiScene*>(scene), file);
  if (stats != nullptr)
    ForEachMeshInstance(*scene, [&](unsigned m, const aiNode&, const Eigen::Matrix4d&) {
      stats->faces_in_file += scene->mMeshes[m]->mNumFaces;
    });
  if (post_flags != 0) {
    scene = importer.ApplyPostProcessing(post_flags);
    if (scene == nullptr)
      Fail(file, std::string("assimp post-processing failed: ") + importer.GetErrorString());
  }
  return *scene;
}

/// Transforms mesh vertices to double, checking the result is still finite.
Eigen::Vector3d Transformed(const Eigen::Matrix4d& transform, const aiVector3D& p,
                            const aiScene& scene, unsigned mesh_index, unsigned v,
                            const aiNode& node, const std::filesystem::path& file) {
  const Eigen::Vector3d out =
      transform.block<3, 3>(0, 0) * Eigen::Vector3d(p.x, p.y, p.z) + transform.block<3, 1>(0, 3);
  if (!out.allFinite())
    Fail(file, "vertex " + std::to_string(v) + " of " + MeshLabel(scene, mesh_index) +
                   FaceUsing(*scene.mMeshes[mesh_index], v) + " becomes " +
                   FormatPoint(out.x(), out.y(), out.z()) +
                   ", not finite, under the transforms of node \"" + node.mName.C_Str() + "\"");
  return out;
}

/// The kept triangles into `out`; an InputError when none is left.
void Finish(MeshCleaner&& cleaner, const std::filesystem::path& file, LoadedMesh& out) {
  MeshLoadStats& stats = out.stats;
  stats.triangles_kept = cleaner.TriangleCount();
  if (stats.triangles_kept == 0) {
    Fail(file, "mesh holds no triangle (" + std::to_string(stats.faces_in_file) +
                   " faces read: " + std::to_string(stats.triangles_read) + " triangles, " +
                   std::to_string(stats.non_triangle_primitives) + " points or lines, " +
                   std::to_string(stats.degenerate_dropped) + " degenerate triangles)");
  }
  out.mesh = std::move(cleaner).Finish();
}

LoadedMesh LoadHere(const std::filesystem::path& file) {
  LoadedMesh out;
  MeshLoadStats& stats = out.stats;
  Assimp::Importer importer;
  const aiScene& scene = ImportScene(importer, file, aiProcess_Triangulate, &stats);

  // Sizes for the reservations: triangles over all mesh instances.
  std::size_t corner_estimate = 0;
  ForEachMeshInstance(scene, [&](unsigned m, const aiNode&, const Eigen::Matrix4d&) {
    corner_estimate += 3 * static_cast<std::size_t>(scene.mMeshes[m]->mNumFaces);
  });

  MeshCleaner cleaner(file, corner_estimate);
  {  // The per-mesh index map lives only while assimp's scene does.
    std::vector<std::uint32_t> local_to_global;
    ForEachMeshInstance(scene, [&](unsigned m, const aiNode& node,
                                   const Eigen::Matrix4d& transform) {
      const aiMesh& mesh = *scene.mMeshes[m];
      const bool mirrored = transform.block<3, 3>(0, 0).determinant() < 0.0;
      local_to_global.assign(mesh.mNumVertices, kUnassigned);
      auto global = [&](unsigned v) -> std::uint32_t {
        std::uint32_t& g = local_to_global[v];
        if (g != kUnassigned) return g;
        g = cleaner.AddVertex(Transformed(transform, mesh.mVertices[v], scene, m, v, node, file));
        return g;
      };
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) {
          // Triangulate leaves only points (1) and lines (2); anything else is not geometry.
          ++stats.non_triangle_primitives;
          continue;
        }
        ++stats.triangles_read;
        std::array<std::uint32_t, 3> t = {global(face.mIndices[0]), global(face.mIndices[1]),
                                          global(face.mIndices[2])};
        if (mirrored) std::swap(t[1], t[2]);
        cleaner.AddTriangle(t, stats);
      }
    });
  }
  // Done with assimp's copy (vertices, normals, faces: about 120 bytes a triangle for an
  // STL) before the kept vertices are copied out below, so the two never coexist.
  importer.FreeScene();
  Finish(std::move(cleaner), file, out);
  return out;
}

/// A plain binary STL (core/scene/binary_stl.h) read as assimp reads it, without assimp:
/// the same corners in the same order reach the same cleaner, each through the identity
/// transform assimp's STL node carries (x + 0.0: Transformed adds the zero translation
/// last, which turns -0 into +0 and leaves every other value as it is). Empty when the
/// file is not one.
std::optional<LoadedMesh> LoadPlainBinaryStl(const std::filesystem::path& file) {
  const std::uint32_t n = PlainBinaryStlCount(file);
  if (n == 0) return std::nullopt;
  std::optional<LoadedMesh> out(std::in_place);
  MeshLoadStats& stats = out->stats;
  MeshCleaner cleaner(file, 3 * static_cast<std::size_t>(n));
  const bool read = ReadPlainBinaryStl(file, [&](const std::array<float, 9>& c) {
    ++stats.faces_in_file;
    ++stats.triangles_read;
    std::array<std::uint32_t, 3> t;
    for (int k = 0; k < 3; ++k)
      t[k] = cleaner.AddVertex(Eigen::Vector3d(static_cast<double>(c[3 * k]) + 0.0, static_cast<double>(c[3 * k + 1]) + 0.0,
                                               static_cast<double>(c[3 * k + 2]) + 0.0));
    cleaner.AddTriangle(t, stats);
  });
  if (!read) return std::nullopt;
  Finish(std::move(cleaner), file, *out);
  return out;
}

Eigen::Vector3d ReferencePointHere(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene& scene =
      ImportScene(importer, file,
                  aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                      aiProcess_SortByPType | aiProcess_OptimizeGraph,
                  nullptr);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  ForEachMeshInstance(scene, [&](unsigned m, const aiNode& node, const Eigen::Matrix4d& transform) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
      sum += Transformed(transform, mesh.mVertices[v], scene, m, v, node, file);
    count += mesh.mNumVertices;
  });
  if (count == 0) Fail(file, "mesh holds no vertex, so it has no OMPL.app reference point");
  return sum / static_cast<double>(count);
}

/// The wall-clock limit for reading one mesh in the isolated reader: generous (a clean
/// 50 MB STL of a million triangles reads in about 8 s here), so only a reader that is
/// stuck hits it.
double ReadTimeLimit(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  return 60.0 + 2.0 * (ec ? 0.0 : static_cast<double>(bytes) / 1e6);
}

/// Runs `read` in a child process (core/util/isolated_call.h) and turns a crash or a stuck
/// reader into an InputError naming the file.
std::string ReadIsolated(const std::filesystem::path& file,
                         const std::function<std::string()>& read) {
  const IsolatedOutcome outcome = RunIsolated(read, ReadTimeLimit(file));
  if (outcome.status == IsolatedOutcome::Status::kFinished) return outcome.result;
  const char* what = outcome.status == IsolatedOutcome::Status::kCrashed ? "crashed reading"
                                                                         : "did not finish reading";
  Fail(file, std::string("assimp ") + what + " this mesh (" + DescribeFailure(outcome) +
                 "): the file is damaged, or is a variant of its format assimp cannot read; "
                 "export it again (STL, OBJ or PLY) and retry");
}

}  // namespace

LoadedMesh LoadMeshFile(const std::filesystem::path& file) {
  if (std::optional<LoadedMesh> plain = LoadPlainBinaryStl(file)) return std::move(*plain);
  return LoadMeshFileThroughAssimp(file);
}

LoadedMesh LoadMeshFileThroughAssimp(const std::filesystem::path& file) {
  if (!ParserIsolationEnabled()) return LoadHere(file);
  return DeserialiseMesh(ReadIsolated(file, [&] { return SerialiseMesh(LoadHere(file)); }));
}

Eigen::Vector3d OmplAppReferencePoint(const std::filesystem::path& file) {
  if (!ParserIsolationEnabled()) return ReferencePointHere(file);
  return DeserialisePoint(ReadIsolated(file, [&] { return SerialisePoint(ReferencePointHere(file)); }));
}

}  // namespace nudge
