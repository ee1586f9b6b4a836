#include "core/scene/mesh_serialisation.h"

#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>

namespace nudge {
namespace {

template <typename T>
void AppendRaw(std::string& out, const T* data, std::size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

template <typename T>
void ReadRaw(const std::string& in, std::size_t& at, T* data, std::size_t count) {
  const std::size_t bytes = count * sizeof(T);
  if (in.size() - at < bytes) throw std::runtime_error("mesh loader: truncated answer");
  if (bytes == 0) return;  // an empty array's data() may be null, which memcpy may not take
  std::memcpy(static_cast<void*>(data), in.data() + at, bytes);
  at += bytes;
}

}  // namespace

std::string SerialiseMesh(const LoadedMesh& loaded) {
  const MeshLoadStats& s = loaded.stats;
  const std::uint64_t header[] = {s.faces_in_file,
                                  s.triangles_read,
                                  s.non_triangle_primitives,
                                  s.degenerate_dropped,
                                  s.opposite_duplicates_merged,
                                  s.exact_duplicates_dropped,
                                  s.triangles_kept,
                                  loaded.mesh.vertices.size(),
                                  loaded.mesh.triangles.size(),
                                  loaded.mesh.reversed_copies.size()};
  std::string out;
  out.reserve(sizeof header + loaded.mesh.vertices.size() * 3 * sizeof(double) +
              loaded.mesh.triangles.size() * 3 * sizeof(std::uint32_t));
  AppendRaw(out, header, std::size(header));
  for (const Eigen::Vector3d& v : loaded.mesh.vertices) AppendRaw(out, v.data(), 3);
  AppendRaw(out, loaded.mesh.triangles.data(), loaded.mesh.triangles.size());
  AppendRaw(out, loaded.mesh.reversed_copies.data(), loaded.mesh.reversed_copies.size());
  return out;
}

LoadedMesh DeserialiseMesh(const std::string& in) {
  std::uint64_t header[10];
  std::size_t at = 0;
  ReadRaw(in, at, header, std::size(header));
  LoadedMesh loaded;
  MeshLoadStats& s = loaded.stats;
  s.faces_in_file = header[0];
  s.triangles_read = header[1];
  s.non_triangle_primitives = header[2];
  s.degenerate_dropped = header[3];
  s.opposite_duplicates_merged = header[4];
  s.exact_duplicates_dropped = header[5];
  s.triangles_kept = header[6];
  loaded.mesh.vertices.resize(header[7]);
  for (Eigen::Vector3d& v : loaded.mesh.vertices) ReadRaw(in, at, v.data(), 3);
  loaded.mesh.triangles.resize(header[8]);
  ReadRaw(in, at, loaded.mesh.triangles.data(), loaded.mesh.triangles.size());
  loaded.mesh.reversed_copies.resize(header[9]);
  ReadRaw(in, at, loaded.mesh.reversed_copies.data(), loaded.mesh.reversed_copies.size());
  if (at != in.size()) throw std::runtime_error("mesh loader: answer longer than expected");
  return loaded;
}

std::string SerialisePoint(const Eigen::Vector3d& p) {
  std::string out;
  AppendRaw(out, p.data(), 3);
  return out;
}

Eigen::Vector3d DeserialisePoint(const std::string& in) {
  Eigen::Vector3d p;
  std::size_t at = 0;
  ReadRaw(in, at, p.data(), 3);
  return p;
}

}  // namespace nudge
