#pragma once
// What crosses the pipe from the isolated mesh reader (core/scene/mesh_loader.cpp reads
// meshes in a child process, core/util/isolated_call.h): a LoadedMesh or a point as the raw
// bytes of its counts and arrays. Both sides are the same process image, so there is no
// byte order or layout question; the bytes are not a file format and never leave the
// process pair.

#include <string>

#include <Eigen/Core>

#include "core/scene/mesh_loader.h"

namespace nudge {

std::string SerialiseMesh(const LoadedMesh& loaded);
/// The mesh SerialiseMesh wrote; throws std::runtime_error when `bytes` is shorter or
/// longer than that.
LoadedMesh DeserialiseMesh(const std::string& bytes);

std::string SerialisePoint(const Eigen::Vector3d& p);
/// The point SerialisePoint wrote; throws std::runtime_error when `bytes` is too short.
Eigen::Vector3d DeserialisePoint(const std::string& bytes);

}  // namespace nudge
