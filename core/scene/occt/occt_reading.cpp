// The OCCT module: reads a STEP or IGES file through OpenCASCADE's XDE and hands back its
// product tree as plain data (core/scene/occt_reading.h says why this is a module of its
// own, loaded with dlopen; core/scene/step_reader.h gives the contract).
//
// Reading: STEPCAFControl_Reader (or IGESCAFControl_Reader) fills an XCAF document with
// names and colours on; the document's length unit is set to millimetres before the
// transfer, so OCCT scales the file's unit (declared in the file: a STEP representation
// context, an IGES global section) to mm. The file's own unit name is read back
// (STEPControl_Reader::FileUnits) for the report.
//
// The tree: free shapes are the roots; an assembly label's components are references to
// other labels with a location each; a label that is not an assembly is a product (a leaf).
// A product's shape is tessellated once, however many instances place it.
//
// Tessellation: BRepMesh_IncrementalMesh meshes the faces so that neighbouring faces share
// the nodes of their common edges (OCCT writes the same 3D point for an edge node into
// both faces' triangulations), so the triangles of a solid close up once the reader
// merges coincident nodes. Face orientation REVERSED swaps two corners, so the mesh keeps
// outward normals.
//
// Speed (measured on the benchmark assembly of tools/bench/benchmark_assembly_step.h, 167
// products, 3.27 M triangles at 4 degrees; perf puts nearly all of a STEP load in BRepMesh):
// - BRepMesh's Delabella triangulator (IMeshTools_MeshAlgoType_Delabella, OCCT >= 7.5) in
//   place of its default Delaunay: the same edge nodes and the same interior nodes (so the
//   same triangle count and the same closure), triangulated 3.7x faster (51.7 -> 14.0 s of
//   CPU). Its triangles differ from the default's; they are as valid.
// - Closed faces are cut into pieces before meshing (ShapeUpgrade_ShapeDivideClosed, on a
//   copy: the file's shape is untouched). BRepMesh classifies every interior node against
//   its face's whole boundary, so one face's cost grows faster than its node count, and a
//   torus or sphere is a single face: cut into kClosedFacePieces along each closed
//   direction, a torus costs 1.8 microseconds of CPU per triangle instead of 4.7. The
//   pieces share their cut edges' nodes as any two faces do, so the solid still closes.
//   At one angle the pieces get somewhat more triangles than the whole face did (its
//   grid is laid per piece): the counts are OCCT's and are reported as loaded.
// - Products are meshed at the same time, one per thread: BRepMesh's own parallel mode
//   runs a shape's faces in parallel, and a primitive solid has one to three faces. Each
//   product is one job on its own shape (no face is shared between products; when one is,
//   they are meshed one after another), and its triangulation is read back in tree order,
//   so the result does not depend on the threads.

#include "core/scene/occt_reading.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_set>
#include <utility>
#include <vector>

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <IMeshTools_Parameters.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeUpgrade_ShapeDivideClosed.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDF_Tool.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <UnitsMethods_LengthUnit.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>

namespace nudge {
namespace {

/// Each closed face (a full turn of a cylinder, cone, sphere or torus) is meshed as this
/// many pieces along each direction in which it closes (see the top).
constexpr int kClosedFacePieces = 8;

/// What is wrong with the file: ends the read, its message goes back as the result's error.
struct FileFault {
  std::string message;
};

[[noreturn]] void Fail(const std::string& message) { throw FileFault{message}; }

std::string LabelName(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  const TCollection_AsciiString ascii(name->Get(), '?');
  return ascii.ToCString();
}

class TreeReader {
 public:
  TreeReader(const OcctReadRequest& request, Handle(XCAFDoc_ShapeTool) shapes,
             Handle(XCAFDoc_ColorTool) colours, OcctReadResult& out)
      : request_(request), shapes_(std::move(shapes)), colours_(std::move(colours)), out_(out) {}

  void Read() {
    TDF_LabelSequence roots;
    shapes_->GetFreeShapes(roots);
    if (roots.Length() == 0) Fail("the CAD file holds no shape (no product to read)");
    for (Standard_Integer i = 1; i <= roots.Length(); ++i) Visit(roots.Value(i), gp_Trsf(), 0, std::nullopt);
    if (out_.instances.empty()) Fail("the CAD file holds no product with a shape");
    TessellateAll();
  }

 private:
  /// The surface colour XDE gives `label` (a surface colour, else a generic one).
  std::optional<std::array<double, 3>> ColourOf(const TDF_Label& label) const {
    Quantity_Color colour;
    if (!colours_->GetColor(label, XCAFDoc_ColorSurf, colour) && !colours_->GetColor(label, XCAFDoc_ColorGen, colour))
      return std::nullopt;
    Standard_Real r = 0, g = 0, b = 0;
    colour.Values(r, g, b, Quantity_TOC_sRGB);
    return std::array<double, 3>{r, g, b};
  }

  void Visit(const TDF_Label& label, const gp_Trsf& X_WL, int depth, std::optional<std::array<double, 3>> colour) {
    if (depth > 64) Fail("the product tree is deeper than 64 levels (a cycle?)");
    if (XCAFDoc_ShapeTool::IsAssembly(label)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(label, components);
      if (components.Length() == 0)
        Fail("the assembly \"" + LabelName(label) + "\" is empty: it has no component");
      for (Standard_Integer i = 1; i <= components.Length(); ++i) {
        const TDF_Label& component = components.Value(i);
        TDF_Label referred;
        if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred))
          Fail("the component \"" + LabelName(component) + "\" of \"" + LabelName(label) +
               "\" refers to no product");
        gp_Trsf X_WC = X_WL;
        X_WC.Multiply(XCAFDoc_ShapeTool::GetLocation(component).Transformation());
        const auto own = ColourOf(component);
        Visit(referred, X_WC, depth + 1, own ? own : colour);
      }
      return;
    }
    const std::size_t product = Product(label);
    // A product's own location (a free simple shape may carry one) is part of its placement.
    gp_Trsf X_WP = X_WL;
    X_WP.Multiply(XCAFDoc_ShapeTool::GetShape(label).Location().Transformation());
    if (std::abs(X_WP.ScaleFactor() - 1.0) > 1e-9 || X_WP.IsNegative())
      Fail("an instance of \"" + out_.products[product].name +
           "\" is placed with a scale or a mirror; nudge's poses are rigid motions");
    const gp_Quaternion q = X_WP.GetRotation();
    const gp_XYZ t = X_WP.TranslationPart();
    out_.instances.push_back({product, {q.W(), q.X(), q.Y(), q.Z()}, {t.X(), t.Y(), t.Z()}, colour});
  }

  std::size_t Product(const TDF_Label& label) {
    TCollection_AsciiString entry;
    TDF_Tool::Entry(label, entry);
    const auto [it, inserted] = product_index_.try_emplace(entry.ToCString(), out_.products.size());
    if (!inserted) return it->second;
    OcctProduct& product = out_.products.emplace_back();
    product.name = LabelName(label);
    if (product.name.empty()) product.name = "product-" + std::to_string(out_.products.size());
    TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(label);
    if (shape.IsNull()) Fail("the product \"" + product.name + "\" is empty: it has no shape");
    shape.Location(TopLoc_Location());  // the product's own frame; Visit places it
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) ++product.solids;
    if (product.solids == 0) {
      const bool faces = TopExp_Explorer(shape, TopAbs_FACE).More();
      Fail("the product \"" + product.name + "\" holds no solid" +
           (faces ? " (only surfaces, which enclose no volume)" : " (it is empty)") +
           ": nudge needs closed solids");
    }
    // The product's colour; else the first of its solids that has one (a sub-shape label).
    product.colour = ColourOf(label);
    if (!product.colour) {
      TDF_LabelSequence subs;
      XCAFDoc_ShapeTool::GetSubShapes(label, subs);
      for (Standard_Integer i = 1; i <= subs.Length() && !product.colour; ++i)
        if (XCAFDoc_ShapeTool::GetShape(subs.Value(i)).ShapeType() == TopAbs_SOLID) product.colour = ColourOf(subs.Value(i));
    }
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    if (box.IsVoid()) Fail("the product \"" + product.name + "\" has no extent");
    product.linear = request_.linear.value_or(request_.linear_fraction * std::sqrt(box.SquareExtent()) * request_.to_scene);
    product.angular_deg = request_.angular_deg;
    shapes_of_.push_back(shape);
    return out_.products.size() - 1;
  }

  /// Meshes every product (several at a time, see the top), then reads the triangulations
  /// back in product order.
  void TessellateAll() {
    std::vector<char> done(shapes_of_.size(), 0);
    meshed_.assign(shapes_of_.size(), TopoDS_Shape());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t k; (k = next++) < shapes_of_.size();) {
        try {
          ShapeUpgrade_ShapeDivideClosed divide(shapes_of_[k]);
          divide.SetNbSplitPoints(kClosedFacePieces - 1);
          meshed_[k] = divide.Perform() ? divide.Result() : shapes_of_[k];
          IMeshTools_Parameters p;
          p.MeshAlgo = IMeshTools_MeshAlgoType_Delabella;
          p.Deflection = out_.products[k].linear / request_.to_scene;
          p.Angle = out_.products[k].angular_deg * std::numbers::pi / 180.0;
          BRepMesh_IncrementalMesh mesher(meshed_[k], p);
          done[k] = mesher.IsDone() ? 1 : 0;
        } catch (const Standard_Failure&) {
          done[k] = 0;
        }
      }
    };
    const std::size_t threads = FacesShared() ? 1 : std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1,
                                                                          std::min<std::size_t>(8, shapes_of_.size()));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (std::size_t k = 0; k < shapes_of_.size(); ++k) {
      if (!done[k]) Fail("OCCT could not tessellate the product \"" + out_.products[k].name + "\"");
      Triangles(meshed_[k], out_.products[k]);
    }
  }

  /// Whether two products share a face (then meshing them at once would race on it).
  bool FacesShared() const {
    std::unordered_set<const void*> seen;
    for (const TopoDS_Shape& shape : shapes_of_) {
      std::unordered_set<const void*> own;
      for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) own.insert(e.Current().TShape().get());
      for (const void* face : own)
        if (!seen.insert(face).second) return true;
    }
    return false;
  }

  static void Triangles(const TopoDS_Shape& shape, OcctProduct& product) {
    for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
      const TopoDS_Face& face = TopoDS::Face(e.Current());
      TopLoc_Location location;
      const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
      if (triangulation.IsNull())
        Fail("OCCT left a face of the product \"" + product.name + "\" untessellated");
      const gp_Trsf trsf = location.Transformation();
      const auto base = static_cast<std::uint32_t>(product.nodes_mm.size());
      for (Standard_Integer n = 1; n <= triangulation->NbNodes(); ++n) {
        const gp_Pnt p = triangulation->Node(n).Transformed(trsf);
        product.nodes_mm.push_back({p.X(), p.Y(), p.Z()});
      }
      const bool reversed = face.Orientation() == TopAbs_REVERSED;
      for (Standard_Integer t = 1; t <= triangulation->NbTriangles(); ++t) {
        Standard_Integer a = 0, b = 0, c = 0;
        triangulation->Triangle(t).Get(a, b, c);
        if (reversed) std::swap(b, c);
        // OCCT's nodes are numbered from 1.
        product.triangles.push_back({base + static_cast<std::uint32_t>(a - 1), base + static_cast<std::uint32_t>(b - 1),
                                     base + static_cast<std::uint32_t>(c - 1)});
      }
    }
  }

  const OcctReadRequest& request_;
  Handle(XCAFDoc_ShapeTool) shapes_;
  Handle(XCAFDoc_ColorTool) colours_;
  OcctReadResult& out_;
  std::map<std::string, std::size_t> product_index_;  // by label entry ("0:1:1:3")
  std::vector<TopoDS_Shape> shapes_of_;                // by product, in its own frame
  std::vector<TopoDS_Shape> meshed_;                   // the same, closed faces cut (see the top)
};

std::string FileLengthUnit(STEPControl_Reader& reader) {
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  std::string out;
  for (Standard_Integer i = 1; i <= lengths.Length(); ++i) {
    const std::string name = lengths.Value(i).ToCString();
    if (out.find(name) == std::string::npos) out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

void Read(const OcctReadRequest& request, OcctReadResult& out) {
  // OCCT's parser prints its syntax complaints on stdout; what is wrong is the error.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  XCAFDoc_DocumentTool::SetLengthUnit(doc, 1.0, UnitsMethods_LengthUnit_Millimeter);
  const char* file = request.file.c_str();
  if (request.iges) {
    IGESCAFControl_Reader reader;
    reader.SetNameMode(Standard_True);
    reader.SetColorMode(Standard_True);
    if (reader.ReadFile(file) != IFSelect_RetDone)
      Fail("OCCT cannot read this IGES file (damaged, truncated or not IGES)");
    if (!reader.Transfer(doc)) Fail("OCCT read the IGES file but transferred no shape");
    out.file_length_unit = "from the IGES global section";
  } else {
    STEPCAFControl_Reader reader;
    reader.SetNameMode(Standard_True);
    reader.SetColorMode(Standard_True);
    if (reader.ReadFile(file) != IFSelect_RetDone)
      Fail("OCCT cannot read this STEP file (damaged, truncated or not STEP)");
    if (reader.ChangeReader().NbRootsForTransfer() == 0)
      Fail("the STEP file holds no product to transfer (truncated, or no geometry)");
    out.file_length_unit = FileLengthUnit(reader.ChangeReader());
    if (out.file_length_unit.empty()) Fail("the STEP file declares no length unit");
    if (!reader.Transfer(doc)) Fail("OCCT read the STEP file but transferred no shape");
  }
  double doc_unit_mm = 0.0;
  if (!XCAFDoc_DocumentTool::GetLengthUnit(doc, doc_unit_mm, UnitsMethods_LengthUnit_Millimeter) ||
      std::abs(doc_unit_mm - 1.0) > 1e-12)
    Fail("OCCT did not convert the file to millimetres (document unit " + std::to_string(doc_unit_mm) +
         " mm)");
  TreeReader(request, XCAFDoc_DocumentTool::ShapeTool(doc->Main()),
             XCAFDoc_DocumentTool::ColorTool(doc->Main()), out)
      .Read();
  app->Close(doc);
}

}  // namespace
}  // namespace nudge

/// The module's entry point (core/scene/occt_reading.h): never throws.
extern "C" __attribute__((visibility("default"))) void nudge_occt_read(const nudge::OcctReadRequest& request,
                                                                       nudge::OcctReadResult& out) {
  out = {};
  try {
    nudge::Read(request, out);
  } catch (const nudge::FileFault& fault) {
    out = {};
    out.error = fault.message;
  } catch (const Standard_Failure& failure) {
    out = {};
    out.error = std::string("OCCT failed reading the file: ") + failure.GetMessageString();
  } catch (const std::exception& e) {
    out = {};
    out.error = std::string("OCCT failed reading the file: ") + e.what();
  }
}
