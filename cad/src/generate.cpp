// Generated parts: the spec checked, the shape built by its generator, checked as a B-rep, then
// tessellated as a STEP part would be or written to STEP.
#include "lampyris/cad/generate.h"

#include <BRepCheck_Analyzer.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <cmath>

#include "generators.h"
#include "lampyris/cad/step_writer.h"
#include "occt_session.h"
#include "tessellate.h"

namespace lampyris::cad {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

Error specError(const std::string& part, const std::string& message) {
  return makeError("", 0, "generated part '" + part + "': " + message);
}

bool unitVector(const Vec3d& v) { return isFinite(v) && std::abs(length(v) - 1) < 1e-9; }

Status checkAngles(const std::string& part, const std::vector<AnglePair>& list, size_t facets, const char* what) {
  if (list.size() != 1 && list.size() != facets)
    return specError(part, "found " + std::to_string(list.size()) + " " + what + " pairs, expected 1 or " +
                               std::to_string(facets) + " (one per facet)");
  return {};
}

Status checkSpec(const std::string& part, const ReflectorSpec& r) {
  if (!(r.focalMm > 0)) return specError(part, "found focal length " + std::to_string(r.focalMm) + ", expected > 0");
  if (!unitVector(r.axis) || !unitVector(r.up) || std::abs(dot(r.axis, r.up)) > 1e-6)
    return specError(part, "found an axis and up that are not unit and across each other");
  const bool round = r.apertureRadiusMm > 0;
  if (!round && !(r.apertureWidthMm > 0 && r.apertureHeightMm > 0))
    return specError(part, "found no aperture, expected a positive width and height or a radius");
  if (r.columns < 1 || r.rows < 1) return specError(part, "found a facet grid with no facets, expected >= 1 x 1");
  const size_t facets = size_t(r.columns) * size_t(r.rows);
  LAMPYRIS_TRY(checkAngles(part, r.spreadDeg, facets, "spread"));
  return checkAngles(part, r.aimDeg, facets, "aim");
}

Status checkSpec(const std::string& part, const PillowLensSpec& p) {
  if (!unitVector(p.normal) || !unitVector(p.up) || std::abs(dot(p.normal, p.up)) > 1e-6)
    return specError(part, "found a normal and up that are not unit and across each other");
  if (!(p.widthMm > 0 && p.heightMm > 0 && p.thicknessMm > 0))
    return specError(part, "found a size or thickness that is not positive");
  if (!(p.pitchHMm > 0 && p.pitchVMm > 0)) return specError(part, "found a pitch that is not positive");
  if (!(p.ior > 1)) return specError(part, "found index " + std::to_string(p.ior) + ", expected > 1 (a dielectric)");
  if (!(p.spreadDeg.h >= 0 && p.spreadDeg.v >= 0 && p.spreadDeg.h < 120 && p.spreadDeg.v < 120))
    return specError(part, "found a spread outside [0, 120) degrees");
  return {};
}

Status checkSpec(const std::string& part, const LightGuideSpec& g) {
  if (g.pathMm.size() < 2) return specError(part, "found a path of fewer than 2 points, expected 2 or more");
  for (size_t i = 1; i < g.pathMm.size(); ++i)
    if (!(length(g.pathMm[i] - g.pathMm[i - 1]) > 0))
      return specError(part, "found two equal points in a row in the path");
  if (!(g.diameterMm > 0)) return specError(part, "found a diameter that is not positive");
  if (!(g.ior > 1)) return specError(part, "found index " + std::to_string(g.ior) + ", expected > 1 (a dielectric)");
  if (g.prisms) {
    const PrismSpec& p = *g.prisms;
    if (!(p.pitchMm > 0)) return specError(part, "found a prism pitch that is not positive");
    if (!(p.angleDeg > 0 && p.angleDeg < 90)) return specError(part, "found a prism angle outside (0, 90) degrees");
    if (!(length(p.side) > 0)) return specError(part, "found a zero prism side, expected a direction");
    for (double d : p.depthMm)
      if (!(d >= 0 && d < g.diameterMm / 2))
        return specError(part, "found a prism depth " + std::to_string(d) + " mm, expected within [0, radius)");
    if (!p.uniform && p.depthMm.empty()) return specError(part, "found prisms with no depth and not uniform");
  }
  return {};
}

Result<TopoDS_Shape> build(const GeneratedPartSpec& part) {
  LAMPYRIS_TRY(std::visit([&](const auto& s) { return checkSpec(part.name, s); }, part.spec));
  auto shape = detail::guardOcct("", "generating part '" + part.name + "'", [&]() -> Result<TopoDS_Shape> {
    return std::visit(Overloaded{[](const ReflectorSpec& s) { return detail::makeReflector(s); },
                                 [](const PillowLensSpec& s) { return detail::makePillowLens(s); },
                                 [](const LightGuideSpec& s) { return detail::makeLightGuide(s); }},
                      part.spec);
  });
  if (!shape) return Error(shape.error()).withContext("generated part '" + part.name + "'");
  BRepCheck_Analyzer analyzer(*shape);
  if (!analyzer.IsValid()) return specError(part.name, "the generated shape is not a valid B-rep (BRepCheck_Analyzer)");
  const bool solid = !std::holds_alternative<ReflectorSpec>(part.spec);
  if (solid && shape->ShapeType() != TopAbs_SOLID)
    return specError(part.name, "the generated shape is not a solid, expected a closed solid");
  return shape;
}

}  // namespace

std::string kindOf(const GeneratorSpec& spec) {
  return std::visit(Overloaded{[](const ReflectorSpec&) { return std::string("reflector"); },
                               [](const PillowLensSpec&) { return std::string("pillow_lens"); },
                               [](const LightGuideSpec&) { return std::string("light_guide"); }},
                    spec);
}

Result<Part> tessellateGenerated(const GeneratedPartSpec& part, const TessellationSettings& tessellation) {
  LAMPYRIS_ASSIGN_OR_RETURN(const TopoDS_Shape shape, build(part));
  detail::ShapeLeaf leaf;
  leaf.name = leaf.path = part.name;
  leaf.color = part.color;
  leaf.layer = part.layer;
  leaf.shape = shape;
  TopExp::MapShapes(shape, TopAbs_FACE, leaf.faces);
  leaf.faceAttributes.resize(size_t(leaf.faces.Extent()));
  for (size_t i = 0; i < leaf.faceAttributes.size(); ++i)
    leaf.faceAttributes[i].name = part.name + " face " + std::to_string(i + 1);
  ImportOptions options;
  options.tessellation = tessellation;
  options.useCache = false;
  std::vector<std::string> warnings;
  auto meshed = detail::tessellateLeaf(leaf, 1.0, options, warnings);
  if (!meshed) return Error(meshed.error()).withContext("generated part '" + part.name + "'");
  return meshed;
}

Status writeGeneratedStep(const std::string& path, const GeneratedPartSpec& part) {
  LAMPYRIS_ASSIGN_OR_RETURN(const TopoDS_Shape shape, build(part));
  StepPartSpec spec;
  spec.name = part.name;
  spec.shape = shape;
  spec.color = part.color;
  spec.layer = part.layer;
  return writeStepAssembly(path, part.name, {spec});
}

}  // namespace lampyris::cad
