// The `ratios:` list of a requirement file: each rule with its citation, the denominator
// functions and standards it pairs with, and where it holds (a field with one ratio, or test
// points each with its ratio). Every rule is read and checked; those restricted to other
// categories (`categories:`) are then left out.
#include <algorithm>
#include <cstdio>

#include "lampyris/yaml/closest_key.h"
#include "tables.h"

namespace lampyris::regulation::detail {

namespace {

const YamlKeys& ratioKeys() {
  static const YamlKeys keys{"name",
                             "cite",
                             "status",
                             "when",
                             "categories",
                             "denominator",
                             "field",
                             "min_ratio",
                             "points_min_ratio",
                             "other_points_min_ratio",
                             "note"};
  return keys;
}

std::string joined(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

Result<double> ratioValue(YamlMap& m, std::string_view key) {
  LAMPYRIS_ASSIGN_OR_RETURN(const double r, m.number(key));
  if (!(r > 0)) return m.context().error(m.node(key), "found ratio " + std::to_string(r) + ", expected a ratio > 0");
  return r;
}

Status readField(YamlMap& m, RatioRule& rule) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto f, m.map("field", {"h_deg", "v_deg"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto h, f.numbers("h_deg", 2));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto v, f.numbers("v_deg", 2));
  if (!(h[0] <= h[1]) || !(v[0] <= v[1]))
    return m.context().error(f.self(), "found a field whose lower bound exceeds its upper, expected [low, high]");
  LAMPYRIS_ASSIGN_OR_RETURN(const double r, ratioValue(m, "min_ratio"));
  rule.field = RatioField{h[0], h[1], v[0], v[1], r};
  return {};
}

// points_min_ratio names some of the category's test points; other_points_min_ratio, when given,
// holds at every other test point of the table.
Status readPoints(YamlMap& m, const Regulation& reg, RatioRule& rule) {
  YamlContext& ctx = m.context();
  const YAML::Node named = m.node("points_min_ratio");
  LAMPYRIS_TRY(yamlDictionary(named, ctx, "points_min_ratio"));
  std::vector<std::string_view> names;
  for (const auto& p : reg.points) names.push_back(p.name);
  for (const auto& kv : named) {
    const std::string n = kv.first.Scalar();
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      const auto near = closestKey(n, names);
      return ctx.error(kv.first, "found ratio point '" + n + "', not a test point of " + reg.title() +
                                     (near ? " (did you mean '" + std::string(*near) + "'?)" : "") +
                                     ", expected one of its test points");
    }
  }
  double other = 0;
  if (m.has("other_points_min_ratio")) {
    LAMPYRIS_ASSIGN_OR_RETURN(other, ratioValue(m, "other_points_min_ratio"));
  }
  for (const auto& p : reg.points) {
    double r = other;
    if (const YAML::Node v = named[p.name]) {
      LAMPYRIS_ASSIGN_OR_RETURN(r, yamlNumber(v, ctx, "ratio at " + p.name));
    }
    if (r > 0) rule.points.push_back({p.name, p.at, r});
  }
  return {};
}

// "5 at 5U-V, H-5L, H-V, H-5R and 3 at the 15 other test points".
std::string pointsText(const RatioRule& rule) {
  std::vector<double> values;
  for (const auto& p : rule.points)
    if (std::find(values.begin(), values.end(), p.minRatio) == values.end()) values.push_back(p.minRatio);
  std::sort(values.begin(), values.end(), [](double a, double b) { return a > b; });
  std::vector<std::string> parts;
  for (double r : values) {
    std::vector<std::string> at;
    for (const auto& p : rule.points)
      if (p.minRatio == r) at.push_back(p.name);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%g at ", r);
    parts.push_back(buf + (at.size() <= 6 ? joined(at, ", ") : std::to_string(at.size()) + " other test points"));
  }
  return joined(parts, " and ");
}

std::string describe(const RatioRule& r) {
  std::string s = r.numeratorFunction + " / " + joined(r.denominatorFunctions, " or ") + " at least ";
  if (r.field) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%g:1 in every grid direction with H in [%g, %g] and V in [%g, %g] deg",
                  r.field->minRatio, r.field->hMinDeg, r.field->hMaxDeg, r.field->vMinDeg, r.field->vMaxDeg);
    s += buf;
  } else {
    s += pointsText(r);
  }
  if (!r.when.empty()) s += ", when " + r.when;
  s += " (" + r.cite + ") [" + r.status + "]";
  return r.note.empty() ? s : s + "; " + r.note;
}

Result<RatioRule> readRule(YamlMap& m, const Regulation& reg) {
  YamlContext& ctx = m.context();
  RatioRule rule;
  LAMPYRIS_ASSIGN_OR_RETURN(rule.name, m.string("name"));
  LAMPYRIS_ASSIGN_OR_RETURN(rule.cite, m.string("cite"));
  LAMPYRIS_ASSIGN_OR_RETURN(rule.status, m.string("status", reg.status));
  LAMPYRIS_ASSIGN_OR_RETURN(rule.when, m.string("when", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(rule.note, m.string("note", ""));
  rule.numeratorFunction = reg.request.function;
  rule.convention = reg.convention;
  LAMPYRIS_ASSIGN_OR_RETURN(auto den, m.map("denominator", {"functions", "standards"}));
  LAMPYRIS_ASSIGN_OR_RETURN(rule.denominatorFunctions, den.strings("functions"));
  LAMPYRIS_ASSIGN_OR_RETURN(rule.denominatorStandards, den.strings("standards"));
  if (rule.denominatorFunctions.empty() || rule.denominatorStandards.empty())
    return ctx.error(den.self(), "found an empty denominator list, expected functions and standards");
  if (m.has("field") == m.has("points_min_ratio"))
    return ctx.error(m.self(), "found " + std::string(m.has("field") ? "both field and" : "neither field nor") +
                                   " points_min_ratio in ratio '" + rule.name + "', expected one of them");
  if (m.has("field"))
    LAMPYRIS_TRY(readField(m, rule));
  else
    LAMPYRIS_TRY(readPoints(m, reg, rule));
  if (!rule.field && rule.points.empty())
    return ctx.error(m.self(), "found no test point with a ratio in ratio '" + rule.name + "', expected some");
  rule.description = describe(rule);
  return rule;
}

}  // namespace

Result<std::vector<RatioRule>> ratioRules(YamlMap& root, const Regulation& reg) {
  std::vector<RatioRule> out;
  const YAML::Node list = root.node("ratios");
  if (!list) return out;
  YamlContext& ctx = root.context();
  if (!list.IsSequence()) return ctx.error(list, "found " + describeYaml(list) + " for ratios, expected a list");
  for (const auto& item : list) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(item, ctx, "a ratio rule", ratioKeys()));
    std::vector<std::string> categories;
    if (m.has("categories")) {
      LAMPYRIS_ASSIGN_OR_RETURN(categories, m.strings("categories"));
    }
    LAMPYRIS_ASSIGN_OR_RETURN(RatioRule rule, readRule(m, reg));
    const bool applies = categories.empty() || std::any_of(categories.begin(), categories.end(), [&](const auto& c) {
                           return sameName(c, reg.request.category);
                         });
    if (applies) out.push_back(std::move(rule));
  }
  return out;
}

}  // namespace lampyris::regulation::detail
