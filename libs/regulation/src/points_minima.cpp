// US test points: a category's minima_cd per point ("5U-20L") or per point class, and the
// groups whose totals FMVSS 108 / SAE check (every point in exactly one group).
#include <algorithm>
#include <cstdio>
#include <map>

#include "tables.h"

namespace lampyris::regulation::detail {

namespace {

using PointClasses = std::map<std::string, std::vector<std::string>>;

Result<PointClasses> pointClasses(YamlMap& root) {
  PointClasses classes;
  if (const YAML::Node pc = root.node("point_classes"))
    for (const auto& kv : pc) {
      LAMPYRIS_ASSIGN_OR_RETURN(classes[kv.first.Scalar()], yamlTextList(kv.second, root.context(), "point_classes"));
    }
  return classes;
}

Status addMinima(YamlMap& cat, const PointClasses& classes, Regulation& reg) {
  YamlContext& ctx = cat.context();
  const YAML::Node minima = cat.node("minima_cd");
  if (!minima.IsDefined() || !minima.IsMap())
    return ctx.error(cat.self(), "found minima_cd that is not a map, expected {point or class: cd}");
  const bool floor60 = reg.pointRule == PointRule::Floor60;
  for (const auto& kv : minima) {
    const std::string key = kv.first.Scalar();
    LAMPYRIS_ASSIGN_OR_RETURN(const double cd, yamlNumber(kv.second, ctx, "minimum of " + key));
    const auto it = classes.find(key);
    const std::vector<std::string> names = it != classes.end() ? it->second : std::vector<std::string>{key};
    for (const auto& n : names) {
      auto hv = parsePointName(n);
      if (!hv) return ctx.error(kv.first, hv.error().message);
      TestPoint p;
      p.name = n;
      p.at = *hv;
      p.nominalMinCd = cd;
      p.minCd = floor60 ? 0.6 * cd : cd;
      char buf[96];
      std::snprintf(buf, sizeof buf, floor60 ? "60 %% of %g cd" : "%g cd", cd);
      p.basis = buf;
      reg.points.push_back(p);
    }
  }
  return {};
}

Result<Group> readGroup(YamlContext& ctx, const YAML::Node& g, const YAML::Node& totals, Regulation& reg) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(g, ctx, "a group", {"name", "points"}));
  Group group;
  LAMPYRIS_ASSIGN_OR_RETURN(group.name, m.string("name"));
  if (!totals[group.name]) return ctx.error(totals, "found no total for group " + group.name + ", expected one");
  LAMPYRIS_ASSIGN_OR_RETURN(group.minTotalCd, yamlNumber(totals[group.name], ctx, "group total"));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto names, m.strings("points"));
  for (const auto& n : names) {
    const auto it = std::find_if(reg.points.begin(), reg.points.end(), [&](const TestPoint& p) { return p.name == n; });
    if (it == reg.points.end())
      return ctx.error(
          g, "found group point " + n + " with no minimum in category '" + reg.request.category + "', expected one");
    if (it->group >= 0) return ctx.error(g, "found point " + n + " in two groups, expected one");
    it->group = int(reg.groups.size());
    group.points.push_back(int(it - reg.points.begin()));
  }
  return group;
}

// Groups: every point in exactly one group when the file defines groups.
Status addGroups(YamlMap& root, YamlMap& cat, Regulation& reg) {
  YamlContext& ctx = root.context();
  const YAML::Node groups = root.node("groups");
  if (!groups) return {};
  const YAML::Node totals = cat.node("group_totals_cd");  // const: lookups never insert
  if (!totals) return ctx.error(cat.self(), "found no group_totals_cd, expected a total for every group");
  LAMPYRIS_TRY(yamlDictionary(totals, ctx, "group_totals_cd"));
  for (const auto& g : groups) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto group, readGroup(ctx, g, totals, reg));
    reg.groups.push_back(std::move(group));
  }
  for (const auto& p : reg.points)
    if (p.group < 0) return ctx.error(groups, "found point " + p.name + " in no group, expected every point in one");
  if (totals.size() != reg.groups.size())
    return ctx.error(totals, "found totals for groups that do not exist, expected one per group");
  return {};
}

}  // namespace

Status pointsFromMinima(YamlMap& root, YamlMap& cat, Regulation& reg) {
  LAMPYRIS_ASSIGN_OR_RETURN(const PointClasses classes, pointClasses(root));
  LAMPYRIS_TRY(addMinima(cat, classes, reg));
  return addGroups(root, cat, reg);
}

}  // namespace lampyris::regulation::detail
