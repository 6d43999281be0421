// `generate:` geometry items (DESIGN.md §8): a faceted reflector around a source, a pillow lens,
// a light guide. Their keys become a cad::GeneratedPartSpec; cad/ builds the B-rep and meshes it
// as it would a STEP part. Lengths in keys ending _mm are millimetres; points (a plane's centre)
// are in the file's units, as everywhere else.
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>

#include "loader_detail.h"

#if LAMPYRIS_HAVE_CAD
#include "lampyris/cad/generate.h"
#endif

namespace lampyris::detail {

#if LAMPYRIS_HAVE_CAD
namespace {

constexpr double kDesignNm = 555;  // the index and absorption a generator designs with

const YamlKeys kCommonKeys{"generate", "name", "material", "tessellation", "color", "layer"};

YamlKeys keysOf(const std::string& kind) {
  YamlKeys k = kCommonKeys;
  const YamlKeys extra =
      kind == "reflector"     ? YamlKeys{"source", "focal_mm", "aperture_mm", "facets", "spread_deg", "aim_deg"}
      : kind == "pillow_lens" ? YamlKeys{"plane", "size_mm", "thickness_mm", "pitch_mm", "spread_deg", "face"}
                              : YamlKeys{"path_mm", "diameter_mm", "prisms"};
  k.insert(k.end(), extra.begin(), extra.end());
  return k;
}

Result<cad::AnglePair> anglePair(LoadState& s, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 2)
    return s.ctx.error(n, "found " + what + " that is not a pair, expected [H, V] in degrees");
  LAMPYRIS_ASSIGN_OR_RETURN(const double h, yamlNumber(n[0], s.ctx, what));
  LAMPYRIS_ASSIGN_OR_RETURN(const double v, yamlNumber(n[1], s.ctx, what));
  return cad::AnglePair{h, v};
}

// One pair [H, V], or a list of pairs (one per facet).
Result<std::vector<cad::AnglePair>> anglePairs(LoadState& s, YamlMap& m, const char* key, cad::AnglePair fallback) {
  if (!m.has(key)) return std::vector<cad::AnglePair>{fallback};
  const YAML::Node n = m.node(key);
  const std::string what = std::string("'") + key + "'";
  if (n.IsSequence() && n.size() > 0 && n[0].IsSequence()) {
    std::vector<cad::AnglePair> out;
    for (size_t i = 0; i < n.size(); ++i) {
      LAMPYRIS_ASSIGN_OR_RETURN(const auto p, anglePair(s, n[i], what));
      out.push_back(p);
    }
    return out;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const auto p, anglePair(s, n, what));
  return std::vector<cad::AnglePair>{p};
}

Result<const Source*> sourceNamed(LoadState& s, YamlMap& m) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string name, m.string("source"));
  for (const Source& src : s.scene.sources)
    if (src.name == name && !src.sun) return &src;
  return s.ctx.error(m.node("source"), "found source '" + name + "', expected the name of an LED under 'sources'");
}

Result<cad::ReflectorSpec> loadReflector(LoadState& s, YamlMap& m) {
  cad::ReflectorSpec r;
  LAMPYRIS_ASSIGN_OR_RETURN(const Source* src, sourceNamed(s, m));
  r.focus = src->position;
  r.axis = src->frame.z;
  r.up = src->frame.y;
  LAMPYRIS_ASSIGN_OR_RETURN(r.focalMm, m.positive("focal_mm"));
  const YAML::Node aperture = m.node("aperture_mm");
  if (aperture.IsMap()) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto a, m.map("aperture_mm", {"radius"}));
    LAMPYRIS_ASSIGN_OR_RETURN(r.apertureRadiusMm, a.positive("radius"));
    a.finish();
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto wh, m.numbers("aperture_mm", 2));
    r.apertureWidthMm = wh[0];
    r.apertureHeightMm = wh[1];
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const auto grid, m.numbers("facets", 2));
  if (!(grid[0] >= 1 && grid[1] >= 1 && grid[0] == std::floor(grid[0]) && grid[1] == std::floor(grid[1]) &&
        grid[0] * grid[1] <= 10000))
    return s.ctx.error(m.node("facets"), "found facets that are not whole numbers >= 1, expected [columns, rows]");
  r.columns = int(grid[0]);
  r.rows = int(grid[1]);
  LAMPYRIS_ASSIGN_OR_RETURN(r.spreadDeg, anglePairs(s, m, "spread_deg", {0, 0}));
  LAMPYRIS_ASSIGN_OR_RETURN(r.aimDeg, anglePairs(s, m, "aim_deg", {0, 0}));
  return r;
}

Result<cad::PillowLensSpec> loadPillowLens(LoadState& s, YamlMap& m, double ior) {
  cad::PillowLensSpec p;
  LAMPYRIS_ASSIGN_OR_RETURN(auto plane, m.map("plane", {"center", "normal", "up"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d c, plane.vec3("center"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d n, plane.vec3("normal"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d up, plane.vec3("up"));
  if (!(length(n) > 0) || length(cross(n, up)) < 1e-9 * length(up))
    return s.ctx.error(plane.node("up"), "found a zero normal or an 'up' along it, expected up across the normal");
  plane.finish();
  const Frame f = Frame::fromZY(n, up);
  p.center = c * s.unitMm;
  p.normal = f.z;
  p.up = f.y;
  LAMPYRIS_ASSIGN_OR_RETURN(const auto size, m.numbers("size_mm", 2));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto pitch, m.numbers("pitch_mm", 2));
  p.widthMm = size[0];
  p.heightMm = size[1];
  p.pitchHMm = pitch[0];
  p.pitchVMm = pitch[1];
  LAMPYRIS_ASSIGN_OR_RETURN(p.thicknessMm, m.positive("thickness_mm"));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto spread, anglePair(s, m.node("spread_deg"), "'spread_deg'"));
  p.spreadDeg = spread;
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string face, m.string("face", "inner"));
  if (face != "inner" && face != "outer")
    return s.ctx.error(m.node("face"), "found face '" + face + "', expected inner or outer");
  p.innerFace = face == "inner";
  p.ior = ior;
  return p;
}

Result<std::vector<Vec3d>> pointList(LoadState& s, YamlMap& m, const char* key) {
  const YAML::Node n = m.node(key);
  if (!n.IsSequence()) return s.ctx.error(n, std::string("found '") + key + "' that is not a list of points");
  std::vector<Vec3d> out;
  for (size_t i = 0; i < n.size(); ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d p, yamlVec3(n[i], s.ctx, std::string("a point of '") + key + "'"));
    out.push_back(p);
  }
  return out;
}

Result<cad::PrismSpec> loadPrisms(LoadState& s, YamlMap& m) {
  cad::PrismSpec p;
  LAMPYRIS_ASSIGN_OR_RETURN(auto pm, m.map("prisms", {"pitch_mm", "depth_mm", "angle_deg", "side", "uniform"}));
  LAMPYRIS_ASSIGN_OR_RETURN(p.pitchMm, pm.positive("pitch_mm"));
  LAMPYRIS_ASSIGN_OR_RETURN(p.angleDeg, pm.number("angle_deg", 45));
  LAMPYRIS_ASSIGN_OR_RETURN(p.side, pm.vec3("side", {0, 0, -1}));
  LAMPYRIS_ASSIGN_OR_RETURN(p.uniform, pm.boolean("uniform", false));
  if (pm.has("depth_mm")) {
    const YAML::Node d = pm.node("depth_mm");
    if (d.IsSequence()) {
      for (size_t i = 0; i < d.size(); ++i) {
        LAMPYRIS_ASSIGN_OR_RETURN(const double v, yamlNumber(d[i], s.ctx, "a prism depth"));
        p.depthMm.push_back(v);
      }
    } else {
      LAMPYRIS_ASSIGN_OR_RETURN(const double v, yamlNumber(d, s.ctx, "'depth_mm'"));
      p.depthMm.push_back(v);
    }
  }
  if (!p.uniform && p.depthMm.empty())
    return s.ctx.error(pm.self(), "found prisms with neither 'depth_mm' nor 'uniform: true', expected one of them");
  if (p.uniform && p.depthMm.size() > 1)
    return s.ctx.error(pm.node("depth_mm"),
                       "found 'uniform: true' with several depths, expected at most one "
                       "(the last prism's depth; the others are designed)");
  pm.finish();
  return p;
}

Result<cad::LightGuideSpec> loadLightGuide(LoadState& s, YamlMap& m, const Material& mat) {
  cad::LightGuideSpec g;
  LAMPYRIS_ASSIGN_OR_RETURN(g.pathMm, pointList(s, m, "path_mm"));
  LAMPYRIS_ASSIGN_OR_RETURN(g.diameterMm, m.positive("diameter_mm"));
  if (m.has("prisms")) {
    LAMPYRIS_ASSIGN_OR_RETURN(g.prisms, loadPrisms(s, m));
  }
  g.ior = mat.ior(kDesignNm);
  g.absorptionPerMm = mat.medium.absorptionPerMm(kDesignNm);
  return g;
}

Result<cad::TessellationSettings> tessellationOf(YamlMap& m) {
  cad::TessellationSettings t;
  t.chordalMm = 0.005;  // generated surfaces are optical: finer than a STEP item's default
  t.angularDeg = 2;
  if (m.has("tessellation")) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto tm, m.map("tessellation", {"chordal_mm", "angular_deg"}));
    LAMPYRIS_ASSIGN_OR_RETURN(t.chordalMm, tm.number("chordal_mm", t.chordalMm));
    LAMPYRIS_ASSIGN_OR_RETURN(t.angularDeg, tm.number("angular_deg", t.angularDeg));
    tm.finish();
  }
  LAMPYRIS_TRY(t.validate());
  return t;
}

Result<cad::GeneratedPartSpec> loadSpec(LoadState& s, YamlMap& m, const std::string& kind, const Material& mat) {
  cad::GeneratedPartSpec part;
  if (kind == "reflector") {
    LAMPYRIS_ASSIGN_OR_RETURN(part.spec, loadReflector(s, m));
    return part;
  }
  if (!mat.isDielectric)
    return s.ctx.error(m.node("material"), "a " + kind + " is a solid of a dielectric: found material '" + mat.name +
                                               "', expected a dielectric");
  if (kind == "pillow_lens") {
    LAMPYRIS_ASSIGN_OR_RETURN(part.spec, loadPillowLens(s, m, mat.ior(kDesignNm)));
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(part.spec, loadLightGuide(s, m, mat));
  }
  return part;
}

// The part's colour in its STEP file, "#RRGGBB".
Result<std::optional<cad::Rgb8>> colorOf(LoadState& s, YamlMap& m) {
  if (!m.has("color")) return std::optional<cad::Rgb8>{};
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string hex, m.string("color"));
  const bool ok =
      hex.size() == 7 && hex[0] == '#' && hex.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
  if (!ok) return s.ctx.error(m.node("color"), "found colour '" + hex + "', expected #RRGGBB");
  cad::Rgb8 c{};
  for (int i = 0; i < 3; ++i) c[size_t(i)] = uint8_t(std::stoi(hex.substr(size_t(1 + 2 * i), 2), nullptr, 16));
  return std::optional<cad::Rgb8>{c};
}

// What a generated part's mesh depends on: its item as written, the file's unit, its source's
// placement (a reflector's focus and axis) and its material's index and absorption.
std::string cacheKey(const LoadState& s, const YAML::Node& item, const cad::GeneratedPartSpec& spec,
                     const Material& mat) {
  YAML::Emitter e;
  e << YAML::Flow << item;
  char extra[256];
  std::snprintf(extra, sizeof extra, "|unit %.17g|ior %.17g|abs %.17g", s.unitMm, mat.ior(kDesignNm),
                mat.medium.absorptionPerMm(kDesignNm));
  std::string key = std::string(e.c_str()) + extra;
  if (const auto* r = std::get_if<cad::ReflectorSpec>(&spec.spec))
    for (const Vec3d& v : {r->focus, r->axis, r->up}) {
      std::snprintf(extra, sizeof extra, "|%.17g %.17g %.17g", v.x, v.y, v.z);
      key += extra;
    }
  return key;
}

// The part's mesh, from the process's cache when this very part was meshed before (an optimiser
// changing one part re-meshes that part only). The cache keeps the last few parts.
Result<cad::Part> meshOnce(LoadState& s, const YAML::Node& n, const cad::GeneratedPartSpec& spec,
                           const cad::TessellationSettings& t, const Material& mat) {
  constexpr size_t kKept = 16;
  static std::mutex mutex;
  static std::deque<std::pair<std::string, cad::Part>> cache;
  const std::string key = cacheKey(s, n, spec, mat);
  {
    const std::lock_guard lock(mutex);
    for (const auto& [k, part] : cache)
      if (k == key) return part;
  }
  auto meshed = cad::tessellateGenerated(spec, t);
  if (!meshed) return s.ctx.error(n, meshed.error().message);
  if (mat.isDielectric) {
    Status closed = cad::requireClosed(*meshed);
    if (!closed) return s.ctx.error(n, closed.error().message);
  }
  const std::lock_guard lock(mutex);
  cache.emplace_back(key, *meshed);
  if (cache.size() > kKept) cache.pop_front();
  return meshed;
}

Status loadGeneratedItem(LoadState& s, const YAML::Node& n, size_t index) {
  const YAML::Node kindNode = n["generate"];
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string kind, yamlText(kindNode, s.ctx, "'generate'"));
  if (kind != "reflector" && kind != "pillow_lens" && kind != "light_guide")
    return s.ctx.error(kindNode, "found generate '" + kind + "', expected reflector, pillow_lens or light_guide");
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "a '" + kind + "' item", keysOf(kind)));
  (void)m.node("generate");
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string name, m.string("name"));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string materialName, m.string("material"));
  const auto it = s.materialIndex.find(materialName);
  if (it == s.materialIndex.end())
    return s.ctx.error(m.node("material"), "part '" + name + "': found material '" + materialName +
                                               "', expected one defined under 'materials'");
  const Material& mat = *s.scene.materials[it->second];
  LAMPYRIS_ASSIGN_OR_RETURN(cad::GeneratedPartSpec spec, loadSpec(s, m, kind, mat));
  spec.name = name;
  LAMPYRIS_ASSIGN_OR_RETURN(spec.color, colorOf(s, m));
  if (m.has("layer")) {
    LAMPYRIS_ASSIGN_OR_RETURN(spec.layer, m.string("layer"));
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const cad::TessellationSettings t, tessellationOf(m));
  m.finish();
  auto meshed = meshOnce(s, n, spec, t, mat);
  if (!meshed) return meshed.error();
  Part p;
  p.name = name;
  p.closed = meshed->closed();
  p.positions = std::move(meshed->positions);
  p.normals = std::move(meshed->normals);
  p.triangles = std::move(meshed->triangles);
  p.triangleMaterial.assign(p.triangles.size(), it->second);
  s.scene.parts.push_back(std::move(p));
  s.scene.generated.push_back({name, kind, index, materialName,
                               [spec](const std::string& path) { return cad::writeGeneratedStep(path, spec); }});
  return {};
}

}  // namespace

Status loadGeneratedParts(LoadState& s) {
  for (const auto& [node, index] : s.generateItems) LAMPYRIS_TRY(loadGeneratedItem(s, node, index));
  return {};
}

#else

Status loadGeneratedParts(LoadState& s) {
  if (s.generateItems.empty()) return {};
  return s.ctx.error(
      s.generateItems.front().first,
      "found a 'generate' geometry item, but this build of lampyris has no OpenCASCADE (LAMPYRIS_CAD=OFF)");
}

#endif

}  // namespace lampyris::detail
