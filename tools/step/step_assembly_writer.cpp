// STEP output through OpenCASCADE's XDE writer (see tools/step/step_assembly_writer.h).
//
// The document holds one assembly label named after the assembly, one shape label per
// product (named, coloured) and one component per instance with its location; the
// document's unit is mm and `write.step.unit` the file's, so the writer scales every length
// (OCCT writes the unit into the file's representation contexts). The header's time stamp
// and names are replaced after the transfer: OCCT writes the clock time there otherwise.

#include "tools/step/step_assembly_writer.h"

#include <stdexcept>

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
