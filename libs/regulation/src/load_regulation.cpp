// loadRegulation: finds the data file of a (standard, function), resolves the category, colour
// and lamp variant, and turns the tables into explicit test points with their limits. Each
// subject of the tables has its reader (tables.h); this file puts them together.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "lampyris/core/text.h"
#include "lampyris/regulation/regulation.h"
#include "tables.h"

#ifndef LAMPYRIS_REGULATIONS_DIR
#error "LAMPYRIS_REGULATIONS_DIR must be defined by the build (libs/regulation/CMakeLists.txt)"
#endif

namespace lampyris::regulation {

namespace fs = std::filesystem;
using namespace detail;

std::string toString(PointRule r) {
  switch (r) {
    case PointRule::Full:
      return "full";
    case PointRule::Floor60:
      return "floor_60";
    case PointRule::GroupAlternative:
      return "group_alternative";
  }
  return "?";
}

std::string Regulation::title() const {
  std::string t = request.standard + " " + request.function;
  if (!request.category.empty()) t += " " + request.category;
  if (!request.color.empty()) t += " (" + request.color + ")";
  if (!request.condition.empty()) t += ", " + request.condition;
  if (!variant.empty()) t += ", " + variant;
  return t;
}

std::string toString(CoveredBy c) {
  switch (c) {
    case CoveredBy::Nothing:
      return "";
    case CoveredBy::Ratio:
      return "ratio";
    case CoveredBy::Night:
      return "night";
    case CoveredBy::FailedLamp:
      return "failed_lamp";
  }
  return "?";
}

std::string defaultRegulationsDir() {
  if (const char* d = std::getenv("LAMPYRIS_DATA_DIR"); d && *d) return (fs::path(d) / "regulations").string();
  return LAMPYRIS_REGULATIONS_DIR;
}

namespace {

// The category entry asked for, in a colour it offers; sets the request's canonical names.
Result<YamlMap> findCategory(YamlMap& root, const Colours& colours, Request& r) {
  YamlContext& ctx = root.context();
  if (!root.has("categories")) return ctx.error(root.self(), "found no key 'categories', expected one");
  std::string offered, colourOffer;
  const std::string wanted = r.color.empty() ? "" : canonicalColour(colours, r.color);
  if (!r.color.empty() && wanted.empty())
    return makeError(ctx.file(), 0,
                     "found colour '" + r.color + "', expected white, amber (yellow), red or selective_yellow");
  for (const auto& c : root.node("categories")) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto cat, YamlMap::from(c, ctx, "a category", categoryKeys()));
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string name, cat.string("category", ""));
    offered += (offered.empty() ? "" : ", ") + (name.empty() ? std::string("\"\"") : name);
    if (!sameName(name, r.category)) continue;
    LAMPYRIS_ASSIGN_OR_RETURN(const auto offeredColours, cat.strings("colours"));
    for (const auto& col : offeredColours) {
      colourOffer += (colourOffer.empty() ? "" : ", ") + col;
      if (wanted.empty() || canonicalColour(colours, col) == wanted) {
        r.category = name;
        r.color = canonicalColour(colours, col);
        if (r.color.empty())
          return ctx.error(cat.node("colours"),
                           "found colour '" + col + "' not in the colour file, expected one of it");
        return cat;
      }
    }
  }
  if (!colourOffer.empty())
    return makeError(ctx.file(), 0,
                     "found colour '" + r.color + "' for " + r.standard + " " + r.function + " " + r.category +
                         ", expected one of " + colourOffer);
  if (r.category.empty())  // nothing asked: say that one is needed (--category, or the scene's)
    return makeError(ctx.file(), 0,
                     "found no category for " + r.standard + " " + r.function + ", expected one of " + offered +
                         " (--category, or regulation: category)");
  return makeError(
      ctx.file(), 0,
      "found no category '" + r.category + "' for " + r.standard + " " + r.function + ", expected one of " + offered);
}

Status applyLowMounting(YamlMap& root, YamlMap& cat, Regulation& reg) {
  LAMPYRIS_ASSIGN_OR_RETURN(const bool unPoints, cat.boolean("low_mount_points", false));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string rule, root.string("low_mount_rule", ""));
  if (unPoints) {  // R148 Annex 3 section 1.1: the distribution is checked only down to 5 D
    std::erase_if(reg.points, [](const TestPoint& p) { return p.at.vDeg < -5 - 1e-9; });
  } else if (rule == "met_at_5d") {  // FMVSS S14.2.1: requirements below 5 D may be met at 5 D
    for (auto& p : reg.points)
      if (p.at.vDeg < -5 - 1e-9) {
        p.at.vDeg = -5;
        p.basis += "; measured at 5D (low mounting)";
      }
  } else {
    return cat.context().error(cat.self(), "found no low-mounted variant of category '" + reg.request.category +
                                               "', expected low_mount_points or low_mount_rule");
  }
  return {};
}

// The category's limits; for condition night (night_condition.cpp) its steady category's maxima
// and the night field minimum.
Status buildCategory(const std::string& dir, YamlMap& root, YamlMap& cat, const Colours& colours, Regulation& reg) {
  YamlContext& ctx = root.context();
  LAMPYRIS_ASSIGN_OR_RETURN(reg.categoryCite, cat.string("cite", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(reg.categoryStatus, cat.string("status", reg.status));
  LAMPYRIS_ASSIGN_OR_RETURN(const Night night, readNight(root, cat, colours, reg));
  reg.steadyCategory = night.steadyCategory;
  if (night.applies) reg.categoryCite += "; at night " + night.cite + " [" + night.status + "]";
  if (cat.has("distribution"))
    LAMPYRIS_TRY(pointsFromFigure(dir, root, cat, reg));
  else if (cat.has("minima_cd"))
    LAMPYRIS_TRY(pointsFromMinima(root, cat, reg));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto ownBands, maxBands(cat, reg.request.markedD));
  const std::vector<MaxBand>& bands = night.applies ? night.steadyBands : ownBands;
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string applies, root.string("maximum_applies", ""));
  if (applies != "everywhere" && applies != "test_points")
    return ctx.error(root.self(), "found maximum_applies '" + applies + "', expected everywhere or test_points");
  if (applies == "everywhere") reg.maxEverywhere = bands;
  if (reg.request.mounting == Mounting::Low) LAMPYRIS_TRY(applyLowMounting(root, cat, reg));
  for (auto& p : reg.points) p.maxCd = maxAt(bands, p.at.vDeg);
  if (cat.has("field_of_visibility")) {
    const auto nightMin = night.applies ? night.fieldMinCd : std::nullopt;
    LAMPYRIS_ASSIGN_OR_RETURN(reg.field, fieldOf(cat, reg.request, nightMin));
    if (nightMin) reg.field.cite += "; night minimum: " + night.cite;
    reg.hasField = true;
    if (reg.points.empty() && applies == "test_points")
      return ctx.error(cat.self(), "found no test points, expected some");
  }
  if (reg.points.empty() && !reg.hasField)
    return ctx.error(cat.self(), "found neither test points nor a field, expected one of them");
  if (reg.request.mounting == Mounting::High && !reg.hasField)
    return ctx.error(cat.self(), "found no high-mounted variant of category '" + reg.request.category +
                                     "' (it has no field of visibility), expected a field with high_mount");
  return {};
}

// A rule not checked, with what of a lamp's checks may cover it (`covered_by`, lamp.h).
Result<NotChecked> notCheckedEntry(YamlContext& ctx, const YAML::Node& item) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(item, ctx, "a rule not checked", {"rule", "reason", "covered_by"}));
  NotChecked n;
  LAMPYRIS_ASSIGN_OR_RETURN(n.rule, m.string("rule", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(n.reason, m.string("reason", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string by, m.string("covered_by", ""));
  for (const CoveredBy c : {CoveredBy::Nothing, CoveredBy::Ratio, CoveredBy::Night, CoveredBy::FailedLamp})
    if (by == toString(c)) {
      n.coveredBy = c;
      return n;
    }
  return ctx.error(m.node("covered_by"), "found covered_by '" + by + "', expected ratio, night or failed_lamp");
}

// The file-wide settings: citation, convention, point rule, the rules not checked.
Status readFileSettings(YamlMap& root, Regulation& reg) {
  YamlContext& ctx = root.context();
  LAMPYRIS_ASSIGN_OR_RETURN(reg.source, root.string("source", ""));
  if (root.has("reference")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string reference, root.string("reference"));
    reg.source += " (" + reference + ")";
  }
  LAMPYRIS_ASSIGN_OR_RETURN(reg.status, root.string("status", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(reg.note, root.string("sae_text", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string conv, root.string("convention", "vertical_polar"));
  if (conv != "vertical_polar" && conv != "horizontal_polar")
    return ctx.error(root.node("convention"),
                     "found convention '" + conv + "', expected vertical_polar or horizontal_polar");
  reg.convention = conv == "vertical_polar" ? AngleConvention::VerticalPolar : AngleConvention::HorizontalPolar;
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string rule, root.string("point_rule", ""));
  if (rule == "full")
    reg.pointRule = PointRule::Full;
  else if (rule == "floor_60")
    reg.pointRule = PointRule::Floor60;
  else if (rule == "group_alternative")
    reg.pointRule = PointRule::GroupAlternative;
  else
    return ctx.error(root.self(), "found point_rule '" + rule + "', expected full, floor_60 or group_alternative");
  if (const YAML::Node nc = root.node("not_checked"))
    for (const auto& item : nc) {
      LAMPYRIS_ASSIGN_OR_RETURN(auto n, notCheckedEntry(ctx, item));
      reg.notChecked.push_back(n);
    }
  return {};
}

// The requirement file `f` applied to reg.request.
Status applyRequirements(const std::string& dir, const RequirementFile& f, YamlContext& ctx, Regulation& reg) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto root, YamlMap::from(f.root, ctx, "the requirements", requirementKeys()));
  LAMPYRIS_TRY(readFileSettings(root, reg));
  if (!root.has("colour_file")) return ctx.error(root.self(), "found no key 'colour_file', expected one");
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string colourFile, root.string("colour_file"));
  LAMPYRIS_ASSIGN_OR_RETURN(Colours colours, loadColours(dir, colourFile));
  LAMPYRIS_ASSIGN_OR_RETURN(auto cat, findCategory(root, colours, reg.request));
  reg.request.standard = f.standard;
  LAMPYRIS_TRY(buildCategory(dir, root, cat, colours, reg));
  LAMPYRIS_ASSIGN_OR_RETURN(reg.ratios, ratioRules(root, reg));
  if (reg.request.condition == "night")  // this grid checks the night limits
    std::erase_if(reg.notChecked, [](const NotChecked& n) { return n.coveredBy == CoveredBy::Night; });
  LAMPYRIS_ASSIGN_OR_RETURN(reg.color, colourRegion(colours, reg.request.color));
  return {};
}

}  // namespace

Result<Regulation> loadRegulation(const Request& request, const std::string& dir) {
  LAMPYRIS_ASSIGN_OR_RETURN(std::vector<RequirementFile> files, requirementFiles(dir, toLower(request.standard)));
  if (files.empty() || std::none_of(files.begin(), files.end(), [&](const auto& f) { return offers(f, request); })) {
    LAMPYRIS_ASSIGN_OR_RETURN(files, requirementFiles(dir));  // read them all, to list what exists
  }
  std::vector<const RequirementFile*> matches;
  std::string offered;
  for (const auto& f : files) {
    if (offers(f, request)) matches.push_back(&f);
    for (const auto& fn : f.functions) offered += (offered.empty() ? "" : ", ") + f.standard + " " + fn;
  }
  if (matches.empty())
    return makeError(dir, 0,
                     "found no requirements for standard '" + request.standard + "' function '" + request.function +
                         "', expected one of " + offered);
  if (matches.size() > 1)
    return makeError(dir, 0,
                     "found two files for " + request.standard + " " + request.function + ": " + matches[0]->path +
                         " and " + matches[1]->path + ", expected one");
  Regulation reg;
  reg.request = request;
  reg.file = matches[0]->path;
  YamlContext ctx(reg.file);
  // Unknown keys first: a misspelt key is reported as itself, not as the error it leads to.
  LAMPYRIS_TRY(ctx.check(applyRequirements(dir, *matches[0], ctx, reg)));
  return reg;
}

Result<std::vector<Request>> listRequests(const std::string& dir) {
  LAMPYRIS_ASSIGN_OR_RETURN(const auto files, requirementFiles(dir));
  std::vector<Request> out;
  for (const auto& f : files) {
    const YamlContext ctx(f.path);
    const YAML::Node cats = f.root["categories"];
    if (!cats || !cats.IsSequence()) return makeError(f.path, 1, "found no list 'categories', expected one");
    for (const auto& c : cats) {
      LAMPYRIS_ASSIGN_OR_RETURN(const auto colours, yamlTextList(c["colours"], ctx, "colours"));
      for (const auto& col : colours) {
        Request r;
        r.standard = f.standard;
        r.function = f.functions.front();
        r.category = c["category"] ? c["category"].Scalar() : "";
        r.color = col;
        out.push_back(r);
      }
    }
  }
  return out;
}

}  // namespace lampyris::regulation
