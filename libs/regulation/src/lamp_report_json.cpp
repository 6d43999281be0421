// report.json of a lamp of several functions (layout in report.h): each function with the
// single-function report's pieces (report_json_parts.h), its failed-lamp checks, and the ratios.
#include <cmath>

#include "lampyris/core/json_writer.h"
#include "lampyris/regulation/report.h"
#include "report_json_parts.h"
#include "report_text.h"

namespace lampyris::regulation {

using namespace detail;

namespace {

constexpr const char* kIndent = "      ";  // a function's fields, inside "functions": [{...}]

const char* const kRatioMarginDefinition =
    "; a ratio's margin is ratio/required_ratio - 1 at its worst direction (positive passes), its half width "
    "z*sigma_D/(required_ratio*denominator), sigma_D the standard error of numerator - required_ratio*denominator "
    "from the same photons";

std::string failedLampJson(const std::pair<std::string, Verdicts>& f) {
  const std::string in = std::string(kIndent) + "    ";
  const Verdicts& v = f.second;
  return "{\n" +
         join({field("lamp", jsonEscape(f.first)), field("verdict", jsonEscape(toString(v.verdict))),
               field("points", array(v.points, pointJson, in)), field("zones", array(v.groups, zoneJson, in)),
               field("rules", array(v.rules, ruleJson, in))},
              in) +
         kIndent + "  }";
}

std::string functionJson(const FunctionVerdicts& f) {
  const Verdicts& v = f.verdicts;
  std::vector<std::string> fields = {
      field("name", jsonEscape(f.name)),
      field("verdict", jsonEscape(toString(f.verdict))),
      field("regulation", regulationJson(v.regulation)),
      field("points", array(v.points, pointJson, kIndent)),
      field("zones", array(v.groups, zoneJson, kIndent)),
      field("rules", array(v.rules, ruleJson, kIndent)),
      field("not_checked", array(f.notChecked, notCheckedJson, kIndent)),
      field("color", colorJson(v.color)),
  };
  if (!f.failedLamps.empty()) fields.push_back(field("failed_lamps", array(f.failedLamps, failedLampJson, kIndent)));
  return "{\n" + join(fields, kIndent) + "    }";
}

std::string ratioJson(const RatioResult& r) {
  return object({field("rule", jsonEscape(r.rule)), field("description", jsonEscape(r.description)),
                 field("cite", jsonEscape(r.cite)), field("status", jsonEscape(r.status)),
                 field("numerator", jsonEscape(r.numeratorName)), field("denominator", jsonEscape(r.denominatorName)),
                 field("directions", std::to_string(r.directions)),
                 field("worst_point", r.worstName.empty() ? "null" : jsonEscape(r.worstName)),
                 field("worst_h_deg", jsonNumber(r.worst.hDeg)), field("worst_v_deg", jsonNumber(r.worst.vDeg)),
                 field("numerator_cd", jsonNumber(r.numeratorCd)), field("denominator_cd", jsonNumber(r.denominatorCd)),
                 field("ratio", jsonNumber(r.ratio)), field("required_ratio", jsonNumber(r.requiredRatio)),
                 field("margin", jsonNumber(r.margin)), field("margin_half_width", jsonNumber(r.marginHalfWidth)),
                 field("failed", std::to_string(r.failed)), field("undecided", std::to_string(r.undecided)),
                 field("verdict", jsonEscape(toString(r.verdict)))});
}

}  // namespace

std::string detail::lampTitle(const LampVerdicts& lamp, const ReportContext& ctx) {
  if (!ctx.title.empty()) return ctx.title;
  std::string names;
  for (const auto& f : lamp.functions) names += (names.empty() ? "" : ", ") + f.name;
  return "Lamp: " + names;
}

std::string lampReportJson(const LampVerdicts& lamp, const ReportContext& ctx) {
  // One trace: every function carries the same confidence and noise; the first states them.
  const Verdicts first = lamp.functions.empty() ? Verdicts{} : lamp.functions.front().verdicts;
  std::vector<std::string> top = {
      field("verdict", jsonEscape(toString(lamp.verdict))),
      field("summary", summaryJson(lamp.verdict, governing(lamp))),
      field("title", jsonEscape(lampTitle(lamp, ctx))),
      field("confidence", jsonNumber(first.options.confidence)),
      field("z", jsonNumber(first.z)),
      field("noise_method", jsonEscape(lampyris::toString(first.noiseMethod))),
      field("noise_dof", std::isfinite(first.noiseDof) ? jsonNumber(first.noiseDof) : "null"),
      field("margin_definition", jsonEscape(std::string(kMarginDefinition) + kRatioMarginDefinition)),
      field("functions", array(lamp.functions, functionJson)),
      field("ratios", array(lamp.ratios, ratioJson)),
      field("context", contextJson(ctx)),
  };
  return "{\n" + join(top, "  ") + "}\n";
}

}  // namespace lampyris::regulation
