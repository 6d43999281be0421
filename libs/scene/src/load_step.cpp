// `step:` geometry items: the lamp's CAD through cad/ (OpenCASCADE), its faces given materials
// by the `assign` rules — first matching rule wins; a rule matches on `name` (a glob against
// the face name, the part name or its assembly path), `color` ("#RRGGBB", the face's colour or
// else its part's) or `layer`; `{default: MATERIAL}` matches everything.
#include <fnmatch.h>

#include <algorithm>

#include "lampyris/core/text.h"
#include "loader_detail.h"

#if LAMPYRIS_HAVE_CAD
#include "lampyris/cad/import.h"
#endif

namespace lampyris::detail {

#if LAMPYRIS_HAVE_CAD
namespace {

struct AssignRule {
  std::optional<std::string> name, color, layer;
  bool isDefault = false;
  uint32_t material = 0;
  int line = 0;
};

// What the rule matches, as `import --scene` shows it: "name 'Lens*' and layer 'OPTICS'".
std::string describe(const AssignRule& r) {
  if (r.isDefault) return "default";
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : " and ") + part; };
  if (r.name) add("name '" + *r.name + "'");
  if (r.color) add("color " + *r.color);
  if (r.layer) add("layer '" + *r.layer + "'");
  return s;
}

bool globMatch(const std::string& pattern, const std::string& text) {
  return !text.empty() && fnmatch(pattern.c_str(), text.c_str(), 0) == 0;
}

bool matches(const AssignRule& r, const cad::Part& part, const cad::Face& face) {
  if (r.isDefault) return true;
  if (r.name && !(globMatch(*r.name, face.name) || globMatch(*r.name, part.name) || globMatch(*r.name, part.path)))
    return false;
  if (r.color && !(face.color && toLower(cad::toHex(*face.color)) == toLower(*r.color))) return false;
  if (r.layer && !(face.layer && *face.layer == *r.layer)) return false;
  return true;
}

Result<std::vector<AssignRule>> loadRules(LoadState& s, const YAML::Node& list) {
  if (!list.IsSequence() || list.size() == 0)
    return s.ctx.error(
        list, "found 'assign' that is not a non-empty list, expected rules {name|color|layer|default, material}");
  std::vector<AssignRule> rules;
  for (size_t i = 0; i < list.size(); ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(
        auto m, YamlMap::from(list[i], s.ctx, "an assign rule", {"name", "color", "layer", "material", "default"}));
    AssignRule r;
    r.line = list[i].Mark().line + 1;
    std::string material;
    if (m.has("default")) {
      LAMPYRIS_ASSIGN_OR_RETURN(material, m.string("default"));
      r.isDefault = true;
    } else {
      if (m.has("name")) {
        LAMPYRIS_ASSIGN_OR_RETURN(r.name, m.string("name"));
      }
      if (m.has("color")) {
        LAMPYRIS_ASSIGN_OR_RETURN(r.color, m.string("color"));
      }
      if (m.has("layer")) {
        LAMPYRIS_ASSIGN_OR_RETURN(r.layer, m.string("layer"));
      }
      if (r.color && !(r.color->size() == 7 && (*r.color)[0] == '#'))
        return s.ctx.error(m.node("color"), "found colour '" + *r.color + "', expected #RRGGBB");
      LAMPYRIS_ASSIGN_OR_RETURN(material, m.string("material"));
      if (!r.name && !r.color && !r.layer)
        return s.ctx.error(list[i],
                           "found an assign rule with nothing to match, expected name, color, layer or default");
    }
    auto it = s.materialIndex.find(material);
    if (it == s.materialIndex.end())
      return s.ctx.error(list[i], "found material '" + material + "', expected one defined under 'materials'");
    r.material = it->second;
    m.finish();
    rules.push_back(r);
  }
  return rules;
}

// The rule that gives each face of `part` its material: the first that matches it.
Result<std::vector<size_t>> ruleOfEachFace(LoadState& s, const YAML::Node& assign, const std::vector<AssignRule>& rules,
                                           const cad::Part& part, const std::string& partName) {
  std::vector<size_t> faceRule;
  for (const cad::Face& face : part.faces) {
    const auto rule =
        std::find_if(rules.begin(), rules.end(), [&](const AssignRule& r) { return matches(r, part, face); });
    if (rule == rules.end())
      return s.ctx.error(assign, "face '" + (face.name.empty() ? std::string("(unnamed)") : face.name) + "' of part '" +
                                     partName + "' (colour " + (face.color ? cad::toHex(*face.color) : "none") +
                                     ", layer " + face.layer.value_or("none") +
                                     ") matches no assign rule, expected a rule for it or {default: MATERIAL}");
    faceRule.push_back(size_t(rule - rules.begin()));
  }
  return faceRule;
}

// Which rule gave how many faces (and triangles) of `part` their material, for `import --scene`.
void recordRuleUses(LoadState& s, const std::vector<AssignRule>& rules, const cad::Part& part,
                    const std::vector<size_t>& faceRule, const std::string& partName, const std::string& stepFile) {
  std::vector<AssignRuleUse> uses(rules.size());
  for (size_t f = 0; f < part.faces.size(); ++f) {
    ++uses[faceRule[f]].faces;
    uses[faceRule[f]].triangles += part.faces[f].triangleCount;
  }
  for (size_t r = 0; r < rules.size(); ++r) {
    if (uses[r].faces == 0) continue;
    uses[r].stepFile = stepFile;
    uses[r].part = partName;
    uses[r].ruleLine = rules[r].line;
    uses[r].rule = describe(rules[r]);
    uses[r].material = s.scene.materials[rules[r].material]->name;
    s.scene.assignRuleUses.push_back(std::move(uses[r]));
  }
}

}  // namespace

Status loadStepItem(LoadState& s, YamlMap& m, const std::optional<Transform>& worldFromPart) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("step"));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("step"), file));
  cad::ImportOptions options;
  if (m.has("tessellation")) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto t, m.map("tessellation", {"chordal_mm", "angular_deg"}));
    LAMPYRIS_ASSIGN_OR_RETURN(options.tessellation.chordalMm, t.positive("chordal_mm"));
    LAMPYRIS_ASSIGN_OR_RETURN(options.tessellation.angularDeg,
                              t.number("angular_deg", options.tessellation.angularDeg));
    t.finish();
  }
  // Extension: cad_normals: false traces the facets flat (no shading normals), for studies.
  LAMPYRIS_ASSIGN_OR_RETURN(const bool cadNormals, m.boolean("cad_normals", true));
  LAMPYRIS_ASSIGN_OR_RETURN(options.useCache, m.boolean("cache", true));
  LAMPYRIS_TRY(options.validate());
  if (!m.has("assign"))
    return s.ctx.error(m.self(), "STEP item '" + file + "': missing key 'assign' (rules giving each face a material)");
  LAMPYRIS_ASSIGN_OR_RETURN(const auto rules, loadRules(s, m.node("assign")));
  LAMPYRIS_ASSIGN_OR_RETURN(cad::Model model, cad::importStep(path, options));
  for (cad::Part& cp : model.parts) {
    Part p;
    p.name = cp.path.empty() ? cp.name : cp.path;
    LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<size_t> faceRule,
                              ruleOfEachFace(s, m.node("assign"), rules, cp, p.name));
    auto materialOfFace = [&](size_t f) { return rules[faceRule[f]].material; };
    bool dielectric = false;
    for (size_t f = 0; f < cp.faces.size(); ++f)
      dielectric = dielectric || s.scene.materials[materialOfFace(f)]->isDielectric;
    if (dielectric) {  // repair keeps the faces' triangle ranges up to date
      Status closed = cad::requireClosed(cp);
      if (!closed) return closed.error().withContext("part '" + p.name + "' has a dielectric material");
    }
    recordRuleUses(s, rules, cp, faceRule, p.name, path);
    p.triangleMaterial.assign(cp.triangles.size(), cp.faces.empty() ? 0 : materialOfFace(0));
    for (size_t f = 0; f < cp.faces.size(); ++f)
      for (uint32_t t = cp.faces[f].firstTriangle; t < cp.faces[f].firstTriangle + cp.faces[f].triangleCount; ++t)
        p.triangleMaterial[t] = materialOfFace(f);
    p.closed = cp.closed();
    p.positions = std::move(cp.positions);
    if (cadNormals) p.normals = std::move(cp.normals);
    p.triangles = std::move(cp.triangles);
    if (worldFromPart) {
      for (auto& x : p.positions) x = worldFromPart->point(x);
      for (auto& n : p.normals) n = normalize(worldFromPart->normal(n));
      if (worldFromPart->determinant() < 0)
        for (auto& t : p.triangles) std::swap(t[1], t[2]);
    }
    if (!p.triangles.empty()) s.scene.parts.push_back(std::move(p));
  }
  return {};
}

#else

Status loadStepItem(LoadState& s, YamlMap& m, const std::optional<Transform>&) {
  return s.ctx.error(
      m.node("step"),
      "found a 'step' geometry item, but this build of lampyris has no STEP import (configured with LAMPYRIS_CAD=OFF)");
}

#endif

}  // namespace lampyris::detail
