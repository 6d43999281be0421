#include "xcaf_tree.h"

#include <cmath>
#include <filesystem>

#include <IFSelect_ReturnStatus.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_ExternFile.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <StepShape_Face.hxx>
#include <TColStd_HSequenceOfExtendedString.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDF_ChildIterator.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_TShape.hxx>
#include <TransferBRep.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_LayerTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>
#include <unordered_map>

#include "occt_session.h"

namespace lampyris::cad::detail {

namespace {

// An instance name worth showing in a path: not empty, not a bare number (OCCT writes NAUO ids
// "1", "2" ...), not OCCT's placeholder for an unnamed label ("=>[0:1:1:4]").
bool meaningfulInstanceName(const std::string& s) {
  if (s.empty() || s.rfind("=>[", 0) == 0) return false;
  return s.find_first_not_of("0123456789") != std::string::npos;
}

std::string labelName(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  return TCollection_AsciiString(name->Get()).ToCString();  // UTF-8
}

uint8_t toByte(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// The file's own numbers: OCCT 7.6 reads COLOUR_RGB as sRGB and stores linear RGB, so asking
// for Quantity_TOC_sRGB gives back what the file says (what a CAD user calls #RRGGBB).
std::optional<Rgb8> labelColor(const Handle(XCAFDoc_ColorTool) & tool, const TDF_Label& label) {
  Quantity_Color c;
  if (!tool->GetColor(label, XCAFDoc_ColorSurf, c) && !tool->GetColor(label, XCAFDoc_ColorGen, c)) return std::nullopt;
  double r = 0, g = 0, b = 0;
  c.Values(r, g, b, Quantity_TOC_sRGB);
  return Rgb8{toByte(r), toByte(g), toByte(b)};
}

std::optional<std::string> labelLayer(const Handle(XCAFDoc_LayerTool) & tool, const TDF_Label& label) {
  Handle(TColStd_HSequenceOfExtendedString) layers = tool->GetLayers(label);
  if (layers.IsNull() || layers->IsEmpty()) return std::nullopt;
  return std::string(TCollection_AsciiString(layers->Value(1)).ToCString());
}

// Face names as the file writes them (FACE_SURFACE / ADVANCED_FACE 'name'), keyed by the
// face's TShape, from the reader's entity-to-shape map.
using FaceNames = std::unordered_map<const TopoDS_TShape*, std::string>;

FaceNames faceNamesFromTransfer(STEPCAFControl_Reader& reader) {
  FaceNames names;
  const Handle(XSControl_WorkSession)& session = reader.ChangeReader().WS();
  const Handle(Interface_InterfaceModel) model = session->Model();
  const Handle(Transfer_TransientProcess) process = session->TransferReader()->TransientProcess();
  if (model.IsNull() || process.IsNull()) return names;
  for (int i = 1; i <= model->NbEntities(); ++i) {
    const Handle(StepShape_Face) face = Handle(StepShape_Face)::DownCast(model->Value(i));
    if (face.IsNull() || face->Name().IsNull() || face->Name()->IsEmpty()) continue;
    const TopoDS_Shape shape = TransferBRep::ShapeResult(process, face);
    if (!shape.IsNull()) names[shape.TShape().get()] = face->Name()->ToCString();
  }
  return names;
}

struct Walker {
  Handle(XCAFDoc_ShapeTool) shapes;
  Handle(XCAFDoc_ColorTool) colors;
  Handle(XCAFDoc_LayerTool) layers;
  XcafContent* out = nullptr;
  FaceNames faceNames;

  // `instance` is the component label placing `product` (null for a free shape).
  void visit(const TDF_Label& product, const TDF_Label& instance, const TopLoc_Location& placement,
             const std::string& parentPath, CadAttributes inherited) {
    std::string name = labelName(product);
    std::string instanceName = instance.IsNull() ? "" : labelName(instance);
    if (!meaningfulInstanceName(instanceName)) instanceName.clear();
    const std::string step = !instanceName.empty() ? instanceName : (!name.empty() ? name : "unnamed");
    const std::string path = parentPath.empty() ? step : parentPath + "/" + step;
    if ((!instance.IsNull() && !colors->IsVisible(instance)) || !colors->IsVisible(product)) {
      out->warnings.push_back("part '" + path + "' is hidden in the CAD; skipped");
      return;
    }
    // Colour and layer: the instance's own, else the product's, else the parent's.
    CadAttributes own = inherited;
    if (auto c = labelColor(colors, product)) own.color = c;
    if (auto l = labelLayer(layers, product)) own.layer = l;
    if (!instance.IsNull()) {
      if (auto c = labelColor(colors, instance)) own.color = c;
      if (auto l = labelLayer(layers, instance)) own.layer = l;
    }
    if (XCAFDoc_ShapeTool::IsAssembly(product)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(product, components);
      for (int i = 1; i <= components.Length(); ++i) {
        const TDF_Label& component = components.Value(i);
        TDF_Label referred;
        if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred)) continue;
        visit(referred, component, placement * XCAFDoc_ShapeTool::GetLocation(component), path, own);
      }
      return;
    }
    addLeaf(product, placement, path, name.empty() ? step : name, own);
  }

  void addLeaf(const TDF_Label& product, const TopLoc_Location& placement, const std::string& path,
               const std::string& name, const CadAttributes& attributes) {
    ShapeLeaf leaf;
    leaf.name = name;
    leaf.path = path;
    leaf.color = attributes.color;
    leaf.layer = attributes.layer;
    leaf.shape = XCAFDoc_ShapeTool::GetShape(product);
    leaf.placement = placement;
    if (leaf.shape.IsNull()) return;
    TopExp::MapShapes(leaf.shape, TopAbs_FACE, leaf.faces);
    leaf.faceAttributes.assign(static_cast<size_t>(leaf.faces.Extent()), CadAttributes{});
    for (int i = 1; i <= leaf.faces.Extent(); ++i) {
      auto it = faceNames.find(leaf.faces(i).TShape().get());
      if (it != faceNames.end()) leaf.faceAttributes[size_t(i - 1)].name = it->second;
    }
    applySubShapeAttributes(product, leaf);
    out->leaves.push_back(std::move(leaf));
  }

  // Sub-shape labels (solids, shells, faces) carry names, colours and layers; the smaller the
  // sub-shape, the more specific, so faces are applied last.
  void applySubShapeAttributes(const TDF_Label& product, ShapeLeaf& leaf) {
    TDF_LabelSequence subs;
    XCAFDoc_ShapeTool::GetSubShapes(product, subs);
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 1; i <= subs.Length(); ++i) {
        const TDF_Label& sub = subs.Value(i);
        const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(sub);
        if (shape.IsNull() || (shape.ShapeType() == TopAbs_FACE) != (pass == 1)) continue;
        const auto color = labelColor(colors, sub);
        const auto layer = labelLayer(layers, sub);
        const std::string name = pass == 1 ? labelName(sub) : "";
        for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
          const int index = leaf.faces.FindIndex(f.Current());
          if (index == 0) continue;
          CadAttributes& a = leaf.faceAttributes[static_cast<size_t>(index - 1)];
          if (color) a.color = color;
          if (layer) a.layer = layer;
          if (!name.empty()) a.name = name;
        }
      }
    }
  }
};

std::string fileLengthUnit(STEPCAFControl_Reader& reader) {
  TColStd_SequenceOfAsciiString lengths, angles, solidAngles;
  reader.ChangeReader().FileUnits(lengths, angles, solidAngles);
  std::string all;  // each representation context may declare its own unit
  for (int i = 1; i <= lengths.Length(); ++i) {
    const std::string u = lengths.Value(i).ToCString();
    if (("," + all + ",").find("," + u + ",") == std::string::npos) all += (all.empty() ? "" : ",") + u;
  }
  return all;
}

Result<XcafContent> readXcafUnguarded(const std::string& path) {
  initOcctSession();
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  XCAFDoc_DocumentTool::SetLengthUnit(doc, 0.001);  // shapes in millimetres
  STEPCAFControl_Reader reader;
  reader.SetColorMode(true);
  reader.SetNameMode(true);
  reader.SetLayerMode(true);
  // Absolute, so OpenCASCADE finds the files of a multi-file assembly next to this one.
  const std::string absolute = std::filesystem::absolute(path).string();
  const IFSelect_ReturnStatus status = reader.ReadFile(absolute.c_str());
  if (status != IFSelect_RetDone)
    return makeError(path, 0, "OpenCASCADE could not read the STEP data (status " + std::to_string(int(status)) + ")");
  XcafContent content;
  content.sourceUnit = fileLengthUnit(reader);
  if (reader.ChangeReader().NbRootsForTransfer() == 0)
    return makeError(path, 0, "found no product or shape to transfer, expected STEP AP203/AP214/AP242 geometry");
  if (!reader.Transfer(doc)) return makeError(path, 0, "OpenCASCADE could not translate the STEP entities into shapes");
  double metresPerUnit = 0.001;
  if (XCAFDoc_DocumentTool::GetLengthUnit(doc, metresPerUnit) && metresPerUnit > 0)
    content.mmPerShapeUnit = metresPerUnit * 1000.0;
  for (NCollection_DataMap<TCollection_AsciiString, Handle(STEPCAFControl_ExternFile)>::Iterator it(
           reader.ExternFiles());
       it.More(); it.Next()) {
    content.externalFiles.emplace_back(it.Key().ToCString());
  }
  Walker walker{XCAFDoc_DocumentTool::ShapeTool(doc->Main()), XCAFDoc_DocumentTool::ColorTool(doc->Main()),
                XCAFDoc_DocumentTool::LayerTool(doc->Main()), &content, faceNamesFromTransfer(reader)};
  TDF_LabelSequence roots;
  walker.shapes->GetFreeShapes(roots);
  for (int i = 1; i <= roots.Length(); ++i) walker.visit(roots.Value(i), TDF_Label(), TopLoc_Location(), "", {});
  app->Close(doc);
  return content;
}

}  // namespace

Result<XcafContent> readXcaf(const std::string& path) {
  return guardOcct(path, "reading STEP", [&] { return readXcafUnguarded(path); });
}

}  // namespace lampyris::cad::detail
