#pragma once
// Reads a STEP file into an XCAF document and flattens its assembly tree into leaves: one per
// placed instance of a simple shape, with the product name, assembly path, placement, colours,
// layers, and per-face names / colours / layers from the sub-shape labels.
#include <optional>
#include <string>
#include <vector>

#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>

#include "lampyris/cad/model.h"
#include "lampyris/core/error.h"

namespace lampyris::cad::detail {

struct CadAttributes {
  std::string name;
  std::optional<Rgb8> color;
  std::optional<std::string> layer;
};

struct ShapeLeaf {
  std::string name, path;
  std::optional<Rgb8> color;
  std::optional<std::string> layer;
  TopoDS_Shape shape;                         // in the product's own frame (instances share its mesh)
  TopLoc_Location placement;                  // product frame to the root frame
  TopTools_IndexedMapOfShape faces;           // the product's faces, in product frame
  std::vector<CadAttributes> faceAttributes;  // parallel to `faces` (index i+1 in the map)
};

struct XcafContent {
  std::vector<ShapeLeaf> leaves;
  std::string sourceUnit;       // the file's length unit names ("MM", "INCH,CM"), "" if none
  double mmPerShapeUnit = 1.0;  // scale from the shapes' length unit to millimetres
  std::vector<std::string> warnings;
  std::vector<std::string> externalFiles;  // files referenced by this one (multi-file assemblies)
};

Result<XcafContent> readXcaf(const std::string& path);

}  // namespace lampyris::cad::detail
