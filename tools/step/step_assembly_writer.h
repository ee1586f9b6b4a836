#pragma once
// Writes a STEP assembly (AP214, with product names and colours) through OpenCASCADE's
// XDE writer (STEPCAFControl_Writer): each product a solid built from boxes and cylinders
// (and spheres and tori, for the benchmark assembly of tools/bench/benchmark_assembly_step.h;
// unions of the added ones minus the cut ones), each instance one rigid placement of a
// product. The project's own generator of CAD input: the bundled gearbox
// (tools/bench/gearbox_model.h) and the STEP reader's tests write their files with it.
//
// Geometry is given in millimetres; the file states `unit` (the writer converts every
// length), so one assembly can be written in mm, inches or metres. The header's time stamp,
// author and system are fixed, so the same assembly gives the same bytes.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.h"

namespace nudge::step {

struct Box {
  Eigen::Vector3d min, max;  ///< mm, product frame
};

/// A solid cylinder: its base disc centred at `base`, its axis along `axis` (unit), `length`.
struct Cylinder {
  Eigen::Vector3d base;
  Eigen::Vector3d axis;
  double radius = 0.0;
  double length = 0.0;
};

/// A solid sphere about `centre`.
struct Sphere {
  Eigen::Vector3d centre;
  double radius = 0.0;
};

/// A solid torus about the axis through `centre` along `axis` (unit): the tube of radius
/// `minor` around the circle of radius `major`.
struct Torus {
  Eigen::Vector3d centre;
  Eigen::Vector3d axis;
  double major = 0.0;
  double minor = 0.0;
};

using Primitive = std::variant<Box, Cylinder, Sphere, Torus>;

struct ProductSpec {
  std::string name;
  std::vector<Primitive> add;  ///< fused into one solid (must overlap or touch)
  std::vector<Primitive> cut;  ///< then removed from it
  std::optional<std::array<double, 3>> colour{};  ///< sRGB in [0, 1]
};

struct InstanceSpec {
  std::size_t product = 0;  ///< index into AssemblySpec::products
  Pose placement;           ///< X_W(product), mm
};

struct AssemblySpec {
  std::string name;  ///< the root assembly's product name
  std::vector<ProductSpec> products;
  std::vector<InstanceSpec> instances;
};

enum class StepUnit { kMillimetre, kInch, kMetre };

/// Writes `assembly` to `file` in `unit`. Throws std::runtime_error when OCCT fails.
void WriteStepAssembly(const AssemblySpec& assembly, const std::filesystem::path& file,
                       StepUnit unit = StepUnit::kMillimetre);

/// The same as IGES (5.3, solids as BRep entities), for the IGES reader's test.
void WriteIgesAssembly(const AssemblySpec& assembly, const std::filesystem::path& file,
                       StepUnit unit = StepUnit::kMillimetre);

}  // namespace nudge::step
