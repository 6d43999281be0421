#pragma once
// What a STEP import yields: parts as triangle meshes in scene units, with the CAD's names,
// colours, layers, exact surface normals, and the result of the mesh checks.
//
// Conventions
// - `positions` and `normals` are per vertex; `triangles` index them and are wound so the
//   geometric normal (p1-p0)x(p2-p0) agrees with `normals` (the face's outward side as the CAD
//   orients it).
// - A vertex belongs to one CAD face, or to several that meet smoothly (equal normals). Where
//   faces meet at a crease, each face keeps its own vertex (its own exact normal) but the copies
//   carry bit-identical positions, so the surface is watertight for a ray caster, and `weld`
//   maps every copy to one representative: triangles mapped through `weld` are the part's
//   topology, on which the checks run.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/core/vec.h"

namespace lampyris::cad {

using Rgb8 = std::array<uint8_t, 3>;

// "#RRGGBB".
std::string toHex(const Rgb8& c);

struct Face {                                     // one CAD face: the unit the scene's `assign` rules match
  std::string name;                               // face name if the CAD has one, else ""
  std::optional<Rgb8> color;                      // face colour, else part colour, else none
  std::optional<std::string> layer;               // face layer, else part layer, else none
  uint32_t firstTriangle = 0, triangleCount = 0;  // range in the part's triangle list
  // Largest distance (scene units) from the face's triangle vertices and edge midpoints to its
  // exact surface; measured only with ImportOptions::measureDeviation, else negative.
  double maxDeviation = -1;
};

struct MeshChecks {
  int freeEdges = 0;               // edges used by one triangle (boundary)
  int nonManifoldEdges = 0;        // edges used by three or more triangles
  int inconsistentlyOriented = 0;  // edges used twice in the same direction
  int degenerate = 0;              // triangles with a repeated vertex or zero area
  int duplicate = 0;               // triangles on the same three vertices as an earlier one
  [[nodiscard]] std::string toString() const;
};

struct Part {
  std::string name;  // product / shape name
  std::string path;  // assembly path, "RearLamp/Reflector"
  std::optional<Rgb8> color;
  std::optional<std::string> layer;
  std::vector<Vec3d> positions;  // scene units, placement applied
  std::vector<Vec3d> normals;    // per vertex, exact CAD normals, unit, oriented by the face
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint32_t> weld;  // per vertex: representative of its coincident copies
  std::vector<Face> faces;
  bool isSolid = false;  // came from a SOLID (or a closed shell)
  using Checks = MeshChecks;
  Checks checks;
  [[nodiscard]] bool closed() const;  // watertight and consistently oriented
  [[nodiscard]] Bounds3d bounds() const;
};

// How many faces of a part, and how many of its triangles, carry one colour or one layer as
// the scene's `assign` rules see them (each Face's colour / layer: its own, else its part's).
struct FaceAttributeCount {
  std::optional<std::string> value;  // "#RRGGBB" or the layer name; nullopt: none
  size_t faces = 0, triangles = 0;
};

// One entry per distinct colour (layer) in the order the faces first show it.
std::vector<FaceAttributeCount> faceColors(const Part& part);
std::vector<FaceAttributeCount> faceLayers(const Part& part);

// What `lampyris import` reports as the part's colour (layer): the part's own; else the one
// every face carries (a CAD writer may put a single-face part's colour on the face); else none.
std::optional<std::string> reportedColor(const Part& part);
std::optional<std::string> reportedLayer(const Part& part);

struct Model {
  std::vector<Part> parts;
  std::string sourceUnit;  // length unit(s) the file declares ("millimetre", "INCH,CENTI METRE", ...)
  std::vector<std::string> warnings;
  std::vector<std::string> externalFiles;  // other STEP files this one references, as written
  bool fromCache = false;
};

}  // namespace lampyris::cad
