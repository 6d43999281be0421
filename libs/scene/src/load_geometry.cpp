// geometry: a list of {shape | mesh | step} items, each with a material (or assign rules).
#include <cmath>

#include "lampyris/core/transform.h"
#include "lampyris/scene/mesh_files.h"
#include "lampyris/scene/shapes.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

// Relative chord error of analytic shapes: fine enough that tessellation is below the noise of
// any practical run (2e-5 of the radius: 0.2 µm on a 10 mm sphere). The fuzz build sets it
// coarse (tests/fuzz/CMakeLists.txt): the reader's paths are the same, and the fine setting's
// ~10⁵ triangles per shape would take most of every input's time under the sanitizers.
#ifndef LAMPYRIS_SHAPE_REL_CHORD
#define LAMPYRIS_SHAPE_REL_CHORD 2e-5
#endif
constexpr double kShapeRelChord = LAMPYRIS_SHAPE_REL_CHORD;

Result<Transform> loadTransform(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'transform'", {"translate", "rotate_deg", "scale"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d t, m.vec3("translate", {0, 0, 0}));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d r, m.vec3("rotate_deg", {0, 0, 0}));
  LAMPYRIS_ASSIGN_OR_RETURN(const double k, m.number("scale", 1.0));
  if (!(k > 0))
    return s.ctx.error(m.node("scale"), "found scale " + std::to_string(k) + ", expected a positive factor");
  m.finish();
  return Transform::translate(t * s.unitMm) * Transform::rotateXYZDeg(r) * Transform::scale(k);
}

Result<uint32_t> materialOf(LoadState& s, YamlMap& m, const std::string& part) {
  auto name = m.string("material");
  if (!name) return Error(name.error()).withContext("part '" + part + "'");
  auto it = s.materialIndex.find(*name);
  if (it == s.materialIndex.end())
    return s.ctx.error(m.node("material"),
                       "part '" + part + "': found material '" + *name + "', expected one defined under 'materials'");
  return it->second;
}

// Every key of every shape type: finish() refuses the ones the type does not use.
const YamlKeys kShapeKeys{"type", "center", "normal", "radius", "up",       "size",           "min",
                          "max",  "base",   "axis",   "vertex", "focal_mm", "aperture_radius"};

Result<Vec3d> direction(LoadState& s, YamlMap& m, const char* key) {
  auto v = m.vec3(key);
  if (v && !(length(*v) > 0))
    return s.ctx.error(m.node(key), std::string("found a zero vector for '") + key + "', expected a direction");
  return v;
}

}  // namespace

Result<FlatShape> loadFlatShape(LoadState& s, YamlMap& m, const std::string& type) {
  FlatShape out;
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d c, m.vec3("center"));
  out.center = c * s.unitMm;
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d nrm, direction(s, m, "normal"));
  if (type == "disk") {
    LAMPYRIS_ASSIGN_OR_RETURN(const double r, m.positive("radius"));
    out.frame = Frame::fromZ(normalize(nrm));
    out.widthMm = out.heightMm = 2 * r * s.unitMm;
    return out;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d up, direction(s, m, "up"));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto size, m.numbers("size", 2));
  if (!(size[0] > 0 && size[1] > 0))
    return s.ctx.error(m.node("size"), "found a rectangle size that is not positive, expected [w, h] > 0");
  if (length(cross(nrm, up)) < 1e-9 * length(up))
    return s.ctx.error(m.node("up"), "found 'up' parallel to 'normal', expected a direction across it");
  out.frame = Frame::fromZY(nrm, up);
  out.widthMm = size[0] * s.unitMm;
  out.heightMm = size[1] * s.unitMm;
  return out;
}

namespace {

// The keys of one shape type, tessellated in millimetres.
Result<ShapeMesh> tessellate(LoadState& s, YamlMap& m, const std::string& type) {
  const double u = s.unitMm;
  auto positive = [&](const char* key) -> Result<double> {
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, m.positive(key));
    return v * u;
  };
  if (type == "disk") {
    LAMPYRIS_ASSIGN_OR_RETURN(const FlatShape d, loadFlatShape(s, m, type));
    return tessellateDisk(d.center, d.frame.z, d.widthMm / 2, kShapeRelChord);
  }
  if (type == "rectangle") {
    LAMPYRIS_ASSIGN_OR_RETURN(const FlatShape r, loadFlatShape(s, m, type));
    return tessellateRectangle(r.center, r.frame.z, r.frame.y, r.widthMm, r.heightMm);
  }
  if (type == "box") {
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d lo, m.vec3("min"));
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d hi, m.vec3("max"));
    if (!(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z))
      return s.ctx.error(m.node("max"), "found box max not above min on every axis, expected max > min");
    return tessellateBox(lo * u, hi * u);
  }
  if (type == "sphere") {
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d c, m.vec3("center"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double r, positive("radius"));
    return tessellateSphere(c * u, r, kShapeRelChord);
  }
  if (type == "cylinder") {
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d b, m.vec3("base"));
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d a, direction(s, m, "axis"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double r, positive("radius"));
    return tessellateCylinder(b * u, a * u, r, kShapeRelChord);
  }
  if (type == "paraboloid") {
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d v, m.vec3("vertex"));
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d a, direction(s, m, "axis"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double f, m.positive("focal_mm"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double r, positive("aperture_radius"));
    return tessellateParaboloid(v * u, a, f, r, kShapeRelChord);
  }
  return s.ctx.error(m.node("type"),
                     "found shape type '" + type + "', expected disk, rectangle, box, sphere, cylinder or paraboloid");
}

Result<ShapeMesh> loadShape(LoadState& s, const YAML::Node& n, std::string& type) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'shape'", kShapeKeys));
  LAMPYRIS_ASSIGN_OR_RETURN(type, m.string("type"));
  LAMPYRIS_ASSIGN_OR_RETURN(ShapeMesh mesh, tessellate(s, m, type));
  m.finish();
  return mesh;
}

Status addPart(LoadState& s, ShapeMesh mesh, const std::string& name, uint32_t material,
               const std::optional<Transform>& worldFromPart, const YAML::Node& at) {
  Part p;
  p.name = name;
  if (worldFromPart) {
    for (auto& x : mesh.positions) x = worldFromPart->point(x);
    for (auto& n : mesh.normals) n = normalize(worldFromPart->normal(n));
    if (worldFromPart->determinant() < 0)  // mirrored: keep outward winding
      for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  // Finite in the file is not enough: units and transforms can overflow (1e306 m is inf mm).
  for (const auto& x : mesh.positions)
    if (!isFinite(x))
      return s.ctx.error(
          at, "part '" + name +
                  "': found a vertex that is not finite after units and transform, expected coordinates within range");
  p.positions = std::move(mesh.positions);
  p.normals = std::move(mesh.normals);
  p.triangles = std::move(mesh.triangles);
  p.triangleMaterial.assign(p.triangles.size(), material);
  const Material& mat = *s.scene.materials[material];
  if (mesh.closed) {
    p.closed = true;
  } else {
    const ClosedCheck c = checkClosed(p.positions, p.triangles);
    p.closed = c.closed() && signedVolume(p.positions, p.triangles) > 0;
    if (mat.isDielectric && !p.closed)
      return s.ctx.error(at, "part '" + name + "' has dielectric material '" + mat.name +
                                 "' but is not a closed, outward-oriented solid (" + std::to_string(c.freeEdges) +
                                 " free edges, " + std::to_string(c.nonManifoldEdges) + " non-manifold, " +
                                 std::to_string(c.misorientedEdges) + " misoriented)");
  }
  if (mat.isDielectric && !p.closed)
    return s.ctx.error(
        at, "part '" + name + "' has dielectric material '" + mat.name +
                "' but is an open surface, expected a closed solid (box, sphere, cylinder or a closed mesh)");
  s.scene.parts.push_back(std::move(p));
  return {};
}

Status loadItem(LoadState& s, const YAML::Node& n, size_t index) {
  if (n.IsMap() && n["generate"]) {  // built after the sources (load_generated.cpp)
    s.generateItems.emplace_back(n, index);
    return {};
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "a geometry item",
                                                  {"name", "shape", "mesh", "step", "material", "transform",
                                                   "tessellation", "assign", "cad_normals", "cache"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string given, m.string("name", ""));
  std::optional<Transform> worldFromPart;
  if (m.has("transform")) {
    LAMPYRIS_ASSIGN_OR_RETURN(worldFromPart, loadTransform(s, m.node("transform")));
  }
  if (m.has("shape")) {
    std::string type;
    LAMPYRIS_ASSIGN_OR_RETURN(ShapeMesh mesh, loadShape(s, m.node("shape"), type));
    const std::string name = given.empty() ? type + " #" + std::to_string(index + 1) : given;
    LAMPYRIS_ASSIGN_OR_RETURN(const uint32_t mat, materialOf(s, m, name));
    LAMPYRIS_TRY(addPart(s, std::move(mesh), name, mat, worldFromPart, n));
  } else if (m.has("mesh")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("mesh"));
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("mesh"), file));
    LAMPYRIS_ASSIGN_OR_RETURN(auto mesh, readMeshFile(path));
    for (auto& p : mesh.positions) p = p * s.unitMm;
    const std::string name = given.empty() ? std::filesystem::path(file).stem().string() : given;
    LAMPYRIS_ASSIGN_OR_RETURN(const uint32_t mat, materialOf(s, m, name));
    LAMPYRIS_TRY(addPart(s, std::move(mesh), name, mat, worldFromPart, n));
  } else if (m.has("step")) {
    LAMPYRIS_TRY(loadStepItem(s, m, worldFromPart));
  } else {
    return s.ctx.error(n, "found a geometry item without 'shape', 'mesh', 'step' or 'generate'");
  }
  m.finish();
  return {};
}

}  // namespace

Status loadGeometry(LoadState& s, const YAML::Node& node) {
  if (!node.IsSequence())
    return s.ctx.error(node, "found 'geometry' that is not a list, expected a list of shape, mesh or step items");
  for (size_t i = 0; i < node.size(); ++i) LAMPYRIS_TRY(loadItem(s, node[i], i));
  return {};
}

}  // namespace lampyris::detail
