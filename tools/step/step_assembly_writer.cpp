// STEP output through OpenCASCADE's XDE writer (see tools/step/step_assembly_writer.h).
//
// The document holds one assembly label named after the assembly, one shape label per
// product (named, coloured) and one component per instance with its location; the
// document's unit is mm and `write.step.unit` the file's, so the writer scales every length
// (OCCT writes the unit into the file's representation contexts). The header's time stamp
// and names are replaced after the transfer: OCCT writes the clock time there otherwise.
//
// Colours: OCCT 7.6's writer keeps one presentation (a MECHANICAL_DESIGN_GEOMETRIC_
// PRESENTATION_REPRESENTATION with its styled items and colours) per coloured product in
// a map keyed by shape, and appends them to the model in that map's order, which follows
// memory addresses: the same assembly gave differently ordered files from run to run. So
// after the transfer the presentations, each with the entities added after it, are put in
// the order of the representation context they style (a number fixed by the product tree,
// which the writer transfers in order), before the file is written.

#include "tools/step/step_assembly_writer.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <IGESControl_Controller.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_StepModelType.hxx>
#include <STEPControl_Writer.hxx>
#include <Interface_Protocol.hxx>
#include <StepData_StepModel.hxx>
#include <StepRepr_HArray1OfRepresentationItem.hxx>
#include <StepRepr_RepresentationContext.hxx>
#include <StepVisual_MechanicalDesignGeometricPresentationRepresentation.hxx>
#include <StepVisual_StyledItem.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Shape.hxx>
#include <UnitsMethods_LengthUnit.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax2.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>

namespace nudge::step {
namespace {

gp_Pnt Point(const Eigen::Vector3d& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

TopoDS_Shape Make(const Primitive& primitive) {
  if (const Box* box = std::get_if<Box>(&primitive))
    return BRepPrimAPI_MakeBox(Point(box->min), Point(box->max)).Shape();
  if (const Sphere* s = std::get_if<Sphere>(&primitive)) return BRepPrimAPI_MakeSphere(Point(s->centre), s->radius).Shape();
  if (const Torus* t = std::get_if<Torus>(&primitive)) {
    const gp_Ax2 axis(Point(t->centre), gp_Dir(t->axis.x(), t->axis.y(), t->axis.z()));
    return BRepPrimAPI_MakeTorus(axis, t->major, t->minor).Shape();
  }
  const Cylinder& c = std::get<Cylinder>(primitive);
  const gp_Ax2 axis(Point(c.base), gp_Dir(c.axis.x(), c.axis.y(), c.axis.z()));
  return BRepPrimAPI_MakeCylinder(axis, c.radius, c.length).Shape();
}

TopoDS_Shape Build(const ProductSpec& product) {
  if (product.add.empty()) throw std::runtime_error("product " + product.name + " has no solid");
  TopoDS_Shape shape = Make(product.add.front());
  for (std::size_t i = 1; i < product.add.size(); ++i) {
    BRepAlgoAPI_Fuse fuse(shape, Make(product.add[i]));
    if (!fuse.IsDone()) throw std::runtime_error("cannot fuse the solids of " + product.name);
    shape = fuse.Shape();
  }
  for (const Primitive& hole : product.cut) {
    BRepAlgoAPI_Cut cut(shape, Make(hole));
    if (!cut.IsDone()) throw std::runtime_error("cannot cut the solid of " + product.name);
    shape = cut.Shape();
  }
  return shape;
}

TopLoc_Location Location(const Pose& pose) {
  gp_Trsf trsf;
  const Eigen::Quaterniond& q = pose.rotation;
  trsf.SetTransformation(gp_Quaternion(q.x(), q.y(), q.z(), q.w()),
                         gp_Vec(pose.position.x(), pose.position.y(), pose.position.z()));
  return TopLoc_Location(trsf);
}

const char* UnitName(StepUnit unit) {
  switch (unit) {
    case StepUnit::kMillimetre: return "MM";
    case StepUnit::kInch: return "INCH";
    case StepUnit::kMetre: return "M";
  }
  return "MM";
}

/// Puts the colour presentations at the model's end in a fixed order (see the top): the
/// model is rebuilt with everything before the first presentation as it was, then each
/// presentation in that order added with what it refers to, as the writer adds them. That
/// must give back every entity (the presentations were the model's tail).
void OrderPresentations(const Handle(StepData_StepModel)& model) {
  using Presentation = StepVisual_MechanicalDesignGeometricPresentationRepresentation;
  const Standard_Integer n = model->NbEntities();
  std::vector<Standard_Integer> at;
  for (Standard_Integer i = 1; i <= n; ++i)
    if (model->Value(i)->IsKind(STANDARD_TYPE(Presentation))) at.push_back(i);
  if (at.size() < 2) return;
  // By the context styled, then by the first item styled: both in the product tree's part.
  std::vector<std::pair<std::pair<Standard_Integer, Standard_Integer>, Handle(Presentation)>> sorted;
  for (const Standard_Integer i : at) {
    const Handle(Presentation) p = Handle(Presentation)::DownCast(model->Value(i));
    Standard_Integer item = 0;
    if (p->NbItems() > 0)
      if (const Handle(StepVisual_StyledItem) styled = Handle(StepVisual_StyledItem)::DownCast(p->Items()->Value(1));
          !styled.IsNull())
        item = model->Number(styled->Item());
    const Standard_Integer context = model->Number(p->ContextOfItems());
    if (context >= at.front() || item >= at.front())
      throw std::runtime_error("OCCT's colour presentations style entities after them: cannot order them");
    sorted.emplace_back(std::make_pair(context, item), p);
  }
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Handle(Standard_Transient)> before;
  for (Standard_Integer i = 1; i < at.front(); ++i) before.push_back(model->Value(i));
  const Handle(Interface_Protocol) protocol = model->Protocol();
  if (protocol.IsNull()) throw std::runtime_error("OCCT's STEP model has no protocol: cannot order its colours");
  model->ClearEntities();
  for (const Handle(Standard_Transient)& entity : before) model->AddEntity(entity);
  for (const auto& [key, p] : sorted) model->AddWithRefs(p, protocol);
  if (model->NbEntities() != n)
    throw std::runtime_error("reordering OCCT's colour presentations changed the entity count");
}

/// The XCAF document of `assembly`, in mm.
Handle(TDocStd_Document) BuildDocument(const AssemblySpec& assembly) {
    Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
    Handle(TDocStd_Document) doc;
    app->NewDocument("MDTV-XCAF", doc);
    XCAFDoc_DocumentTool::SetLengthUnit(doc, 1.0, UnitsMethods_LengthUnit_Millimeter);
    Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());

    std::vector<TDF_Label> products;
    for (const ProductSpec& product : assembly.products) {
      const TDF_Label label = shapes->AddShape(Build(product), Standard_False);
      TDataStd_Name::Set(label, product.name.c_str());
      if (product.colour) {
        const auto& c = *product.colour;
        colours->SetColor(label, Quantity_Color(c[0], c[1], c[2], Quantity_TOC_sRGB), XCAFDoc_ColorSurf);
      }
      products.push_back(label);
    }
    const TDF_Label root = shapes->NewShape();
    TDataStd_Name::Set(root, assembly.name.c_str());
    for (const InstanceSpec& instance : assembly.instances) {
      const TDF_Label component =
          shapes->AddComponent(root, products.at(instance.product), Location(instance.placement));
      TDataStd_Name::Set(component, assembly.products[instance.product].name.c_str());
    }
    shapes->UpdateAssemblies();
    return doc;
}

}  // namespace

void WriteStepAssembly(const AssemblySpec& assembly, const std::filesystem::path& file, StepUnit unit) {
  try {
    Handle(TDocStd_Document) doc = BuildDocument(assembly);
    // OCCT's writer prints its transfer statistics on stdout otherwise.
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    // The parameters first: a writer reads them when it is made (set after, they would take
    // effect for the next file written).
    STEPControl_Controller::Init();
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    Interface_Static::SetCVal("write.step.unit", UnitName(unit));
    STEPCAFControl_Writer writer;
    writer.SetNameMode(Standard_True);
    writer.SetColorMode(Standard_True);
    if (!writer.Transfer(doc, STEPControl_AsIs))
      throw std::runtime_error("OCCT could not transfer the assembly to STEP");
    OrderPresentations(writer.ChangeWriter().Model());
    APIHeaderSection_MakeHeader header(writer.ChangeWriter().Model());
    header.SetName(new TCollection_HAsciiString(file.filename().string().c_str()));
    header.SetTimeStamp(new TCollection_HAsciiString("2026-01-01T00:00:00"));
    header.SetAuthorValue(1, new TCollection_HAsciiString("nudge"));
    header.SetOrganizationValue(1, new TCollection_HAsciiString("nudge"));
    header.SetOriginatingSystem(new TCollection_HAsciiString("nudge tools/step"));
    header.SetPreprocessorVersion(new TCollection_HAsciiString("OpenCASCADE"));
    if (writer.Write(file.c_str()) != IFSelect_RetDone)
      throw std::runtime_error("OCCT could not write " + file.string());
    XCAFApp_Application::GetApplication()->Close(doc);
  } catch (const Standard_Failure& failure) {
    throw std::runtime_error(std::string("OCCT failed writing STEP: ") + failure.GetMessageString());
  }
}

void WriteIgesAssembly(const AssemblySpec& assembly, const std::filesystem::path& file, StepUnit unit) {
  try {
    Handle(TDocStd_Document) doc = BuildDocument(assembly);
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    IGESControl_Controller::Init();
    Interface_Static::SetCVal("write.iges.unit", UnitName(unit));
    Interface_Static::SetIVal("write.iges.brep.mode", 1);  // solids as BRep entities (186)
    IGESCAFControl_Writer writer;
    writer.SetNameMode(Standard_True);
    writer.SetColorMode(Standard_True);
    if (!writer.Transfer(doc)) throw std::runtime_error("OCCT could not transfer the assembly to IGES");
    if (!writer.Write(file.c_str())) throw std::runtime_error("OCCT could not write " + file.string());
    XCAFApp_Application::GetApplication()->Close(doc);
  } catch (const Standard_Failure& failure) {
    throw std::runtime_error(std::string("OCCT failed writing IGES: ") + failure.GetMessageString());
  }
}

}  // namespace nudge::step
