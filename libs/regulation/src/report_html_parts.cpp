// The pieces of report.html that the single-function page and the lamp page share
// (report_html_parts.h).
#include "report_html_parts.h"

#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation::detail {

const char* const kStyle = R"css(
body{font-family:sans-serif;margin:24px auto;max-width:1000px;color:#222}
h1{font-size:22px;margin-bottom:4px} h2{font-size:17px;margin-top:28px;border-bottom:1px solid #ccc}
.verdict{font-size:30px;font-weight:bold;padding:12px 18px;border-radius:6px;color:white;display:inline-block}
.pass{background:#1a9850} .fail{background:#d73027} .undecided{background:#f08c00} .not_checked{background:#999}
table{border-collapse:collapse;font-size:13px} td,th{border:1px solid #ddd;padding:3px 7px;text-align:right}
th{background:#f0f0f0} td.l,th.l{text-align:left}
span.v{padding:1px 6px;border-radius:3px;color:white;font-size:12px}
.small{font-size:12px;color:#555} h3{font-size:15px;margin-bottom:6px}
figure.image-view{margin:0 0 14px 0} figure.image-view img{display:block;image-rendering:pixelated}
figcaption{font-size:12px;color:#555;max-width:760px;margin-top:4px} pre{background:#f6f6f6;padding:8px;font-size:12px;overflow-x:auto}
)css";

std::string badge(Verdict v) { return "<span class='v " + toString(v) + "'>" + toString(v) + "</span>"; }

std::string pct(double margin) { return std::isfinite(margin) ? fmt(100 * margin, 3) + " %" : "–"; }
std::string pointTable(const Verdicts& v) {
  std::string s =
      "<h2>Test points</h2>\n<table id='points'><tr><th class='l'>point</th><th>H (deg)</th><th>V (deg)</th><th>min "
      "(cd)</th><th>max (cd)</th>"
      "<th>value (cd)</th><th>interval (cd)</th><th>margin</th><th>±</th><th class='l'>against</th><th "
      "class='l'>verdict</th><th "
      "class='l'>basis</th></tr>\n";
  // Which limit the margin is against: the point's governing one.
  auto against = [](const PointResult& p) {
    return p.governedByMax ? "max " + fmt(p.point.maxCd) + " cd" : "min " + fmt(p.point.minCd) + " cd";
  };
  for (size_t i = 0; i < v.points.size(); ++i) {
    const auto& p = v.points[i];
    char attrs[120];
    std::snprintf(attrs, sizeof attrs, " id='point-%zu' class='testpoint' data-h='%g' data-v='%g'", i, p.point.at.hDeg,
                  p.point.at.vDeg);
    std::string basis = p.point.basis;
    if (p.passedViaGroup) basis += "; passes by its group total";
    if (p.point.group >= 0) basis += "; group " + v.regulation.groups[size_t(p.point.group)].name;
    s += "<tr" + std::string(attrs) + "><td class='l'>" + htmlEscape(p.point.name) + "</td><td>" +
         fmt(p.point.at.hDeg) + "</td><td>" + fmt(p.point.at.vDeg) + "</td><td>" +
         (p.point.minCd > 0 ? fmt(p.point.minCd) : "–") + "</td><td>" +
         (std::isfinite(p.point.maxCd) ? fmt(p.point.maxCd) : "–") + "</td><td>" + fmt(p.valueCd) + "</td><td>" +
         fmt(p.lowCd) + " – " + fmt(p.highCd) + "</td><td>" + pct(p.margin) + "</td><td>" + pct(p.marginHalfWidth) +
         "</td><td class='l'>" + against(p) + "</td><td class='l'>" + badge(p.verdict) + "</td><td class='l small'>" +
         htmlEscape(basis) + "</td></tr>\n";
  }
  return s + "</table>\n";
}

std::string groupTable(const Verdicts& v) {
  if (v.groups.empty()) return "";
  std::string s =
      "<h2>Zones (groups)</h2>\n<table id='zones'><tr><th class='l'>group</th><th>total (cd)</th><th>required "
      "(cd)</th><th>± (cd)</th>"
      "<th>margin</th><th>±</th><th class='l'>verdict</th></tr>\n";
  for (const auto& g : v.groups)
    s += "<tr><td class='l'>" + htmlEscape(g.name) + "</td><td>" + fmt(g.totalCd) + "</td><td>" + fmt(g.minTotalCd) +
         "</td><td>" + fmt(g.halfWidthCd, 2) + "</td><td>" + pct(g.margin) + "</td><td>" + pct(g.marginHalfWidth) +
         "</td><td class='l'>" + badge(g.verdict) + "</td></tr>\n";
  return s + "</table>\n<p class='small'>Point rule: " + toString(v.regulation.pointRule) + ".</p>\n";
}

std::string ruleTable(const Verdicts& v) {
  std::string s;
  if (!v.rules.empty()) {
    s += "<h2>Rules over many directions</h2>\n<table id='rules'><tr><th "
         "class='l'>rule</th><th>directions</th><th>worst H</th><th>worst V</th>"
         "<th>value (cd)</th><th>limit (cd)</th><th>margin</th><th>failed</th><th>undecided</th><th "
         "class='l'>verdict</th></tr>\n";
    for (const auto& r : v.rules)
      s += "<tr><td class='l'>" + htmlEscape(r.name) + "<div class='small'>" + htmlEscape(r.description) +
           "</div></td><td>" + std::to_string(r.directions) + "</td><td>" + fmt(r.worst.hDeg) + "</td><td>" +
           fmt(r.worst.vDeg) + "</td><td>" + fmt(r.worstValueCd) + "</td><td>" + fmt(r.limitCd) + "</td><td>" +
           pct(r.margin) + "</td><td>" + std::to_string(r.failed) + "</td><td>" + std::to_string(r.undecided) +
           "</td><td class='l'>" + badge(r.verdict) + "</td></tr>\n";
    s += "</table>\n";
  }
  return s;
}

std::string notCheckedList(const std::vector<NotChecked>& list) {
  if (list.empty()) return "";
  std::string s = "<h2>Not checked</h2>\n<ul class='small'>\n";
  for (const auto& n : list) s += "<li><b>" + htmlEscape(n.rule) + "</b>: " + htmlEscape(n.reason) + "</li>\n";
  return s + "</ul>\n";
}

std::string colourSection(const Verdicts& v) {
  std::string s = "<h2>Colour</h2>\n";
  const auto& c = v.color;
  if (c.known)
    s += "<p id='color'>Lamp chromaticity (x, y) = (" + fmt(c.x, 4) + ", " + fmt(c.y, 4) + ")" +
         (c.sigma > 0 ? ", σ = " + fmt(c.sigma, 2) : ", σ unknown") + "; region <b>" + htmlEscape(c.region) + "</b> (" +
         htmlEscape(v.regulation.color.cite) + " [" + htmlEscape(v.regulation.color.status) +
         "]): " + badge(c.verdict) + "</p>\n";
  else
    s += "<p id='color'>The intensity grid carries no chromaticity: colour " + badge(c.verdict) + " (region " +
         htmlEscape(c.region) + ").</p>\n";
  if (!c.lines.empty()) {
    s += "<table><tr><th class='l'>boundary</th><th class='l'>line</th><th>distance inside</th><th "
         "class='l'>verdict</th></tr>\n";
    for (const auto& l : c.lines)
      s += "<tr><td class='l'>" + htmlEscape(l.name) + "</td><td class='l'>" + htmlEscape(l.line) + "</td><td>" +
           fmt(l.distance, 3) + "</td><td class='l'>" + badge(l.verdict) + "</td></tr>\n";
    s += "</table>\n";
  }
  return s + detail::cieSvg(v) +
         "<p class='small'>Spectral locus from the embedded CIE 1931 2° table (380–700 nm); region: locus clipped by "
         "the boundary lines.</p>\n";
}

namespace {
Result<std::string> embeddedPng(const ReportContext::ImageView& view) {
  auto bytes = readWholeFile(view.pngPath);
  if (!bytes) return bytes.error().withContext("while embedding an image in report.html");
  if (bytes->size() < 8 || bytes->compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
    return makeError(view.pngPath, 0, "found a file that is not a PNG (no PNG signature), expected a PNG image");
  return "<figure class='image-view'><img alt='" + htmlEscape(view.caption) + "' src='data:image/png;base64," +
         detail::base64(*bytes) + "'/><figcaption>" + htmlEscape(view.caption) + "</figcaption></figure>\n";
}

}  // namespace

Result<std::string> imagesSection(const ReportContext& ctx) {
  std::vector<const ReportContext::Image*> all;
  for (const auto& im : ctx.images) all.push_back(&im);
  return imagesSection(all, "<h2>Lit appearance</h2>");
}

Result<std::string> imagesSection(const std::vector<const ReportContext::Image*>& images, const std::string& heading) {
  if (images.empty()) return std::string();
  std::string s = heading + "\n";
  for (const ReportContext::Image* image : images) {
    const ReportContext::Image& im = *image;
    s += "<section class='image'>\n<h3>" + htmlEscape(im.title) + "</h3>\n";
    for (const auto& view : im.views) {
      LAMPYRIS_ASSIGN_OR_RETURN(auto figure, embeddedPng(view));
      s += figure;
    }
    if (!im.figures.empty()) {
      s += "<table class='image-figures'>\n";
      for (const auto& [k, val] : im.figures)
        s += "<tr><th class='l'>" + htmlEscape(k) + "</th><td>" + htmlEscape(val) + "</td></tr>\n";
      s += "</table>\n";
    }
    s += "</section>\n";
  }
  return s;
}

std::string toleranceSection(const ReportContext& ctx) {
  if (!ctx.tolerance) return "";
  const ReportContext::ToleranceStudy& t = *ctx.tolerance;
  std::string s = "<section id='tolerance'>\n<h2>Tolerances</h2>\n<p id='tolerance-yield'>" + htmlEscape(t.summary) +
                  "</p>\n<table id='tolerance-points'><tr>";
  for (size_t i = 0; i < t.header.size(); ++i)
    s += std::string(i ? "<th>" : "<th class='l'>") + htmlEscape(t.header[i]) + "</th>";
  s += "</tr>\n";
  for (const auto& row : t.rows) {
    s += "<tr>";
    for (size_t i = 0; i < row.size(); ++i)
      s += std::string(i ? "<td>" : "<td class='l'>") + htmlEscape(row[i]) + "</td>";
    s += "</tr>\n";
  }
  s += "</table>\n";
  for (const auto& h : t.histograms)
    s += "<figure class='tolerance-histogram' data-point='" + htmlEscape(h.title) + "'>" +
         detail::histogramSvg(h.valuesCd, h.minCd, h.maxCd, h.title) + "<figcaption>" + htmlEscape(h.caption) +
         "</figcaption></figure>\n";
  if (!t.note.empty()) s += "<p class='small'>" + htmlEscape(t.note) + "</p>\n";
  return s + "</section>\n";
}

std::string prefixIds(const std::string& html, const std::string& prefix) {
  std::string out;
  out.reserve(html.size() + 64);
  size_t from = 0;
  while (true) {
    const size_t id = html.find("id='", from), url = html.find("url(#", from);
    const size_t at = std::min(id, url);
    if (at == std::string::npos) break;
    const size_t n = at == id ? 4 : 5;
    out.append(html, from, at + n - from);
    out += prefix;
    from = at + n;
  }
  return out.append(html, from, std::string::npos);
}

}  // namespace lampyris::regulation::detail
