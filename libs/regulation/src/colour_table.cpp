// The colour file (kind: colours): each colour's boundary as half-planes in CIE 1931 (x, y), its
// aliases and corner points.
#include <filesystem>

#include "tables.h"

namespace lampyris::regulation::detail {

Result<Colours> loadColours(const std::string& dir, const std::string& name) {
  Colours c{YamlContext((std::filesystem::path(dir) / name).string()), {}};
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, loadTableFile(c.ctx.file()));
  LAMPYRIS_ASSIGN_OR_RETURN(auto top, YamlMap::from(root, c.ctx, "the colour file", {"kind", "colours"}));
  c.colours = top.node("colours");
  const bool found = c.colours.IsDefined() && c.colours.IsMap();
  LAMPYRIS_TRY(c.ctx.check(found ? Status{} : Status(c.ctx.error(root, "found no 'colours' map, expected one"))));
  return c;
}

std::string canonicalColour(const Colours& c, const std::string& name) {
  for (const auto& kv : c.colours) {
    if (sameName(kv.first.Scalar(), name)) return kv.first.Scalar();
    if (const YAML::Node a = kv.second["aliases"])
      for (const auto& alias : a)
        if (sameName(alias.Scalar(), name)) return kv.first.Scalar();
  }
  return "";
}

namespace {

// One boundary line: coef_x · x + coef_y · y (op) rhs.
Result<HalfPlane> halfPlane(YamlContext& ctx, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto l, YamlMap::from(n, ctx, "a colour boundary line",
                                                  {"name", "line", "coef_x", "coef_y", "op", "rhs", "either"}));
  HalfPlane h;
  LAMPYRIS_ASSIGN_OR_RETURN(h.name, l.string("name", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(h.line, l.string("line", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(h.either, l.string("either", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(h.coefX, l.number("coef_x"));
  LAMPYRIS_ASSIGN_OR_RETURN(h.coefY, l.number("coef_y"));
  LAMPYRIS_ASSIGN_OR_RETURN(h.rhs, l.number("rhs"));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string op, l.string("op", ""));
  if (op != "<=" && op != ">=") return ctx.error(n, "found op '" + op + "', expected <= or >=");
  if (h.coefX == 0 && h.coefY == 0) return ctx.error(n, "found coef_x = coef_y = 0, expected a line");
  h.lessEqual = op == "<=";
  return h;
}

Result<ColorRegion> readRegion(Colours& c, const std::string& name) {
  const YAML::Node& colours = c.colours;  // const: a lookup never inserts into the shared tree
  LAMPYRIS_ASSIGN_OR_RETURN(auto n, YamlMap::from(colours[name], c.ctx, "colour '" + name + "'",
                                                  {"cite", "status", "aliases", "lines", "corners"}));
  ColorRegion region;
  region.name = name;
  LAMPYRIS_ASSIGN_OR_RETURN(region.cite, n.string("cite", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(region.status, n.string("status", ""));
  if (!n.has("lines")) return c.ctx.error(n.self(), "found no key 'lines', expected one");
  for (const auto& l : n.node("lines")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const HalfPlane h, halfPlane(c.ctx, l));
    region.lines.push_back(h);
  }
  if (const YAML::Node corners = n.node("corners"))
    for (const auto& p : corners) {
      if (!p.IsSequence() || p.size() != 2) return c.ctx.error(p, "found a corner that is not [x, y], expected [x, y]");
      LAMPYRIS_ASSIGN_OR_RETURN(const double x, yamlNumber(p[0], c.ctx, "corner x"));
      LAMPYRIS_ASSIGN_OR_RETURN(const double y, yamlNumber(p[1], c.ctx, "corner y"));
      region.corners.emplace_back(x, y);
    }
  return region;
}

}  // namespace

Result<ColorRegion> colourRegion(Colours& c, const std::string& name) { return c.ctx.check(readRegion(c, name)); }

}  // namespace lampyris::regulation::detail
