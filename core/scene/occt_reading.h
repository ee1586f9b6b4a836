#pragma once
// What OpenCASCADE reads from a CAD file, as plain data: the interface between
// core/scene/step_reader.cpp and the OCCT module (core/scene/occt/occt_reading.cpp).
//
// Why a module: OCCT's libraries and what they bring (X11, FreeImage, OpenEXR, TBB: some
// 60 shared libraries) cost every process that links them about 85 ms of CPU at start,
// mostly the dynamic loader's symbol lookups, and most runs of `nudge` read no CAD file.
// So OCCT is linked only into a module, libnudge_occt_reading.so, which the STEP reader
// opens with dlopen in the child process that reads the file (core/scene/occt_module.h).
//
// Only standard types cross: the module is built by the same build with the same
// compiler, so std::string and std::vector have one layout on both sides; no exception
// crosses (the module returns what went wrong as text).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nudge {

struct OcctReadRequest {
  std::string file;
  bool iges = false;                  ///< IGES, else STEP
  double to_scene = 1.0;              ///< scene units per millimetre
  std::optional<double> linear;       ///< tessellation deflection, scene units
  double linear_fraction = 1e-3;      ///< of the product's box diagonal, when no `linear`
  double angular_deg = 15.0;
};

/// One product (a leaf of the product tree), tessellated in its own frame.
struct OcctProduct {
  std::string name;                   ///< "product-N" when the file gives none
  std::size_t solids = 0;
  std::optional<std::array<double, 3>> colour;  ///< sRGB in [0, 1]
  double linear = 0.0;                ///< the deflection used, scene units
  double angular_deg = 0.0;
  /// Every face's triangulation nodes in millimetres, in the product's frame (face
  /// locations applied); faces that share an edge write the same point for its nodes.
  std::vector<std::array<double, 3>> nodes_mm;
  /// Triangles on nodes_mm, outward (a REVERSED face's corners swapped).
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// One placement of a product: a rigid motion (the module refuses a scale or a mirror).
struct OcctInstance {
  std::size_t product = 0;
  std::array<double, 4> rotation_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> translation_mm{};
  /// The colour set on the instance (an assembly component), which XDE puts over its
  /// product's; the innermost component's when several are.
  std::optional<std::array<double, 3>> colour;
};

struct OcctReadResult {
  std::string error;                  ///< non-empty: what is wrong with the file
  std::string file_length_unit;       ///< as the file names it
  std::vector<OcctProduct> products;
  std::vector<OcctInstance> instances;  ///< in tree order
};

/// The module's one entry point (extern "C", found by dlsym under this name).
using OcctReadFunction = void (*)(const OcctReadRequest&, OcctReadResult&);
inline constexpr const char* kOcctReadSymbol = "nudge_occt_read";

}  // namespace nudge
