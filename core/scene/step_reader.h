#pragma once
// Reads CAD assemblies, STEP (AP203/AP214/AP242) and IGES, through OpenCASCADE's XDE
// (STEPCAFControl_Reader, IGESCAFControl_Reader): the product tree with its names, colours
// and instance placements, every product's solids tessellated by BRepMesh_IncrementalMesh.
//
// The contract (core/scene/step_reader.cpp documents the reasons):
// - Units come from the file: OCCT converts the file's length unit to millimetres exactly
//   as the file declares it, and this reader converts those to the scene's units
//   (`units`; kUnspecified reads as mm). Nothing is guessed: a file with no length unit
//   is refused by OCCT's reader.
// - A product is a leaf of the product tree (a part, not an assembly); its mesh is in the
//   product's own frame. An instance is one placement of a product in the file's frame
//   (placements of the assemblies above it composed); a placement that is not rigid
//   (a scale or a mirror) is refused, naming the instance.
// - Every product must hold at least one solid (closed by construction: its tessellation
//   is a closed mesh, so it gets solid semantics); a product with only surfaces, or with
//   no shape at all, is an InputError naming the file and the product. So is a file that
//   is not STEP or IGES, is truncated, or holds no product.
// - Tessellation: linear deflection and angle per product; unset, the linear deflection is
//   kDefaultLinearFraction of the product's bounding-box diagonal and the angle
//   kDefaultAngularDeg. The values used are returned per product, for the report. The
//   mesher is BRepMesh's Delabella triangulator, each closed face (a full turn of a
//   cylinder, sphere or torus) cut into 8 pieces per closed direction first, and products
//   meshed on every core (core/scene/occt/occt_reading.cpp says why: speed).
// - Colours: an instance's is its assembly component's, else its product's, else its
//   product's first coloured solid's (XDE surface colour, else generic), sRGB.
// - Names: a product's name is its STEP PRODUCT name (IGES: its entity label); a product
//   with no name gets "product-N" (1-based, in tree order). Instance names are their
//   product's name, numbered "-1", "-2", ... in tree order when a product is placed more
//   than once.
// - OCCT reads in a child process (core/util/isolated_call.h), like assimp: a file that
//   crashes it, or keeps it reading past 60 s plus 4 s per MB, is an InputError naming it.
//   Within a process, the assembly read from a file is kept for the next body that names
//   the same file with the same units and tessellation (a scene's parts share one file).

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose.h"
#include "core/geometry/triangle_mesh.h"
#include "core/scene/mesh_loader.h"
#include "core/util/units.h"

namespace nudge {

/// BRepMesh_IncrementalMesh's two tolerances; unset ones take the defaults below.
struct StepTessellation {
  std::optional<double> linear;       ///< chordal deviation, in the scene's units, > 0
  std::optional<double> angular_deg;  ///< angle between neighbouring facets, degrees, > 0

  static constexpr double kDefaultLinearFraction = 1e-3;  ///< of the product's box diagonal
  static constexpr double kDefaultAngularDeg = 15.0;

  bool operator==(const StepTessellation&) const = default;
};

/// One leaf of the product tree, tessellated.
struct StepProduct {
  std::string name;
  LoadedMesh mesh;                 ///< the product's own frame, scene units
  double linear = 0.0;             ///< the deflection used, scene units
  double angular_deg = 0.0;        ///< the angle used
  std::size_t solids = 0;          ///< solids in the product's shape
  std::optional<std::array<double, 3>> colour;  ///< sRGB in [0, 1], when the file gives one
};

/// One placement of a product in the file's frame.
struct StepInstance {
  std::string name;             ///< unique: the product's name, numbered when repeated
  std::size_t product = 0;      ///< index into StepAssembly::products
  Pose placement;               ///< X_W(product), scene units
  /// The instance's colour: its own (set on the assembly component), else its product's.
  std::optional<std::array<double, 3>> colour;
};

struct StepAssembly {
  std::string file_length_unit;  ///< as the file names it ("MILLIMETRE", "INCH", ...)
  std::vector<StepProduct> products;
  std::vector<StepInstance> instances;  ///< in tree order
};

/// Where a body's mesh came from when it is a CAD file, for `nudge check` and report.json.
struct CadMeshSource {
  std::filesystem::path file;
  std::optional<std::string> product;  ///< the selector, when one was given
  std::string file_length_unit;        ///< the unit the file declares
  double linear = 0.0;       ///< the deflection used (without a selector: the coarsest product's)
  double angular_deg = 0.0;  ///< the angle used
};

struct StepMesh {
  LoadedMesh loaded;
  CadMeshSource source;
};

/// Whether `file` names a file this reader takes (.step, .stp, .igs, .iges, any case).
bool IsCadFile(const std::filesystem::path& file);

/// Reads the whole product tree. Throws InputError naming the file (see the contract). The
/// assembly stays in the process's cache (the reference is valid until the process ends).
const StepAssembly& ReadStepAssembly(const std::filesystem::path& file, Units units,
                                     const StepTessellation& tessellation);

/// One body's mesh from a CAD file: with `product`, that product's mesh in its own frame
/// (an InputError listing the products when no product or instance has that name; an
/// instance name selects its product); without, every instance placed in the file's
/// frame, as one mesh. The source names the tessellation used.
StepMesh LoadStepMesh(const std::filesystem::path& file, const std::optional<std::string>& product,
                        Units units, const StepTessellation& tessellation);

}  // namespace nudge
