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
// coarse (tests/fuzz/CMakeLists.txt): the reader's paths are the same, and the ~10⁵ triangles
// of each shape no longer take most of every input's time under the sanitizers.
#ifndef LAMPYRIS_SHAPE_REL_CHORD
#define LAMPYRIS_SHAPE_REL_CHORD 2e-5
#endif
constexpr double kShapeRelChord = LAMPYRIS_SHAPE_REL_CHORD;

Result<Transform> loadTransform(LoadState& s, const YAML::Node& n) {
  auto m = YamlMap::from(n, s.ctx, "'transform'");
  if (!m) return m.error();
  auto t = m->vec3("translate", {0, 0, 0});
  auto r = m->vec3("rotate_deg", {0, 0, 0});
  auto k = m->number("scale", 1.0);
  if (!t) return t.error();
  if (!r) return r.error();
  if (!k) return k.error();
  if (!(*k > 0)) return s.ctx.error(m->node("scale"), "found scale " + std::to_string(*k) + ", expected a positive factor");
  m->finish();
  return Transform::translate(*t * s.unitMm) * Transform::rotateXYZDeg(*r) * Transform::scale(*k);
}

Result<uint32_t> materialOf(LoadState& s, YamlMap& m, const std::string& part) {
  auto name = m.string("material");
  if (!name) return Error(name.error()).withContext("part '" + part + "'");
  auto it = s.materialIndex.find(*name);
  if (it == s.materialIndex.end()) return s.ctx.error(m.node("material"), "part '" + part + "': found material '" + *name + "', expected one defined under 'materials'");
  return it->second;
}

Result<ShapeMesh> loadShape(LoadState& s, const YAML::Node& n, std::string& type) {
  auto m = YamlMap::from(n, s.ctx, "'shape'");
  if (!m) return m.error();
  auto t = m->string("type");
  if (!t) return t.error();
  type = *t;
  const double u = s.unitMm;
  ShapeMesh mesh;
  auto positive = [&](const char* key) -> Result<double> {
    auto v = m->positive(key);
    if (!v) return v.error();
    return *v * u;
  };
  auto direction = [&](const char* key) -> Result<Vec3d> {
    auto v = m->vec3(key);
    if (v && !(length(*v) > 0)) return s.ctx.error(m->node(key), std::string("found a zero vector for '") + key + "', expected a direction");
    return v;
  };
  if (type == "disk") {
    auto c = m->vec3("center"); if (!c) return c.error();
    auto nrm = direction("normal"); if (!nrm) return nrm.error();
    auto r = positive("radius"); if (!r) return r.error();
    mesh = tessellateDisk(*c * u, *nrm, *r, kShapeRelChord);
  } else if (type == "rectangle") {
    auto c = m->vec3("center"); if (!c) return c.error();
    auto nrm = direction("normal"); if (!nrm) return nrm.error();
    auto up = direction("up"); if (!up) return up.error();
    auto size = m->numbers("size", 2); if (!size) return size.error();
    if (!((*size)[0] > 0 && (*size)[1] > 0)) return s.ctx.error(m->node("size"), "found a rectangle size that is not positive, expected [w, h] > 0");
    if (length(cross(*nrm, *up)) < 1e-9 * length(*up)) return s.ctx.error(m->node("up"), "found 'up' parallel to 'normal', expected a direction across it");
    mesh = tessellateRectangle(*c * u, *nrm, *up, (*size)[0] * u, (*size)[1] * u);
  } else if (type == "box") {
    auto lo = m->vec3("min"); if (!lo) return lo.error();
    auto hi = m->vec3("max"); if (!hi) return hi.error();
    if (!(hi->x > lo->x && hi->y > lo->y && hi->z > lo->z)) return s.ctx.error(m->node("max"), "found box max not above min on every axis, expected max > min");
    mesh = tessellateBox(*lo * u, *hi * u);
  } else if (type == "sphere") {
    auto c = m->vec3("center"); if (!c) return c.error();
    auto r = positive("radius"); if (!r) return r.error();
    mesh = tessellateSphere(*c * u, *r, kShapeRelChord);
  } else if (type == "cylinder") {
    auto b = m->vec3("base"); if (!b) return b.error();
    auto a = direction("axis"); if (!a) return a.error();
    auto r = positive("radius"); if (!r) return r.error();
    mesh = tessellateCylinder(*b * u, *a * u, *r, kShapeRelChord);
  } else if (type == "paraboloid") {
    auto v = m->vec3("vertex"); if (!v) return v.error();
    auto a = direction("axis"); if (!a) return a.error();
    auto f = m->positive("focal_mm"); if (!f) return f.error();
    auto r = positive("aperture_radius"); if (!r) return r.error();
    mesh = tessellateParaboloid(*v * u, *a, *f, *r, kShapeRelChord);
  } else {
    return s.ctx.error(m->node("type"), "found shape type '" + type + "', expected disk, rectangle, box, sphere, cylinder or paraboloid");
  }
  m->finish();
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
    if (!isFinite(x)) return s.ctx.error(at, "part '" + name + "': found a vertex that is not finite after units and transform, expected coordinates within range");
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
      return s.ctx.error(at, "part '" + name + "' has dielectric material '" + mat.name + "' but is not a closed, outward-oriented solid (" +
                                 std::to_string(c.freeEdges) + " free edges, " + std::to_string(c.nonManifoldEdges) + " non-manifold, " +
                                 std::to_string(c.misorientedEdges) + " misoriented)");
  }
  if (mat.isDielectric && !p.closed)
    return s.ctx.error(at, "part '" + name + "' has dielectric material '" + mat.name + "' but is an open surface, expected a closed solid (box, sphere, cylinder or a closed mesh)");
  s.scene.parts.push_back(std::move(p));
  return {};
}

Status loadItem(LoadState& s, const YAML::Node& n, size_t index) {
  auto m = YamlMap::from(n, s.ctx, "a geometry item");
  if (!m) return m.error();
  auto given = m->string("name", "");
  if (!given) return given.error();
  std::optional<Transform> worldFromPart;
  if (m->has("transform")) {
    auto t = loadTransform(s, m->node("transform"));
    if (!t) return t.error();
    worldFromPart = *t;
  }
  if (m->has("shape")) {
    std::string type;
    auto mesh = loadShape(s, m->node("shape"), type);
    if (!mesh) return mesh.error();
    const std::string name = given->empty() ? type + " #" + std::to_string(index + 1) : *given;
    auto mat = materialOf(s, *m, name);
    if (!mat) return mat.error();
    LAMPYRIS_TRY(addPart(s, std::move(*mesh), name, *mat, worldFromPart, n));
  } else if (m->has("mesh")) {
    auto file = m->string("mesh");
    if (!file) return file.error();
    auto path = existingFile(s, m->node("mesh"), *file);
    if (!path) return path.error();
    auto mesh = readMeshFile(*path);
    if (!mesh) return mesh.error();
    for (auto& p : mesh->positions) p = p * s.unitMm;
    const std::string name = given->empty() ? std::filesystem::path(*file).stem().string() : *given;
    auto mat = materialOf(s, *m, name);
    if (!mat) return mat.error();
    LAMPYRIS_TRY(addPart(s, std::move(*mesh), name, *mat, worldFromPart, n));
  } else if (m->has("step")) {
    LAMPYRIS_TRY(loadStepItem(s, *m, worldFromPart));
  } else {
    return s.ctx.error(n, "found a geometry item without 'shape', 'mesh' or 'step'");
  }
  m->finish();
  return {};
}

}  // namespace

Status loadGeometry(LoadState& s, const YAML::Node& node) {
  if (!node.IsSequence()) return s.ctx.error(node, "found 'geometry' that is not a list, expected a list of shape, mesh or step items");
  for (size_t i = 0; i < node.size(); ++i) LAMPYRIS_TRY(loadItem(s, node[i], i));
  return {};
}

}  // namespace lampyris::detail
