#pragma once
// Writing STEP (AP214) with OpenCASCADE: an assembly of named, coloured, layered parts with
// placements and named / coloured faces, as a CAD export would write it; and the shapes the
// sample lamp and the studies need. This header exposes OpenCASCADE types: it is for tools and
// tests, not for the scene loader.
#include <optional>
#include <string>
#include <vector>

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include "lampyris/cad/model.h"
#include "lampyris/core/error.h"

namespace lampyris::cad {

struct StepFaceStyle {
  TopoDS_Face face;  // a face of the part's shape, in the part's frame
  std::string name;
  std::optional<Rgb8> color;
  std::optional<std::string> layer;
};

struct StepPartSpec {
  std::string name;
  TopoDS_Shape shape;  // in the part's own frame
  std::optional<Rgb8> color;
  std::optional<std::string> layer;
  gp_Trsf placement;  // part frame to assembly frame
  std::vector<StepFaceStyle> faces;
};

// Writes `parts` as components of one assembly called `rootName`, whole or not at all.
Status writeStepAssembly(const std::string& path, const std::string& rootName, const std::vector<StepPartSpec>& parts);

// The paraboloid of revolution with its vertex at frame.Location(), opening along
// frame.XDirection(), focal length `focalMm` (focus at vertex + focal * XDirection), between
// the radii rInner and rOuter from the axis (rInner = 0: from the vertex). Exact surface
// (a parabola revolved), so its normals are analytic.
TopoDS_Face makeParaboloidFace(const gp_Ax2& frame, double focalMm, double rInnerMm, double rOuterMm);

// A STEP file holding one paraboloid reflector ("Paraboloid", #C8C8C8, layer REFLECTOR): vertex
// at the origin, opening along −y, focus at (0, −focal, 0), from the vertex to the aperture
// radius. For the paraboloid far-field study (tests/bench/paraboloid_study) and the tests.
Status writeParaboloidReflectorStep(const std::string& path, double focalMm, double apertureRadiusMm);

}  // namespace lampyris::cad
