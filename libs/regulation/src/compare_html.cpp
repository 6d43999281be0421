// compare.html (compare.h): one self-contained page, no script: both verdicts, the alignment, the
// fluxes, the report's isocandela plot of each side, the ratio map and the test points.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lampyris/regulation/compare.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation {

namespace {

using detail::fmt;

using Context = std::vector<std::pair<std::string, std::string>>;

// Diverging colour of a ratio: blue below 1, white at 1, red above, saturated at ×2 and ÷2;
// grey where the measurement is 0.
std::string ratioColour(double r) {
  if (!std::isfinite(r) || !(r > 0)) return "#bbbbbb";
  const double t = std::clamp(std::log2(r), -1.0, 1.0);
  const int fade = int(std::lround(255 * (1 - std::abs(t))));
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", t > 0 ? 255 : fade, fade, t < 0 ? 255 : fade);
  return buf;
}

// The ratio per bin as cells in (H, V), the test points as circles, a legend.
std::string ratioMapSvg(const Comparison& c) {
  const IntensityGrid& g = c.simulated;
  const int nh = g.h.count(), nv = g.v.count();
  const double x0 = 60, y0 = 20, w = 640;
  const double hgt = std::clamp(w * (nv * g.v.step) / (nh * g.h.step), 160.0, 420.0);
  const double cw = w / nh, ch = hgt / nv;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns='http://www.w3.org/2000/svg' id='ratio-map' width='%.0f' height='%.0f' "
                "font-family='sans-serif' font-size='12'>\n",
                x0 + w + 160, y0 + hgt + 50);
  std::string s = buf;
  for (int iv = 0; iv < nv; ++iv)
    for (int ih = 0; ih < nh; ++ih) {
      const double r = c.ratio[g.index(ih, iv)];
      std::snprintf(buf, sizeof buf,
                    "<rect class='bin' x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='%s'><title>H %g, V %g: "
                    "simulated / measured %s</title></rect>",
                    x0 + ih * cw, y0 + (nv - 1 - iv) * ch, cw + 0.3, ch + 0.3, ratioColour(r).c_str(), g.h.at(ih),
                    g.v.at(iv), fmt(r).c_str());
      s += buf;
    }
  auto x = [&](double h) { return x0 + (h - g.h.start + g.h.step / 2) / (nh * g.h.step) * w; };
  auto y = [&](double v) { return y0 + hgt - (v - g.v.start + g.v.step / 2) / (nv * g.v.step) * hgt; };
  for (const auto& p : c.points) {
    std::snprintf(buf, sizeof buf,
                  "\n<circle class='testpoint' cx='%.1f' cy='%.1f' r='4' fill='none' stroke='#000'><title>%s: ratio "
                  "%s</title></circle>",
                  x(p.at.hDeg), y(p.at.vDeg), htmlEscape(p.name).c_str(), fmt(p.ratio).c_str());
    s += buf;
  }
  std::snprintf(buf, sizeof buf,
                "\n<rect x='%.0f' y='%.0f' width='%.0f' height='%.0f' fill='none' stroke='#333'/>"
                "<text x='%.0f' y='%.0f' text-anchor='middle'>H %s … %s deg (bins of %g deg)</text>"
                "<text x='%.0f' y='%.0f' text-anchor='end'>V %s</text><text x='%.0f' y='%.0f' "
                "text-anchor='end'>V %s</text>\n",
                x0, y0, w, hgt, x0 + w / 2, y0 + hgt + 20, fmt(g.h.start).c_str(), fmt(g.h.at(nh - 1)).c_str(),
                g.h.step, x0 - 6, y0 + hgt, fmt(g.v.start).c_str(), x0 - 6, y0 + 12, fmt(g.v.at(nv - 1)).c_str());
  s += buf;
  const char* legend[] = {"2", "1.41", "1", "0.71", "0.5"};
  for (int k = 0; k < 5; ++k) {
    const double r = std::pow(2.0, 1 - 0.5 * k);
    std::snprintf(buf, sizeof buf,
                  "<rect x='%.0f' y='%.0f' width='14' height='14' fill='%s' stroke='#333'/><text x='%.0f' "
                  "y='%.0f'>%s</text>",
                  x0 + w + 20, y0 + 22.0 * k, ratioColour(r).c_str(), x0 + w + 40, y0 + 22.0 * k + 12, legend[k]);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "<text x='%.0f' y='%.0f'>grey: measured 0</text>\n</svg>\n", x0 + w + 20,
                y0 + 22.0 * 5 + 12);
  return s + buf;
}

std::string row(const std::vector<std::string>& cells, const char* tag = "td") {
  std::string s = "<tr>";
  for (const auto& c : cells) s += std::string("<") + tag + ">" + htmlEscape(c) + "</" + tag + ">";
  return s + "</tr>\n";
}

const PointResult* pointNamed(const Verdicts& v, const std::string& name) {
  for (const auto& p : v.points)
    if (p.point.name == name) return &p;
  return nullptr;
}

std::string pointsTable(const Comparison& c) {
  std::string s =
      "<table id='points'>\n" + row({"point", "H", "V", "min cd", "max cd", "measured cd", "measured verdict",
                                     "simulated cd", "rel. noise", "simulated verdict", "sim / meas"},
                                    "th");
  for (const auto& p : c.points) {
    const PointResult* m = pointNamed(c.measuredVerdicts, p.name);
    const PointResult* sim = pointNamed(c.simulatedVerdicts, p.name);
    s += row({p.name, fmt(p.at.hDeg), fmt(p.at.vDeg), m ? fmt(m->point.minCd) : "", m ? fmt(m->point.maxCd) : "",
              fmt(p.measuredCd), m ? toString(m->verdict) : "", fmt(p.simulatedCd), fmt(p.simulatedRelNoise),
              sim ? toString(sim->verdict) : "", fmt(p.ratio)});
  }
  return s + "</table>\n";
}

// The report's isocandela plot of one side, its id made unique on the page.
std::string isocandelaOf(const IntensityGrid& g, const Verdicts& v, const std::string& side, double peakCd) {
  std::string svg = detail::isocandelaSvg(g, v, peakCd);
  const std::string id = "id='isocandela'";
  if (const size_t at = svg.find(id); at != std::string::npos)
    svg.replace(at, id.size(), "id='isocandela-" + side + "'");
  return svg;
}

}  // namespace

Result<std::string> compareHtml(const Comparison& c, const Context& context) {
  const double peak = std::max(*std::max_element(c.measured.Y.begin(), c.measured.Y.end()),
                               *std::max_element(c.simulated.Y.begin(), c.simulated.Y.end()));
  const Regulation& reg = c.simulatedVerdicts.regulation;
  const std::string title = "Measured against simulated: " + reg.request.standard + " " + reg.request.function +
                            (reg.request.category.empty() ? "" : " " + reg.request.category);
  std::string s = "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" + htmlEscape(title) +
                  "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
                  "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}</style></head><body>\n";
  s += "<h1>" + htmlEscape(title) + "</h1>\n<p id='verdicts' data-measured='" + toString(c.measuredVerdicts.verdict) +
       "' data-simulated='" + toString(c.simulatedVerdicts.verdict) + "'>measured: <b>" +
       toString(c.measuredVerdicts.verdict) + "</b>, simulated: <b>" + toString(c.simulatedVerdicts.verdict) +
       "</b></p>\n";
  s += "<h2>Alignment</h2>\n<p id='alignment'>" + htmlEscape(c.alignmentNote) + "</p>\n";
  s += "<h2>Flux</h2>\n<table id='flux'>\n" + row({"", "lm"}, "th") +
       row({"measured, whole file", fmt(c.measuredFileLm, 6)}) +
       row({"measured, in the simulation's bins", fmt(c.measuredInGridLm, 6)}) +
       row({"simulated, in its bins", fmt(c.simulatedInGridLm, 6)}) + "</table>\n";
  s += "<h2>Isocandela plots</h2>\n<p>Both plots are the report's, on one log scale: from the brighter "
       "of the two peaks down 3 decades.</p>\n<figure><figcaption>measured</figcaption>" +
       isocandelaOf(c.measured, c.measuredVerdicts, "measured", peak) + "</figure>\n<figure><figcaption>simulated" +
       "</figcaption>" + isocandelaOf(c.simulated, c.simulatedVerdicts, "simulated", peak) + "</figure>\n";
  s += "<h2>Ratio simulated / measured per bin</h2>\n" + ratioMapSvg(c);
  s += "<h2>Test points</h2>\n" + pointsTable(c);
  s += "<h2>Details</h2>\n<table id='context'>\n";
  for (const auto& [k, v] : context) s += row({k, v});
  s += "</table>\n</body></html>\n";
  return s;
}

}  // namespace lampyris::regulation
