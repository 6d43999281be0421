#include "lampyris/cad/step_writer.h"

#include <cstdio>
#include <filesystem>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <Geom_Parabola.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_LayerTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <numbers>

#include "occt_session.h"

namespace lampyris::cad {

namespace {

Quantity_Color toOcct(const Rgb8& c) {
  // sRGB: OCCT writes COLOUR_RGB in sRGB, so the file then holds c / 255 (see xcaf_tree.cpp).
  return Quantity_Color(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, Quantity_TOC_sRGB);
}

Status writeUnguarded(const std::string& path, const std::string& rootName, const std::vector<StepPartSpec>& parts) {
  detail::initOcctSession();
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  const Handle(XCAFDoc_ColorTool) colors = XCAFDoc_DocumentTool::ColorTool(doc->Main());
  const Handle(XCAFDoc_LayerTool) layers = XCAFDoc_DocumentTool::LayerTool(doc->Main());
  const TDF_Label root = shapes->NewShape();
  TDataStd_Name::Set(root, rootName.c_str());
  for (const StepPartSpec& part : parts) {
    const TDF_Label label = shapes->AddShape(part.shape, false);
    TDataStd_Name::Set(label, part.name.c_str());
    if (part.color) colors->SetColor(label, toOcct(*part.color), XCAFDoc_ColorSurf);
    if (part.layer) layers->SetLayer(label, part.layer->c_str());
    for (const StepFaceStyle& f : part.faces) {
      const TDF_Label sub = shapes->AddSubShape(label, f.face);
      if (sub.IsNull()) return makeError(path, 0, "face of part '" + part.name + "' is not a sub-shape of it");
      if (!f.name.empty()) TDataStd_Name::Set(sub, f.name.c_str());
      if (f.color) colors->SetColor(sub, toOcct(*f.color), XCAFDoc_ColorSurf);
      if (f.layer) layers->SetLayer(sub, f.layer->c_str());
    }
    const TDF_Label component = shapes->AddComponent(root, label, TopLoc_Location(part.placement));
    TDataStd_Name::Set(component, part.name.c_str());
  }
  shapes->UpdateAssemblies();
  STEPCAFControl_Writer writer;
  writer.SetColorMode(true);
  writer.SetNameMode(true);
  writer.SetLayerMode(true);
  if (!writer.Transfer(doc, STEPControl_AsIs))
    return makeError(path, 0, "OpenCASCADE could not translate the shapes to STEP");
  const std::string temporary = path + ".tmp";
  if (writer.Write(temporary.c_str()) != IFSelect_RetDone) {
    std::remove(temporary.c_str());
    return makeError(path, 0, "cannot write the STEP file");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) return makeError(path, 0, "cannot rename the written STEP file into place: " + ec.message());
  app->Close(doc);
  return {};
}

}  // namespace

Status writeStepAssembly(const std::string& path, const std::string& rootName, const std::vector<StepPartSpec>& parts) {
  return detail::guardOcct(path, "writing STEP", [&] { return writeUnguarded(path, rootName, parts); });
}

TopoDS_Face makeParaboloidFace(const gp_Ax2& frame, double focalMm, double rInnerMm, double rOuterMm) {
  // Geom_Parabola: Y^2 = 4 F X in the frame's (XDirection, YDirection), parameter Y = radius.
  Handle(Geom_Parabola) parabola = new Geom_Parabola(frame, focalMm);
  Handle(Geom_TrimmedCurve) meridian = new Geom_TrimmedCurve(parabola, rInnerMm, rOuterMm);
  Handle(Geom_SurfaceOfRevolution) surface =
      new Geom_SurfaceOfRevolution(meridian, gp_Ax1(frame.Location(), frame.XDirection()));
  return BRepBuilderAPI_MakeFace(surface, 0, 2 * std::numbers::pi, rInnerMm, rOuterMm, 1e-7).Face();
}

Status writeParaboloidReflectorStep(const std::string& path, double focalMm, double apertureRadiusMm) {
  if (!(focalMm > 0) || !(apertureRadiusMm > 0))
    return makeError(path, 0,
                     "paraboloid focal length and aperture radius must be positive, found " + std::to_string(focalMm) +
                         " and " + std::to_string(apertureRadiusMm));
  return detail::guardOcct(path, "building the paraboloid", [&]() -> Status {
    const gp_Ax2 frame(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(0, -1, 0));  // opening along -y
    StepPartSpec part;
    part.name = "Paraboloid";
    part.shape = makeParaboloidFace(frame, focalMm, 0.0, apertureRadiusMm);
    part.color = Rgb8{200, 200, 200};
    part.layer = "REFLECTOR";
    return writeStepAssembly(path, "ParaboloidReflector", {part});
  });
}

}  // namespace lampyris::cad
