#pragma once
// STEP (AP203 / AP214 / AP242) import through OpenCASCADE's XCAF reader.
//
// importStep reads the assembly tree with its placements, part and face names, colours and
// layers, converts lengths to scene units, meshes every face with BRepMesh at the given chordal
// and angular tolerances, takes each vertex normal from the exact surface at its (u,v), and
// runs the mesh checks on every part. Parts whose faces do not join (free edges) are sewn
// (BRepBuilderAPI_Sewing) and kept sewn when that leaves fewer free edges. Parts the CAD marks
// invisible are skipped with a warning.
//
// Errors: a missing or unreadable file, a file that is not ISO 10303-21 text (each structural
// problem has its own message), a file OpenCASCADE cannot translate, a file with no faces.
// OpenCASCADE exceptions never leave this library.
#include <string>

#include "lampyris/cad/model.h"
#include "lampyris/core/error.h"

namespace lampyris::cad {

struct TessellationSettings {
  double chordalMm = 0.01;  // largest distance from the mesh to the surface, millimetres
  double angularDeg = 5;    // largest angle between adjacent triangle normals, degrees
  [[nodiscard]] Status validate() const;
};

struct ImportOptions {
  TessellationSettings tessellation;
  double unitScale = 1.0;  // millimetres to scene units (1 for mm, 0.001 for m)
  bool useCache = true;
  std::string cacheDir;           // "" = $XDG_CACHE_HOME/lampyris, else ~/.cache/lampyris
  bool measureDeviation = false;  // fill Face::maxDeviation (slow; never from the cache)
  [[nodiscard]] Status validate() const;
};

Result<Model> importStep(const std::string& path, const ImportOptions& options);

// Makes a part closed if it can (welding coincident vertices, dropping degenerate and duplicate
// triangles, orienting every triangle consistently and outward); the error names the part and
// counts its free edges when it cannot. The scene loader calls it for parts assigned to a
// dielectric.
Status requireClosed(Part& part);

// The part table (`lampyris import`, docs/cli.md) as readable text or JSON: per part its name,
// path, colour, layer, triangles, closed, bbox, and its faces' colours and layers with their
// face and triangle counts (faceColors / faceLayers).
std::string formatPartTable(const Model& model);
std::string formatPartJson(const Model& model);

// Short form for `lampyris info FILE.step`: schema, unit, parts, triangles, closed parts.
// Meshes at a coarse setting (0.1 mm) through the cache.
Result<std::string> describeStep(const std::string& path, bool json);

}  // namespace lampyris::cad
