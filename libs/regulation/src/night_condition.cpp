// The operating condition of a variable-intensity category (UN R148 section 4.8.3.4.2): a
// category with a `night:` key names its steady category, whose maxima hold at night, and may
// give the night field minimum. The key is read for every load (so its mistakes show in every
// table test); it changes the limits only for condition night.
#include <algorithm>

#include "tables.h"

namespace lampyris::regulation::detail {

namespace {

// The names of the file's variable categories (those with a `night` key), for messages.
std::string variableCategories(YamlMap& root) {
  std::string out;
  for (const auto& c : root.node("categories"))
    if (c["night"] && c["category"]) out += (out.empty() ? "" : ", ") + c["category"].Scalar();
  return out.empty() ? "none in this file" : out;
}

// The steady category's entry in the colour asked for.
Result<YamlMap> steadyCategory(YamlMap& root, const YAML::Node& at, const Colours& colours, const std::string& name,
                               const std::string& colour) {
  YamlContext& ctx = root.context();
  for (const auto& c : root.node("categories")) {
    if (!c["category"] || !sameName(c["category"].Scalar(), name)) continue;
    LAMPYRIS_ASSIGN_OR_RETURN(auto cat, YamlMap::from(c, ctx, "a category", categoryKeys()));
    LAMPYRIS_ASSIGN_OR_RETURN(const auto offered, cat.strings("colours"));
    for (const auto& col : offered)
      if (canonicalColour(colours, col) == colour) return cat;
  }
  return ctx.error(at, "found steady_category '" + name + "' with no entry in colour " + colour +
                           ", expected a category of this file");
}

}  // namespace

Result<Night> readNight(YamlMap& root, YamlMap& cat, const Colours& colours, const Regulation& reg) {
  YamlContext& ctx = cat.context();
  const std::string& condition = reg.request.condition;
  if (!condition.empty() && condition != "day" && condition != "night")
    return ctx.error(cat.self(), "found condition '" + condition + "' for " + reg.title() + ", expected day or night");
  Night night;
  if (!cat.has("night")) {
    if (condition.empty()) return night;
    return ctx.error(cat.self(), "found condition '" + condition + "' for category '" + reg.request.category +
                                     "', which is not a variable-intensity category (no `night` key), expected no "
                                     "condition, or a variable category: " +
                                     variableCategories(root) + " (UN R148 section 4.8.3.4.2)");
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto n, cat.map("night", {"steady_category", "field_min_cd", "cite", "status"}));
  LAMPYRIS_ASSIGN_OR_RETURN(night.steadyCategory, n.string("steady_category"));
  LAMPYRIS_ASSIGN_OR_RETURN(night.cite, n.string("cite"));
  LAMPYRIS_ASSIGN_OR_RETURN(night.status, n.string("status", reg.categoryStatus));
  if (n.has("field_min_cd")) {
    LAMPYRIS_ASSIGN_OR_RETURN(night.fieldMinCd, n.nonNegative("field_min_cd"));
  }
  if (sameName(night.steadyCategory, reg.request.category))
    return ctx.error(n.node("steady_category"), "found the category itself as its steady category, expected another");
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto steady, steadyCategory(root, n.node("steady_category"), colours, night.steadyCategory, reg.request.color));
  LAMPYRIS_ASSIGN_OR_RETURN(night.steadyBands, maxBands(steady, reg.request.markedD));
  night.applies = condition == "night";
  if (night.fieldMinCd && !cat.has("field_of_visibility"))
    return ctx.error(n.self(), "found field_min_cd for a category without a field of visibility, expected none");
  return night;
}

}  // namespace lampyris::regulation::detail
