// CAD assemblies through OpenCASCADE's XDE (see core/scene/step_reader.h for the contract).
//
// Reading: STEPCAFControl_Reader (or IGESCAFControl_Reader) fills an XCAF document with
// names and colours on; the document's length unit is set to millimetres before the
// transfer, so OCCT scales the file's unit (declared in the file: a STEP
// representation context, an IGES global section) to mm; the factor mm -> scene unit is
// then applied here, once, to every coordinate and placement. The file's own unit name
// is read back (STEPControl_Reader::FileUnits) for the report.
//
// The tree: free shapes are the roots; an assembly label's components are references to
// other labels with a location each; a label that is not an assembly is a product (a leaf).
// A product's shape is tessellated once, however many instances place it.
//
// Tessellation: BRepMesh_IncrementalMesh meshes the faces so that neighbouring faces share
// the nodes of their common edges, so the triangles of a solid close up once the
// coincident nodes are merged (MeshCleaner merges by exact equality; OCCT writes the
// same 3D point for an edge node into both faces' triangulations). Face orientation
// REVERSED swaps two corners, so the mesh keeps outward normals.
//
// Isolation: the whole read runs in a child process; the answer crosses the pipe as the
// byte strings below (same process image on both sides, not a file format).

#include "core/scene/step_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <stdexcept>
#include <system_error>
#include <tuple>
#include <utility>

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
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

#include "core/scene/mesh_cleanup.h"
#include "core/scene/mesh_serialisation.h"
#include "core/util/input_error.h"
#include "core/util/isolated_call.h"

namespace nudge {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& message) {
  throw InputError(file.string(), std::nullopt, "", message);
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool IsIges(const std::filesystem::path& file) {
  const std::string ext = Lower(file.extension().string());
  return ext == ".igs" || ext == ".iges";
}

std::string LabelName(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  const TCollection_AsciiString ascii(name->Get(), '?');
  return ascii.ToCString();
}

/// The first bytes of the file must look like the format its name claims: OCCT's STEP
/// parser reads some other text without a word and returns an empty model.
void CheckHeader(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(256, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.empty()) Fail(file, "the CAD file is empty");
  if (IsIges(file)) return;  // IGES has no magic; its reader checks the 80-column records
  std::size_t start = head.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || head.compare(start, 13, "ISO-10303-21;") != 0)
    Fail(file, "not a STEP file: a STEP file (ISO 10303-21) begins with \"ISO-10303-21;\"");
}

/// A rigid placement from an OCCT location, or nullopt when it scales or mirrors.
std::optional<Pose> RigidPose(const gp_Trsf& trsf, double to_scene) {
  if (std::abs(trsf.ScaleFactor() - 1.0) > 1e-9 || trsf.IsNegative()) return std::nullopt;
  const gp_Quaternion q = trsf.GetRotation();
  Pose pose;
  pose.rotation = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized();
  const gp_XYZ t = trsf.TranslationPart();
  pose.position = Eigen::Vector3d(t.X(), t.Y(), t.Z()) * to_scene;
  return pose;
}

class TreeReader {
 public:
  TreeReader(std::filesystem::path file, double to_scene, StepTessellation tessellation,
             Handle(XCAFDoc_ShapeTool) shapes, Handle(XCAFDoc_ColorTool) colours)
      : file_(std::move(file)), to_scene_(to_scene), tessellation_(tessellation),
        shapes_(std::move(shapes)), colours_(std::move(colours)) {}

  StepAssembly Read() {
    TDF_LabelSequence roots;
    shapes_->GetFreeShapes(roots);
    if (roots.Length() == 0) Fail(file_, "the CAD file holds no shape (no product to read)");
    for (Standard_Integer i = 1; i <= roots.Length(); ++i) Visit(roots.Value(i), gp_Trsf(), 0);
    if (out_.instances.empty()) Fail(file_, "the CAD file holds no product with a shape");
    NameInstances();
    return std::move(out_);
  }

 private:
  void Visit(const TDF_Label& label, const gp_Trsf& X_WL, int depth) {
    if (depth > 64) Fail(file_, "the product tree is deeper than 64 levels (a cycle?)");
    if (XCAFDoc_ShapeTool::IsAssembly(label)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(label, components);
      if (components.Length() == 0)
        Fail(file_, "the assembly \"" + LabelName(label) + "\" is empty: it has no component");
      for (Standard_Integer i = 1; i <= components.Length(); ++i) {
        const TDF_Label& component = components.Value(i);
        TDF_Label referred;
        if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred))
          Fail(file_, "the component \"" + LabelName(component) + "\" of \"" + LabelName(label) +
                          "\" refers to no product");
        gp_Trsf X_WC = X_WL;
        X_WC.Multiply(XCAFDoc_ShapeTool::GetLocation(component).Transformation());
        Visit(referred, X_WC, depth + 1);
      }
      return;
    }
    const std::size_t product = Product(label);
    // A product's own location (a free simple shape may carry one) is part of its placement.
    gp_Trsf X_WP = X_WL;
    X_WP.Multiply(XCAFDoc_ShapeTool::GetShape(label).Location().Transformation());
    const std::optional<Pose> pose = RigidPose(X_WP, to_scene_);
    if (!pose)
      Fail(file_, "an instance of \"" + out_.products[product].name +
                      "\" is placed with a scale or a mirror; nudge's poses are rigid motions");
    out_.instances.push_back({"", product, *pose});
  }

  std::size_t Product(const TDF_Label& label) {
    TCollection_AsciiString entry;
    TDF_Tool::Entry(label, entry);
    const auto [it, inserted] = product_index_.try_emplace(entry.ToCString(), out_.products.size());
    if (!inserted) return it->second;
    StepProduct& product = out_.products.emplace_back();
    product.name = LabelName(label);
    if (product.name.empty()) product.name = "product-" + std::to_string(out_.products.size());
    TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(label);
    if (shape.IsNull()) Fail(file_, "the product \"" + product.name + "\" is empty: it has no shape");
    shape.Location(TopLoc_Location());  // the product's own frame; Visit places it
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) ++product.solids;
    if (product.solids == 0) {
      const bool faces = TopExp_Explorer(shape, TopAbs_FACE).More();
      Fail(file_, "the product \"" + product.name + "\" holds no solid" +
                      (faces ? " (only surfaces, which enclose no volume)" : " (it is empty)") +
                      ": nudge needs closed solids");
    }
    Quantity_Color colour;
    if (colours_->GetColor(label, XCAFDoc_ColorSurf, colour) ||
        colours_->GetColor(label, XCAFDoc_ColorGen, colour) ||
        colours_->GetColor(shape, XCAFDoc_ColorSurf, colour)) {
      Standard_Real r = 0, g = 0, b = 0;
      colour.Values(r, g, b, Quantity_TOC_sRGB);
      product.colour = std::array<double, 3>{r, g, b};
    }
    Tessellate(shape, product);
    return out_.products.size() - 1;
  }

  void Tessellate(const TopoDS_Shape& shape, StepProduct& product) const {
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    if (box.IsVoid()) Fail(file_, "the product \"" + product.name + "\" has no extent");
    const double diagonal_mm = std::sqrt(box.SquareExtent());
    product.linear = tessellation_.linear.value_or(StepTessellation::kDefaultLinearFraction *
                                                   diagonal_mm * to_scene_);
    product.angular_deg = tessellation_.angular_deg.value_or(StepTessellation::kDefaultAngularDeg);
    BRepMesh_IncrementalMesh mesher(shape, product.linear / to_scene_, Standard_False,
                                    product.angular_deg * std::numbers::pi / 180.0, Standard_False);
    if (!mesher.IsDone()) Fail(file_, "OCCT could not tessellate the product \"" + product.name + "\"");

    MeshLoadStats& stats = product.mesh.stats;
    MeshCleaner cleaner(file_, 0);
    for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
      const TopoDS_Face& face = TopoDS::Face(e.Current());
      TopLoc_Location location;
      const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
      if (triangulation.IsNull())
        Fail(file_, "OCCT left a face of the product \"" + product.name + "\" untessellated");
      const gp_Trsf trsf = location.Transformation();
      std::vector<std::uint32_t> index(static_cast<std::size_t>(triangulation->NbNodes()) + 1);
      for (Standard_Integer n = 1; n <= triangulation->NbNodes(); ++n) {
        const gp_Pnt p = triangulation->Node(n).Transformed(trsf);
        index[static_cast<std::size_t>(n)] =
            cleaner.AddVertex(Eigen::Vector3d(p.X(), p.Y(), p.Z()) * to_scene_);
      }
      const bool reversed = face.Orientation() == TopAbs_REVERSED;
      for (Standard_Integer t = 1; t <= triangulation->NbTriangles(); ++t) {
        Standard_Integer a = 0, b = 0, c = 0;
        triangulation->Triangle(t).Get(a, b, c);
        if (reversed) std::swap(b, c);
        ++stats.faces_in_file;
        ++stats.triangles_read;
        cleaner.AddTriangle({index[static_cast<std::size_t>(a)], index[static_cast<std::size_t>(b)],
                             index[static_cast<std::size_t>(c)]},
                            stats);
      }
    }
    stats.triangles_kept = cleaner.TriangleCount();
    if (stats.triangles_kept == 0)
      Fail(file_, "the product \"" + product.name + "\" tessellates to no triangle");
    product.mesh.mesh = std::move(cleaner).Finish();
  }

  /// Product names, numbered "-1", "-2", ... where a product is placed more than once, made
  /// unique against every other name.
  void NameInstances() {
    std::map<std::size_t, std::size_t> placed, seen;
    for (const StepInstance& instance : out_.instances) ++placed[instance.product];
    std::map<std::string, int> used;
    for (StepInstance& instance : out_.instances) {
      const std::string& base = out_.products[instance.product].name;
      std::string name = base;
      if (placed[instance.product] > 1) name += "-" + std::to_string(++seen[instance.product]);
      // Two products of one name (or a name like "screw-1" given outright): number again.
      for (int k = 2; used.count(name); ++k) name = base + "-" + std::to_string(k);
      ++used[name];
      instance.name = name;
    }
  }

  std::filesystem::path file_;
  double to_scene_;
  StepTessellation tessellation_;
  Handle(XCAFDoc_ShapeTool) shapes_;
  Handle(XCAFDoc_ColorTool) colours_;
  std::map<std::string, std::size_t> product_index_;  // by label entry ("0:1:1:3")
  StepAssembly out_;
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

StepAssembly ReadHere(const std::filesystem::path& file, Units units,
                      const StepTessellation& tessellation) {
  CheckHeader(file);
  const double to_scene = 1e-3 / MetresPerUnit(units).value_or(1e-3);
  try {
    // OCCT's parser prints its syntax complaints on stdout; what is wrong is the InputError.
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
    Handle(TDocStd_Document) doc;
    app->NewDocument("MDTV-XCAF", doc);
    XCAFDoc_DocumentTool::SetLengthUnit(doc, 1.0, UnitsMethods_LengthUnit_Millimeter);
    std::string file_unit;
    if (IsIges(file)) {
      IGESCAFControl_Reader reader;
      reader.SetNameMode(Standard_True);
      reader.SetColorMode(Standard_True);
      if (reader.ReadFile(file.c_str()) != IFSelect_RetDone)
        Fail(file, "OCCT cannot read this IGES file (damaged, truncated or not IGES)");
      if (!reader.Transfer(doc)) Fail(file, "OCCT read the IGES file but transferred no shape");
      file_unit = "from the IGES global section";
    } else {
      STEPCAFControl_Reader reader;
      reader.SetNameMode(Standard_True);
      reader.SetColorMode(Standard_True);
      if (reader.ReadFile(file.c_str()) != IFSelect_RetDone)
        Fail(file, "OCCT cannot read this STEP file (damaged, truncated or not STEP)");
      if (reader.ChangeReader().NbRootsForTransfer() == 0)
        Fail(file, "the STEP file holds no product to transfer (truncated, or no geometry)");
      file_unit = FileLengthUnit(reader.ChangeReader());
      if (file_unit.empty()) Fail(file, "the STEP file declares no length unit");
      if (!reader.Transfer(doc)) Fail(file, "OCCT read the STEP file but transferred no shape");
    }
    double doc_unit_mm = 0.0;
    if (!XCAFDoc_DocumentTool::GetLengthUnit(doc, doc_unit_mm, UnitsMethods_LengthUnit_Millimeter) ||
        std::abs(doc_unit_mm - 1.0) > 1e-12)
      Fail(file, "OCCT did not convert the file to millimetres (document unit " +
                     std::to_string(doc_unit_mm) + " mm)");
    TreeReader tree(file, to_scene, tessellation, XCAFDoc_DocumentTool::ShapeTool(doc->Main()),
                    XCAFDoc_DocumentTool::ColorTool(doc->Main()));
    StepAssembly out = tree.Read();
    out.file_length_unit = file_unit;
    app->Close(doc);
    return out;
  } catch (const Standard_Failure& failure) {
    Fail(file, std::string("OCCT failed reading the file: ") + failure.GetMessageString());
  }
}

// --- The bytes across the pipe. -------------------------------------------------------

void PutSize(std::string& out, std::uint64_t n) { out.append(reinterpret_cast<const char*>(&n), sizeof n); }
void PutDouble(std::string& out, double x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); }
void PutString(std::string& out, const std::string& s) {
  PutSize(out, s.size());
  out += s;
}

class Bytes {
 public:
  explicit Bytes(const std::string& in) : in_(in) {}
  std::uint64_t Size() {
    std::uint64_t n = 0;
    Raw(&n, sizeof n);
    return n;
  }
  double Double() {
    double x = 0;
    Raw(&x, sizeof x);
    return x;
  }
  std::string String() {
    const std::uint64_t n = Size();
    if (in_.size() - at_ < n) throw std::runtime_error("step reader: truncated answer");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool Done() const { return at_ == in_.size(); }

 private:
  void Raw(void* data, std::size_t bytes) {
    if (in_.size() - at_ < bytes) throw std::runtime_error("step reader: truncated answer");
    std::memcpy(data, in_.data() + at_, bytes);
    at_ += bytes;
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

std::string Serialise(const StepAssembly& a) {
  std::string out;
  PutString(out, a.file_length_unit);
  PutSize(out, a.products.size());
  for (const StepProduct& p : a.products) {
    PutString(out, p.name);
    PutString(out, SerialiseMesh(p.mesh));
    PutDouble(out, p.linear);
    PutDouble(out, p.angular_deg);
    PutSize(out, p.solids);
    PutSize(out, p.colour ? 1 : 0);
    for (double c : p.colour.value_or(std::array<double, 3>{})) PutDouble(out, c);
  }
  PutSize(out, a.instances.size());
  for (const StepInstance& i : a.instances) {
    PutString(out, i.name);
    PutSize(out, i.product);
    const Pose& x = i.placement;
    for (double v : {x.position.x(), x.position.y(), x.position.z(), x.rotation.w(), x.rotation.x(),
                     x.rotation.y(), x.rotation.z()})
      PutDouble(out, v);
  }
  return out;
}

StepAssembly Deserialise(const std::string& bytes) {
  Bytes in(bytes);
  StepAssembly a;
  a.file_length_unit = in.String();
  a.products.resize(in.Size());
  for (StepProduct& p : a.products) {
    p.name = in.String();
    p.mesh = DeserialiseMesh(in.String());
    p.linear = in.Double();
    p.angular_deg = in.Double();
    p.solids = in.Size();
    const bool has_colour = in.Size() != 0;
    std::array<double, 3> c{};
    for (double& v : c) v = in.Double();
    if (has_colour) p.colour = c;
  }
  a.instances.resize(in.Size());
  for (StepInstance& i : a.instances) {
    i.name = in.String();
    i.product = in.Size();
    double v[7];
    for (double& x : v) x = in.Double();
    i.placement.position = Eigen::Vector3d(v[0], v[1], v[2]);
    i.placement.rotation = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
  }
  if (!in.Done()) throw std::runtime_error("step reader: answer longer than expected");
  return a;
}

/// Generous, as for assimp: only a stuck reader hits it (OCCT tessellates as it reads). A
/// finer angle than the default makes about (default / angle)^2 as many triangles on curved
/// faces, and the tessellation takes as much longer: the limit grows with it.
double ReadTimeLimit(const std::filesystem::path& file, const StepTessellation& tessellation) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  const double finer = tessellation.angular_deg ? StepTessellation::kDefaultAngularDeg / *tessellation.angular_deg : 1.0;
  return (60.0 + 4.0 * (ec ? 0.0 : static_cast<double>(bytes) / 1e6)) * std::max(1.0, finer * finer);
}

void CheckReadable(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) Fail(file, "cannot read CAD file: no such file");
  if (!std::filesystem::is_regular_file(status)) Fail(file, "cannot read CAD file: not a regular file");
}

}  // namespace

bool IsCadFile(const std::filesystem::path& file) {
  const std::string ext = Lower(file.extension().string());
  return ext == ".step" || ext == ".stp" || IsIges(file);
}

const StepAssembly& ReadStepAssembly(const std::filesystem::path& file, Units units,
                                     const StepTessellation& tessellation) {
  CheckReadable(file);
  if (tessellation.linear && !(*tessellation.linear > 0.0))
    Fail(file, "the linear tessellation tolerance must be positive");
  if (tessellation.angular_deg && !(*tessellation.angular_deg > 0.0 && *tessellation.angular_deg < 180.0))
    Fail(file, "the angular tessellation tolerance must be between 0 and 180 degrees");
  // One read per file, units and tessellation in a process: a scene's parts name one file.
  using Key = std::tuple<std::string, std::uintmax_t, std::filesystem::file_time_type, int,
                         std::optional<double>, std::optional<double>>;
  static std::map<Key, StepAssembly> cache;
  std::error_code ec;
  const Key key{std::filesystem::weakly_canonical(file, ec).string(), std::filesystem::file_size(file, ec),
                std::filesystem::last_write_time(file, ec), static_cast<int>(units), tessellation.linear,
                tessellation.angular_deg};
  if (const auto it = cache.find(key); it != cache.end()) return it->second;

  StepAssembly read;
  if (!ParserIsolationEnabled()) {
    read = ReadHere(file, units, tessellation);
  } else {
    const IsolatedOutcome outcome =
        RunIsolated([&] { return Serialise(ReadHere(file, units, tessellation)); }, ReadTimeLimit(file, tessellation));
    if (outcome.status != IsolatedOutcome::Status::kFinished) {
      const char* what = outcome.status == IsolatedOutcome::Status::kCrashed ? "crashed reading"
                                                                             : "did not finish reading";
      Fail(file, std::string("OCCT ") + what + " this CAD file (" + DescribeFailure(outcome) +
                     "): the file is damaged, or uses a part of the format OCCT cannot read");
    }
    read = Deserialise(outcome.result);
  }
  return cache.emplace(key, std::move(read)).first->second;
}

StepMesh LoadStepMesh(const std::filesystem::path& file, const std::optional<std::string>& product,
                      Units units, const StepTessellation& tessellation) {
  const StepAssembly& assembly = ReadStepAssembly(file, units, tessellation);
  StepMesh out;
  out.source.file = file;
  out.source.product = product;
  out.source.file_length_unit = assembly.file_length_unit;
  if (product) {
    std::vector<std::size_t> matches;
    for (std::size_t p = 0; p < assembly.products.size(); ++p)
      if (assembly.products[p].name == *product) matches.push_back(p);
    if (matches.empty())
      for (const StepInstance& instance : assembly.instances)
        if (instance.name == *product) matches.push_back(instance.product);
    if (matches.size() > 1)
      Fail(file, std::to_string(matches.size()) + " products are named \"" + *product +
                     "\": the selector must name one");
    if (matches.empty()) {
      std::string names;
      for (const StepProduct& p : assembly.products) names += (names.empty() ? "" : ", ") + p.name;
      Fail(file, "no product or instance is named \"" + *product + "\" (products: " + names + ")");
    }
    const StepProduct& selected = assembly.products[matches.front()];
    out.loaded = selected.mesh;
    out.source.linear = selected.linear;
    out.source.angular_deg = selected.angular_deg;
    return out;
  }
  for (const StepInstance& instance : assembly.instances) {
    const StepProduct& placed_product = assembly.products[instance.product];
    LoadedMesh placed = placed_product.mesh;
    for (Eigen::Vector3d& v : placed.mesh.vertices) v = instance.placement * v;
    out.loaded.mesh.Append(placed.mesh);
    out.loaded.stats += placed.stats;
    out.source.linear = std::max(out.source.linear, placed_product.linear);
    out.source.angular_deg = placed_product.angular_deg;
  }
  return out;
}

}  // namespace nudge
