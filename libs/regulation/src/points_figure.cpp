// UN test points: the standard light distribution figure a category names (un-r148_figures.yaml),
// as points and as lines sampled at a step, in percent of the category's H-V minimum or in cd.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tables.h"

namespace lampyris::regulation::detail {

namespace {

// Turns a figure's values into test points of `reg`.
struct FigureValues {
  std::string name;     // "A3-I"
  bool percent = true;  // percent_of_hv_min, else cd
  double hvMinCd = 0;
  bool round3 = false;  // floor_3_significant
  Regulation& reg;

  void add(double h, double v, double value) const {
    TestPoint p;
    p.at = {h, v};
    p.name = pointName(p.at);
    if (!percent) {
      p.minCd = value;
      p.basis = "Figure " + name + ": " + pointName(p.at);
    } else {
      const double raw = hvMinCd * value / 100;
      p.minCd = round3 ? floorThreeSignificant(raw) : raw;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%g %% of %g cd (Figure %s)", value, hvMinCd, name.c_str());
      p.basis = buf;
    }
    p.nominalMinCd = p.minCd;
    addPoint(reg.points, p);
  }
};

Status addFigurePoints(YamlContext& ctx, const YAML::Node& points, const FigureValues& values) {
  for (const auto& p : points) {
    if (!p.IsSequence() || p.size() != 3)
      return ctx.error(p, "found a point that is not [H, V, value], expected [H, V, value]");
    double hvv[3];
    for (size_t i = 0; i < 3; ++i) {
      LAMPYRIS_ASSIGN_OR_RETURN(hvv[i], yamlNumber(p[i], ctx, "figure point"));
    }
    values.add(hvv[0], hvv[1], hvv[2]);
  }
  return {};
}

// Lines from → to, sampled every step_deg (both ends included).
Status addFigureLines(YamlContext& ctx, const YAML::Node& lines, const FigureValues& values) {
  for (const auto& n : lines) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto l, YamlMap::from(n, ctx, "a figure line", {"from", "to", "step_deg", "value"}));
    LAMPYRIS_ASSIGN_OR_RETURN(const double step, l.number("step_deg"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double value, l.number("value"));
    if (!(step > 0)) return ctx.error(n, "found step_deg <= 0, expected a positive step");
    LAMPYRIS_ASSIGN_OR_RETURN(const auto from, l.numbers("from", 2));
    LAMPYRIS_ASSIGN_OR_RETURN(const auto to, l.numbers("to", 2));
    const double len = std::hypot(to[0] - from[0], to[1] - from[1]);
    const int count = int(std::lround(len / step));
    for (int i = 0; i <= count; ++i) {
      const double t = count == 0 ? 0 : double(i) / count;
      values.add(from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]), value);
    }
  }
  return {};
}

// The figure itself, read in its own file's context.
Status readFigure(YamlContext& ctx, const YAML::Node& figures, YamlMap& root, YamlMap& cat, Regulation& reg) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string name, cat.string("distribution"));
  LAMPYRIS_TRY(yamlDictionary(figures, ctx, "'figures'"));
  const YAML::Node& all = figures;  // const: a lookup never inserts into the shared tree
  const YAML::Node node = all[name];
  if (!node)
    return cat.context().error(cat.node("distribution"), "found distribution '" + name + "', expected a figure of " +
                                                             std::filesystem::path(ctx.file()).filename().string());
  LAMPYRIS_ASSIGN_OR_RETURN(auto fig,
                            YamlMap::from(node, ctx, "figure " + name, {"cite", "status", "unit", "points", "lines"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string unit, fig.string("unit", ""));
  if (unit != "percent_of_hv_min" && unit != "cd")
    return ctx.error(node, "found unit '" + unit + "', expected percent_of_hv_min or cd");
  FigureValues values{name, unit == "percent_of_hv_min", 0, false, reg};
  if (values.percent) {
    LAMPYRIS_ASSIGN_OR_RETURN(values.hvMinCd, cat.number("hv_min_cd"));
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string rounding, root.string("rounding", ""));
  values.round3 = rounding == "floor_3_significant";
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string cite, fig.string("cite", name));
  if (const YAML::Node pts = fig.node("points")) LAMPYRIS_TRY(addFigurePoints(ctx, pts, values));
  if (const YAML::Node lines = fig.node("lines")) LAMPYRIS_TRY(addFigureLines(ctx, lines, values));
  reg.categoryCite += "; " + cite;
  return {};
}

}  // namespace

Status pointsFromFigure(const std::string& dir, YamlMap& root, YamlMap& cat, Regulation& reg) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, root.string("figures"));
  YamlContext ctx((std::filesystem::path(dir) / file).string());
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node figRoot, loadTableFile(ctx.file()));
  LAMPYRIS_ASSIGN_OR_RETURN(auto top, YamlMap::from(figRoot, ctx, "the figures file", {"kind", "standard", "figures"}));
  return ctx.check(readFigure(ctx, top.node("figures"), root, cat, reg));
}

}  // namespace lampyris::regulation::detail
