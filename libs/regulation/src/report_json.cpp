// report.json (layout in report.h), from pieces the lamp report shares (report_json_parts.h).
#include "report_json_parts.h"

#include <cmath>
#include <string>

#include "lampyris/core/json_writer.h"
#include "lampyris/regulation/report.h"
#include "report_text.h"

namespace lampyris::regulation {

namespace detail {

std::string field(const std::string& key, const std::string& value) { return jsonEscape(key) + ": " + value; }

std::string join(const std::vector<std::string>& items, const std::string& indent) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += indent + items[i] + (i + 1 < items.size() ? ",\n" : "\n");
  return out;
}

std::string object(const std::vector<std::string>& fields) {
  std::string out = "{";
  for (size_t i = 0; i < fields.size(); ++i) out += (i ? ", " : "") + fields[i];
  return out + "}";
}

std::string pointJson(const PointResult& p) {
  return object({field("name", jsonEscape(p.point.name)), field("h_deg", jsonNumber(p.point.at.hDeg)),
                 field("v_deg", jsonNumber(p.point.at.vDeg)), field("min_cd", jsonNumber(p.point.minCd)),
                 field("max_cd", jsonNumber(p.point.maxCd)), field("nominal_min_cd", jsonNumber(p.point.nominalMinCd)),
                 field("value_cd", jsonNumber(p.valueCd)), field("rel_noise", jsonNumber(p.relNoise)),
                 field("half_width_cd", jsonNumber(p.halfWidthCd)), field("ci_low_cd", jsonNumber(p.lowCd)),
                 field("ci_high_cd", jsonNumber(p.highCd)), field("margin", jsonNumber(p.margin)),
                 field("margin_half_width", jsonNumber(p.marginHalfWidth)),
                 field("margin_of", jsonEscape(p.governedByMax ? "max" : "min")),
                 field("verdict", jsonEscape(toString(p.verdict))),
                 field("group", p.point.group >= 0 ? jsonEscape(std::to_string(p.point.group)) : "null"),
                 field("passed_via_group", p.passedViaGroup ? "true" : "false"),
                 field("basis", jsonEscape(p.point.basis))});
}

std::string zoneJson(const GroupResult& g) {
  return object({field("name", jsonEscape(g.name)), field("total_cd", jsonNumber(g.totalCd)),
                 field("min_total_cd", jsonNumber(g.minTotalCd)), field("half_width_cd", jsonNumber(g.halfWidthCd)),
                 field("margin", jsonNumber(g.margin)), field("margin_half_width", jsonNumber(g.marginHalfWidth)),
                 field("verdict", jsonEscape(toString(g.verdict)))});
}

std::string ruleJson(const RuleResult& r) {
  return object({field("name", jsonEscape(r.name)), field("description", jsonEscape(r.description)),
                 field("directions", std::to_string(r.directions)), field("worst_h_deg", jsonNumber(r.worst.hDeg)),
                 field("worst_v_deg", jsonNumber(r.worst.vDeg)), field("worst_value_cd", jsonNumber(r.worstValueCd)),
                 field("limit_cd", jsonNumber(r.limitCd)), field("margin", jsonNumber(r.margin)),
                 field("margin_half_width", jsonNumber(r.marginHalfWidth)), field("failed", std::to_string(r.failed)),
                 field("undecided", std::to_string(r.undecided)), field("verdict", jsonEscape(toString(r.verdict)))});
}

std::string colorJson(const ColorResult& c) {
  std::vector<std::string> lines;
  for (const auto& l : c.lines)
    lines.push_back(
        object({field("name", jsonEscape(l.name)), field("line", jsonEscape(l.line)),
                field("distance", jsonNumber(l.distance)), field("verdict", jsonEscape(toString(l.verdict)))}));
  std::string list = "[";
  for (size_t i = 0; i < lines.size(); ++i) list += (i ? ", " : "") + lines[i];
  list += "]";
  // sigma null: no noise known (a measured file, results without their run.json) or not known
  // yet (one pass); never a 0 that would read as "exact".
  const bool sigmaKnown = c.known && c.sigma > 0 && std::isfinite(c.sigma);
  return object({field("x", c.known ? jsonNumber(c.x) : "null"), field("y", c.known ? jsonNumber(c.y) : "null"),
                 field("sigma", sigmaKnown ? jsonNumber(c.sigma) : "null"), field("region", jsonEscape(c.region)),
                 field("verdict", jsonEscape(toString(c.verdict))), field("lines", list)});
}

std::string regulationJson(const Regulation& r) {
  return object({field("standard", jsonEscape(r.request.standard)), field("function", jsonEscape(r.request.function)),
                 field("category", jsonEscape(r.request.category)), field("color", jsonEscape(r.request.color)),
                 field("file", jsonEscape(r.file)), field("source", jsonEscape(r.source)),
                 field("status", jsonEscape(r.status)), field("category_source", jsonEscape(r.categoryCite)),
                 field("note", jsonEscape(r.note)), field("convention", jsonEscape(lampyris::toString(r.convention))),
                 field("point_rule", jsonEscape(toString(r.pointRule)))});
}

std::string notCheckedJson(const NotChecked& n) {
  return object({field("rule", jsonEscape(n.rule)), field("reason", jsonEscape(n.reason))});
}

std::string contextJson(const ReportContext& ctx) {
  std::vector<std::string> context;
  for (const auto& [k, val] : ctx.info) context.push_back(field(k, jsonEscape(val)));
  return object(context);
}

const char* const kMarginDefinition =
    "value/min - 1 for a minimum, 1 - value/max for a maximum (positive passes); half widths are "
    "z*sigma, z the Student t quantile of the confidence for noise_dof degrees of freedom (null: "
    "the normal quantile), sigma = rel_noise*value, group sigma root-sum-square";

}  // namespace detail

using namespace detail;

std::string detail::summaryJson(Verdict verdict, const std::optional<Governing>& g) {
  auto number = [](double x) { return std::isfinite(x) ? jsonNumber(x) : std::string("null"); };
  std::vector<std::string> fields{field("verdict", jsonEscape(toString(verdict)))};
  fields.push_back(field("min_margin", g ? number(g->margin) : "null"));
  fields.push_back(field("min_margin_half_width", g ? number(g->marginHalfWidth) : "null"));
  fields.push_back(
      field("governing", g ? object({field("kind", jsonEscape(g->kind)), field("name", jsonEscape(g->name)),
                                     field("limit", jsonEscape(g->limit)), field("margin", number(g->margin)),
                                     field("margin_half_width", number(g->marginHalfWidth)),
                                     field("verdict", jsonEscape(toString(g->verdict)))})
                           : "null"));
  return object(fields);
}

std::string reportJson(const Verdicts& v, const ReportContext& ctx) {
  const Regulation& r = v.regulation;
  std::vector<std::string> top = {
      field("verdict", jsonEscape(toString(v.verdict))),
      field("summary", summaryJson(v.verdict, governing(v))),
      field("title", jsonEscape(ctx.title.empty() ? r.title() : ctx.title)),
      field("regulation", regulationJson(r)),
      field("confidence", jsonNumber(v.options.confidence)),
      field("z", jsonNumber(v.z)),
      field("noise_method", jsonEscape(lampyris::toString(v.noiseMethod))),
      field("noise_dof", std::isfinite(v.noiseDof) ? jsonNumber(v.noiseDof) : "null"),
      field("margin_definition", jsonEscape(kMarginDefinition)),
      field("points", array(v.points, pointJson)),
      field("zones", array(v.groups, zoneJson)),
      field("rules", array(v.rules, ruleJson)),
      field("not_checked", array(r.notChecked, notCheckedJson)),
      field("color", colorJson(v.color)),
      field("context", contextJson(ctx)),
  };
  return "{\n" + join(top, "  ") + "}\n";
}

}  // namespace lampyris::regulation
