// report.html of a lamp of several functions (layout in report.h): the lamp verdict, the
// ratios, and a section per function built from the single-function page's pieces
// (report_html_parts.h), the images once.
#include <cctype>
#include <cstdio>

#include "lampyris/core/text.h"
#include "lampyris/regulation/governing.h"
#include "lampyris/regulation/report.h"
#include "report_html_parts.h"
#include "report_json_parts.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation {

using namespace detail;

namespace {

std::string upper(std::string s) {
  for (auto& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lampSummary(const LampVerdicts& lamp, const ReportContext& ctx) {
  std::string s = "<h1>" + htmlEscape(lampTitle(lamp, ctx)) + "</h1>\n";
  s += "<div id='verdict' class='verdict " + toString(lamp.verdict) + "' data-verdict='" + toString(lamp.verdict) +
       "'>" + upper(toString(lamp.verdict)) + "</div>\n<ul id='lamp-summary'>\n";
  for (const auto& f : lamp.functions)
    s += "<li><a href='#function-" + htmlEscape(f.name) + "'>" + htmlEscape(f.name) +
         "</a>: " + htmlEscape(f.verdicts.regulation.title()) + " " + badge(f.verdict) + "</li>\n";
  for (const auto& r : lamp.ratios)
    s += "<li><a href='#ratios'>ratio " + htmlEscape(r.rule) + "</a>: " + htmlEscape(r.numeratorName) + " / " +
         htmlEscape(r.denominatorName) + " " + badge(r.verdict) + "</li>\n";
  return s + "</ul>\n<p id='governing'>" + htmlEscape(marginText(governing(lamp))) +
         "</p>\n<p class='small'>The lamp passes when every function, failed-lamp check and ratio passes.</p>\n";
}

std::string ratioSection(const LampVerdicts& lamp) {
  std::string s = "<section id='ratios'>\n<h2>Ratios between functions</h2>\n";
  if (lamp.ratios.empty()) return s + "<p>No ratio rule applies between these functions.</p>\n</section>\n";
  s += "<table id='ratio-table'><tr><th class='l'>rule</th><th class='l'>numerator</th><th "
       "class='l'>denominator</th><th>directions</th><th>worst H</th><th>worst V</th><th>numerator (cd)</th>"
       "<th>denominator (cd)</th><th>ratio</th><th>required</th><th>margin</th><th>±</th><th>failed</th>"
       "<th>undecided</th><th class='l'>verdict</th></tr>\n";
  for (size_t i = 0; i < lamp.ratios.size(); ++i) {
    const RatioResult& r = lamp.ratios[i];
    s += "<tr id='ratio-" + std::to_string(i) + "'><td class='l'>" + htmlEscape(r.rule) + "<div class='small'>" +
         htmlEscape(r.description) + "</div></td><td class='l'>" + htmlEscape(r.numeratorName) + "</td><td class='l'>" +
         htmlEscape(r.denominatorName) + "</td><td>" + std::to_string(r.directions) + "</td><td>" + fmt(r.worst.hDeg) +
         "</td><td>" + fmt(r.worst.vDeg) + "</td><td>" + fmt(r.numeratorCd) + "</td><td>" + fmt(r.denominatorCd) +
         "</td><td>" + fmt(r.ratio) + "</td><td>" + fmt(r.requiredRatio) + "</td><td>" + pct(r.margin) + "</td><td>" +
         pct(r.marginHalfWidth) + "</td><td>" + std::to_string(r.failed) + "</td><td>" + std::to_string(r.undecided) +
         "</td><td class='l'>" + badge(r.verdict) + "</td></tr>\n";
  }
  return s +
         "</table>\n<p class='small'>Judged on D = numerator − required × denominator from the same photons: pass "
         "when D − z·σ_D ≥ 0, fail when D + z·σ_D &lt; 0. Margin: ratio / required − 1 at the worst "
         "direction.</p>\n</section>\n";
}

std::string failedLamps(const FunctionVerdicts& f) {
  std::string s;
  for (size_t i = 0; i < f.failedLamps.size(); ++i) {
    const auto& [lamp, v] = f.failedLamps[i];
    const std::string inner = pointTable(v) + groupTable(v) + ruleTable(v);
    s += "<section class='failed-lamp' data-lamp='" + htmlEscape(lamp) + "'>\n<h3>With lamp '" + htmlEscape(lamp) +
         "' failed: minima only (UN R148 section 4.8.3.2) " + badge(v.verdict) + "</h3>\n" +
         prefixIds(inner, "failed-" + std::to_string(i) + "-") + "</section>\n";
  }
  return s;
}

// The images of one function ("": the lamp's own, every source at its flux).
std::vector<const ReportContext::Image*> imagesOf(const ReportContext& ctx, const std::string& function) {
  std::vector<const ReportContext::Image*> out;
  for (const auto& im : ctx.images)
    if (im.function == function) out.push_back(&im);
  return out;
}

std::string functionSection(const FunctionVerdicts& f, const IntensityGrid& g, const std::string& images) {
  const Verdicts& v = f.verdicts;
  std::string s = "<h2>" + htmlEscape(f.name) + " " + badge(f.verdict) + "</h2>\n<p class='small'>" +
                  htmlEscape(v.regulation.title()) + " — " + htmlEscape(v.regulation.source) + " [" +
                  htmlEscape(v.regulation.status) + "]; " + htmlEscape(confidenceLine(v)) + "</p>\n";
  if (!v.regulation.note.empty()) s += "<p class='small'>" + htmlEscape(v.regulation.note) + "</p>\n";
  s += "<h3>Isocandela plot</h3>\n" + isocandelaSvg(g, v);
  s += pointTable(v) + groupTable(v) + ruleTable(v) + failedLamps(f) + notCheckedList(f.notChecked) + colourSection(v) +
       images;
  return "<section class='function' id='function-" + htmlEscape(f.name) + "'>\n" + prefixIds(s, f.name + "-") +
         "</section>\n";
}

std::string contextSection(const LampVerdicts& lamp, const std::vector<IntensityGrid>& grids,
                           const ReportContext& ctx) {
  std::string s = "<h2>Run and settings</h2>\n<table id='context'>\n";
  auto row = [&](const std::string& k, const std::string& val) {
    s += "<tr><th class='l'>" + htmlEscape(k) + "</th><td class='l'>" + htmlEscape(val) + "</td></tr>\n";
  };
  for (size_t i = 0; i < lamp.functions.size(); ++i) {
    const Regulation& r = lamp.functions[i].verdicts.regulation;
    row("regulation file of " + lamp.functions[i].name,
        r.file + " (" + r.categoryCite + " [" + r.categoryStatus + "])");
  }
  if (!grids.empty()) {
    row("angle convention", lampyris::toString(grids[0].convention));
    row("grid H", grids[0].h.toString());
    row("grid V", grids[0].v.toString());
  }
  if (!lamp.functions.empty()) row("confidence", confidenceLine(lamp.functions[0].verdicts));
  row("margin", "value/min − 1 for a minimum, 1 − value/max for a maximum, ratio/required − 1; positive passes");
  for (const auto& [k, val] : ctx.info) row(k, val);
  s += "</table>\n";
  if (!ctx.runPlan.empty()) s += "<h2>Run plan</h2>\n<pre>" + htmlEscape(ctx.runPlan) + "</pre>\n";
  return s;
}

}  // namespace

Result<std::string> lampReportHtml(const LampVerdicts& lamp, const std::vector<IntensityGrid>& grids,
                                   const ReportContext& ctx) {
  if (grids.size() != lamp.functions.size())
    return Error{"", 0, 0,
                 "found " + std::to_string(grids.size()) + " intensity grids for a lamp of " +
                     std::to_string(lamp.functions.size()) + " functions, expected one per function in their order"};
  LAMPYRIS_ASSIGN_OR_RETURN(auto images, imagesSection(imagesOf(ctx, ""), "<h2>Lit appearance</h2>"));
  std::string s = "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n<title>" +
                  htmlEscape(lampTitle(lamp, ctx)) + " — " + toString(lamp.verdict) + "</title>\n<style>" + kStyle +
                  "</style>\n</head>\n<body>\n";
  s += lampSummary(lamp, ctx) + ratioSection(lamp);
  for (size_t i = 0; i < lamp.functions.size(); ++i) {
    const std::string& name = lamp.functions[i].name;
    LAMPYRIS_ASSIGN_OR_RETURN(auto own, imagesSection(imagesOf(ctx, name), "<h3>Lit appearance</h3>"));
    s += functionSection(lamp.functions[i], grids[i], own);
  }
  s += images + toleranceSection(ctx) + contextSection(lamp, grids, ctx);
  return s + "</body>\n</html>\n";
}

Status writeLampReports(const std::string& dir, const LampVerdicts& lamp, const std::vector<IntensityGrid>& grids,
                        const ReportContext& ctx) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto html, lampReportHtml(lamp, grids, ctx));
  LAMPYRIS_TRY(writeFileAtomically(dir + "/report.json", lampReportJson(lamp, ctx)));
  return writeFileAtomically(dir + "/report.html", html);
}

}  // namespace lampyris::regulation
