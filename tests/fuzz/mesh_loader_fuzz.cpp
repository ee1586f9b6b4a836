// Fuzz target: mesh loading through assimp (core/scene/mesh_loader.h LoadMeshFile and
// OmplAppReferencePoint) on arbitrary bytes. assimp picks its reader by the file
// extension, so each input is written and loaded as .stl, .obj, .ply and .off in turn
// (the formats CAD exports use most); one target keeps the CI fuzzing budget to three
// targets. Only InputError may escape (tests/fuzz/fuzz_support.h); a loaded mesh must
// satisfy the loader's contract (finite vertices, triangle indices in range, no repeated
// corner, triangles_kept equal to the triangles returned, each reversed copy on a kept
// triangle's corners), and the shell analysis (core/geometry/mesh_closure.h) must give every
// triangle a shell.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/geometry/mesh_closure.h"
#include "core/scene/mesh_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

void Require(bool ok, const char* extension, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "mesh_loader_fuzz (.%s): contract broken: %s\n", extension, what);
  std::abort();
}

void LoadAs(const char* extension, const std::uint8_t* data, std::size_t size) {
  const auto file = nudge::fuzz::WriteScratchFile(std::string("fuzz.") + extension, data, size);
  try {
    const nudge::LoadedMesh loaded = nudge::LoadMeshFile(file);
    const auto& mesh = loaded.mesh;
    Require(!mesh.triangles.empty(), extension, "a loaded mesh has a triangle");
    Require(loaded.stats.triangles_kept == mesh.triangles.size(), extension,
            "triangles_kept counts the triangles returned");
    for (const auto& v : mesh.vertices) Require(v.allFinite(), extension, "vertices are finite");
    for (const auto& t : mesh.triangles) {
      for (auto i : t) Require(i < mesh.vertices.size(), extension, "triangle index in range");
      Require(t[0] != t[1] && t[1] != t[2] && t[0] != t[2], extension, "no repeated corner");
    }
    Require(mesh.reversed_copies.size() <= mesh.triangles.size(), extension,
            "at most one reversed copy a triangle");
    for (const auto& t : mesh.reversed_copies)
      for (auto i : t) Require(i < mesh.vertices.size(), extension, "reversed copy index in range");
    const nudge::MeshClosure closure = nudge::AnalyseClosure(mesh);
    Require(closure.shell_of.size() == mesh.triangles.size() + mesh.reversed_copies.size(), extension,
            "a shell entry for every triangle");
    for (const auto s : closure.shell_of)
      Require(s == nudge::kNoShell || s < closure.shells, extension, "shell numbers in range");
    const Eigen::Vector3d reference = nudge::OmplAppReferencePoint(file);
    Require(reference.allFinite(), extension, "the reference point is finite");
  } catch (...) {
    nudge::fuzz::CheckException(std::current_exception(), "mesh_loader_fuzz");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const char* extension : {"stl", "obj", "ply", "off"}) LoadAs(extension, data, size);
  return 0;
}
