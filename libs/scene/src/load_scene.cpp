#include <algorithm>
#include <cmath>

#include "lampyris/core/text.h"
#include "loader_detail.h"

namespace lampyris {

namespace detail {

Result<std::string> existingFile(LoadState& s, const YAML::Node& at, const std::string& relative) {
  const std::string p = s.resolve(relative);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    return s.ctx.error(at, "file not found: '" + relative + "' (looked for " + p + ")");
  s.scene.fileReferences.push_back({at.Mark().line, at.Mark().column, p});
  return p;
}

Result<Spectrum> factorSpectrum(LoadState& s, const YAML::Node& n, const std::string& what, bool unitInterval) {
  if (n.IsScalar()) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, yamlNumber(n, s.ctx, what));
    if (v < 0 || (unitInterval && v > 1))
      return s.ctx.error(n, "found " + what + " = " + n.Scalar() + ", expected a value in [0, 1]");
    return Spectrum::constant(v);
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, what, {"file"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("file"));
  m.finish();
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("file"), file));
  LAMPYRIS_ASSIGN_OR_RETURN(Spectrum spec, readSpectrumFile(path, Spectrum::Outside::Clamp));
  if (unitInterval && spec.maxValue() > 1 + 1e-9)
    return Error{path, 0, 0,
                 "found " + what + " up to " + std::to_string(spec.maxValue()) + ", expected values in [0, 1]"};
  return spec;
}

Result<RegulationRequest> loadRegulationRequest(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(node, s.ctx, "'regulation'",
                                                  {"standard", "function", "category", "color", "mounting", "outboard",
                                                   "marked_d", "condition"}));
  RegulationRequest r;
  r.line = node.Mark().line + 1;
  LAMPYRIS_ASSIGN_OR_RETURN(r.standard, m.string("standard"));
  LAMPYRIS_ASSIGN_OR_RETURN(r.function, m.string("function"));
  LAMPYRIS_ASSIGN_OR_RETURN(r.category, m.string("category", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(r.color, m.string("color", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(r.mounting, m.string("mounting", "normal"));
  if (r.mounting != "normal" && r.mounting != "low" && r.mounting != "high")
    return s.ctx.error(m.node("mounting"), "found mounting '" + r.mounting + "', expected normal, low or high");
  LAMPYRIS_ASSIGN_OR_RETURN(r.outboard, m.string("outboard", "right"));
  if (r.outboard != "right" && r.outboard != "left")
    return s.ctx.error(m.node("outboard"), "found outboard '" + r.outboard + "', expected right or left");
  LAMPYRIS_ASSIGN_OR_RETURN(r.markedD, m.boolean("marked_d", false));
  LAMPYRIS_ASSIGN_OR_RETURN(r.condition, m.string("condition", ""));
  if (r.condition != "" && r.condition != "day" && r.condition != "night")
    return s.ctx.error(m.node("condition"), "found condition '" + r.condition + "', expected day or night");
  m.finish();
  return r;
}

Status loadRegulation(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(s.scene.regulation, loadRegulationRequest(s, node));
  return {};
}

}  // namespace detail

Bounds3d Part::bounds() const {
  Bounds3d b;
  for (const auto& p : positions) b.extend(p);
  return b;
}

Bounds3d Scene::bounds() const {
  Bounds3d b;
  for (const auto& p : parts) b.extend(p.bounds());
  for (const auto& s : sources) {
    if (s.sun) continue;
    b.extend(s.position);
    if (s.surface)  // its whole outline (the rectangle around a disk)
      for (const double cu : {-0.5, 0.5})
        for (const double cv : {-0.5, 0.5})
          b.extend(s.position + s.frame.x * (cu * s.emitterWidthMm) + s.frame.y * (cv * s.emitterHeightMm));
  }
  for (const auto& r : illuminance)
    for (const double cu : {-0.5, 0.5})
      for (const double cv : {-0.5, 0.5})
        b.extend(r.center + r.frame.x * (cu * r.widthMm) + r.frame.y * (cv * r.heightMm));
  return b;
}

double Source::luminanceAlongAxisCdM2() const {
  const double areaM2 = emitterAreaMm2() * 1e-6;
  if (!profile || !(areaM2 > 0)) return 0;
  return fluxLm * profile->density({0, 0, 1}) / areaM2;
}

std::string toString(ReceiverMethod m) {
  switch (m) {
    case ReceiverMethod::Auto:
      return "auto";
    case ReceiverMethod::Photons:
      return "photons";
    case ReceiverMethod::Bidirectional:
      return "bidirectional";
  }
  return "unknown";
}

double Scene::totalFluxLm() const {
  double f = 0;
  for (const auto& s : sources) f += s.fluxLm;
  return f;
}

namespace {

// The top-level keys, in the order they depend on each other (geometry names materials).
Status loadSections(detail::LoadState& s, YamlMap& top) {
  using namespace detail;
  LAMPYRIS_ASSIGN_OR_RETURN(const long version, top.integer("version", 1));
  if (version != 1)
    return s.ctx.error(top.node("version"), "found version " + std::to_string(version) + ", expected 1");
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string units, top.string("units", "mm"));
  if (units == "mm")
    s.unitMm = 1;
  else if (units == "m")
    s.unitMm = 1000;
  else
    return s.ctx.error(top.node("units"), "found units '" + units + "', expected mm or m");
  s.scene.fileUnitMm = s.unitMm;
  if (top.has("materials")) LAMPYRIS_TRY(loadMaterials(s, top.node("materials")));
  if (!top.has("geometry") && !top.has("sources"))
    return s.ctx.error(top.self(), "found neither 'geometry' nor 'sources', expected a scene with light in it");
  if (top.has("geometry")) LAMPYRIS_TRY(loadGeometry(s, top.node("geometry")));
  if (!top.has("sources")) return s.ctx.error(top.self(), "missing key 'sources'");
  LAMPYRIS_TRY(loadSources(s, top.node("sources")));
  LAMPYRIS_TRY(loadGeneratedParts(s));  // after the sources: a reflector is built around one
  if (top.has("detectors")) LAMPYRIS_TRY(loadDetectors(s, top.node("detectors")));
  if (top.has("regulation") && top.has("functions"))
    return s.ctx.error(top.node("functions"),
                       "found both 'regulation' and 'functions', expected one: 'regulation' for a lamp of one "
                       "function, 'functions' for several from one trace");
  if (top.has("regulation")) LAMPYRIS_TRY(loadRegulation(s, top.node("regulation")));
  if (top.has("functions")) LAMPYRIS_TRY(loadFunctions(s, top.node("functions")));
  if (top.has("trace")) LAMPYRIS_TRY(loadTrace(s, top.node("trace")));
  if (top.has("tolerances")) LAMPYRIS_TRY(loadTolerances(s, top.node("tolerances")));
  if (top.has("sun_sweep")) LAMPYRIS_TRY(loadSunSweep(s, top.node("sun_sweep")));
  if (top.has("optimize")) LAMPYRIS_TRY(loadOptimize(s, top.node("optimize")));
  top.finish();
  return {};
}

}  // namespace

namespace {

Result<Scene> loadSceneRoot(const YAML::Node& root, const std::string& path) {
  detail::LoadState s(path);
  s.dir = std::filesystem::path(path).parent_path();
  s.scene.path = path;
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto top, YamlMap::from(root, s.ctx, "the scene",
                              {"version", "units", "materials", "geometry", "sources", "detectors", "regulation",
                               "functions", "trace", "tolerances", "sun_sweep", "optimize"}));
  // Unknown keys first: a misspelt key is reported as itself, not as the error it leads to.
  LAMPYRIS_TRY(s.ctx.check(loadSections(s, top)));
  return std::move(s.scene);
}

}  // namespace

Result<Scene> loadScene(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, parseYamlFile(path));
  return loadSceneRoot(root, path);
}

Result<Scene> loadSceneText(const std::string& text, const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, parseYaml(text, path));
  return loadSceneRoot(root, path);
}

}  // namespace lampyris
