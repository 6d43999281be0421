#pragma once
// Optics generated from what they must do (DESIGN.md §8, docs/design.md): a faceted reflector
// around a source, a pillow lens, a light guide with prisms. Each is built as an OpenCASCADE
// B-rep, checked with BRepCheck_Analyzer (lenses and guides also as closed solids), and then
// either tessellated through the same path as a STEP part (exact normals, weld, checks) or
// written to STEP. Every length is in millimetres, every point and direction in the scene's
// frame; angles in degrees. The specs carry no OpenCASCADE type: the scene loader fills them.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "lampyris/cad/import.h"
#include "lampyris/cad/model.h"
#include "lampyris/core/error.h"
#include "lampyris/core/vec.h"

namespace lampyris::cad {

struct AnglePair {
  double h = 0, v = 0;  // degrees: horizontal (toward `right`), vertical (toward `up`)
};

// Facets on the paraboloid with its focus at `focus` and its axis along `axis` (the direction
// the reflected light leaves), z = r²/(4f) − f from the focus. The aperture, seen along the
// axis, is cut into columns (along right = up × axis) and rows (along up). Each facet reflects
// a point source at the focus into its full spread (H × V) about its aim. Facets are listed
// row by row from the top row (+up), each row from −right to +right, like image pixels.
// Neighbouring facets that do not meet are joined by walls. The result is a shell.
struct ReflectorSpec {
  Vec3d focus;                                       // mm: the source's emitter centre
  Vec3d axis{0, 0, 1};                               // unit: the source's axis
  Vec3d up{0, 1, 0};                                 // unit, across the axis: the source's up
  double focalMm = 0;                                // > 0
  double apertureWidthMm = 0, apertureHeightMm = 0;  // a rectangle across the axis, or
  double apertureRadiusMm = 0;                       // when > 0, a disk of this radius
  int columns = 1, rows = 1;
  std::vector<AnglePair> spreadDeg;  // one for every facet, or columns·rows
  std::vector<AnglePair> aimDeg;     // one for every facet, or columns·rows
};

// A plate with pillows on one face. `center` is the centre of the plate's inner face (the side
// toward the sources), `normal` points away from the sources through the plate, `up` lies in
// the plate. The plate is `thicknessMm` thick at the pillows' lowest points; pillows sit on
// the inner face (bulging toward −normal) or the outer one (toward +normal), a grid of
// pitch H × V centred on `center`. Each pillow spreads collimated light along `normal` into
// its full H × V spread (far-field angles), for a material of index `ior`. A closed solid.
struct PillowLensSpec {
  Vec3d center;
  Vec3d normal{0, 0, 1};
  Vec3d up{0, 1, 0};
  double widthMm = 0, heightMm = 0;  // along right = up × normal, along up
  double thicknessMm = 0;
  double pitchHMm = 0, pitchVMm = 0;
  AnglePair spreadDeg;
  bool innerFace = true;
  double ior = 1.49;
};

// Prisms cut into the guide along one side, every `pitchMm` along the curve, their faces at
// `angleDeg` to the guide's axis. Depths: one value (all alike), control depths spread evenly
// from the first prism to the last and linear between them (two: a ramp; one per prism), or
// designed (`uniform`, with at most one depth: the last prism's) so that every prism sends out the
// same flux, from a flux model of the guide (its absorption, the prisms' capture).
struct PrismSpec {
  double pitchMm = 0;
  double angleDeg = 45;
  Vec3d side{0, 0, -1};  // the side of the guide the prisms are cut into (across the curve)
  std::vector<double> depthMm;
  bool uniform = false;
};

// A round rod of `diameterMm` swept along a smooth curve through `pathMm` (a straight rod for
// two points), flat faces at both ends (the input face at the first point). A closed solid.
struct LightGuideSpec {
  std::vector<Vec3d> pathMm;
  double diameterMm = 0;
  std::optional<PrismSpec> prisms;
  double ior = 1.49;           // for the uniform flux model
  double absorptionPerMm = 0;  // of the material, for the uniform flux model
};

using GeneratorSpec = std::variant<ReflectorSpec, PillowLensSpec, LightGuideSpec>;

struct GeneratedPartSpec {
  std::string name;
  GeneratorSpec spec;
  std::optional<Rgb8> color;  // written to STEP; the part's colour
  std::optional<std::string> layer;
};

// "reflector", "pillow_lens" or "light_guide".
std::string kindOf(const GeneratorSpec& spec);

// Builds the shape and tessellates it as importStep would a STEP part of it (one cad::Part, its
// faces named "<name>/<face kind> <n>"). Errors name the part and what is wrong with the spec or
// the shape (BRepCheck_Analyzer's findings).
Result<Part> tessellateGenerated(const GeneratedPartSpec& part, const TessellationSettings& tessellation);

// Writes the part as a STEP assembly of one component (name, colour, layer), whole or not at all.
Status writeGeneratedStep(const std::string& path, const GeneratedPartSpec& part);

}  // namespace lampyris::cad
