// report.html: one self-contained page, readable top-down: verdict, plot, table, colour,
// details (layout in report.h). No script and no external resource.
#include <cctype>
#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "lampyris/regulation/governing.h"
#include "lampyris/regulation/report.h"
#include "report_html_parts.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation {

using detail::fmt;
using namespace detail;  // the shared pieces (report_html_parts.h)

namespace {

std::string summary(const Verdicts& v, const ReportContext& ctx) {
  int counts[4] = {0, 0, 0, 0};
  for (const auto& p : v.points) ++counts[int(p.verdict)];
  std::string s = "<h1>" + htmlEscape(ctx.title.empty() ? v.regulation.title() : ctx.title) + "</h1>\n";
  s += "<p class='small'>" + htmlEscape(v.regulation.title()) + " — " + htmlEscape(v.regulation.source) + " [" +
       htmlEscape(v.regulation.status) + "]</p>\n";
  std::string verdictText = toString(v.verdict);
  for (auto& c : verdictText) c = char(std::toupper(static_cast<unsigned char>(c)));
  s += "<div id='verdict' class='verdict " + toString(v.verdict) + "' data-verdict='" + toString(v.verdict) + "'>" +
       verdictText + "</div>\n";
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "<p>%zu test points: %d pass, %d fail, %d undecided at %g %% confidence; %zu groups, %zu direction "
                "rules, colour %s.</p>\n",
                v.points.size(), counts[0], counts[1], counts[2], 100 * v.options.confidence, v.groups.size(),
                v.rules.size(), toString(v.color.verdict).c_str());
  s += buf;
  s += "<p id='governing'>" + htmlEscape(marginText(governing(v))) + "</p>\n";
  if (!v.regulation.note.empty()) s += "<p class='small'>" + htmlEscape(v.regulation.note) + "</p>\n";
  return s;
}
std::string contextSection(const Verdicts& v, const IntensityGrid& g, const ReportContext& ctx) {
  std::string s = "<h2>Run and settings</h2>\n<table id='context'>\n";
  auto row = [&](const std::string& k, const std::string& val) {
    s += "<tr><th class='l'>" + htmlEscape(k) + "</th><td class='l'>" + htmlEscape(val) + "</td></tr>\n";
  };
  row("regulation file", v.regulation.file);
  row("category source", v.regulation.categoryCite + " [" + v.regulation.categoryStatus + "]");
  row("angle convention", lampyris::toString(g.convention));
  row("grid H", g.h.toString());
  row("grid V", g.v.toString());
  row("confidence", confidenceLine(v));
  row("margin", "value/min − 1 for a minimum, 1 − value/max for a maximum; positive passes");
  for (const auto& [k, val] : ctx.info) row(k, val);
  s += "</table>\n";
  if (!ctx.runPlan.empty()) s += "<h2>Run plan</h2>\n<pre>" + htmlEscape(ctx.runPlan) + "</pre>\n";
  return s;
}
}  // namespace

std::string confidenceLine(const Verdicts& v) {
  char conf[240];
  const double pct = 100 * v.options.confidence;
  if (v.noiseMethod == NoiseMethod::None || !std::isfinite(v.noiseDof))
    std::snprintf(conf, sizeof conf, "%g %% two-sided, z = %.4f (%s)", pct, v.z,
                  v.noiseMethod == NoiseMethod::None ? "no noise: measured values" : "normal quantile");
  else
    std::snprintf(
        conf, sizeof conf,
        "%g %% two-sided, t = %.4f (Student t, %.0f degrees of freedom: σ = rel_noise × value from %s)", pct, v.z,
        v.noiseDof,
        v.noiseMethod == NoiseMethod::Batches ? "the photon batches of every pass" : "the spread of the passes");
  return conf;
}

Result<std::string> reportHtml(const Verdicts& v, const IntensityGrid& g, const ReportContext& ctx) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto images, imagesSection(ctx));
  std::string s = "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n<title>" +
                  htmlEscape(ctx.title.empty() ? v.regulation.title() : ctx.title) + " — " + toString(v.verdict) +
                  "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  s += summary(v, ctx);
  s += "<h2>Isocandela plot</h2>\n" + detail::isocandelaSvg(g, v) +
       "<p class='small'>log scale, 3 decades; white lines at 1-2-5 cd levels; circles: test points (green pass, red "
       "fail, orange undecided); crosses: "
       "the worst direction of each rule.</p>\n";
  s += pointTable(v) + groupTable(v) + ruleTable(v) + notCheckedList(v.regulation.notChecked) + colourSection(v) +
       images + toleranceSection(ctx) + contextSection(v, g, ctx);
  return s + "</body>\n</html>\n";
}

Status writeReports(const std::string& dir, const Verdicts& v, const IntensityGrid& g, const ReportContext& ctx) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto html, reportHtml(v, g, ctx));
  LAMPYRIS_TRY(writeFileAtomically(dir + "/report.json", reportJson(v, ctx)));
  return writeFileAtomically(dir + "/report.html", html);
}

}  // namespace lampyris::regulation