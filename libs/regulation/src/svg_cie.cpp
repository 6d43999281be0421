// The CIE 1931 (x, y) diagram: the spectral locus from the embedded CIE table (cie.h), the
// colour region as the locus polygon clipped by the boundary half-planes, and the lamp's (x, y)
// with its interval. Two panels: the whole diagram and a zoom on the region.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lampyris/core/cie.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation::detail {

namespace {

using Polygon = std::vector<std::pair<double, double>>;

Polygon spectralLocus() {
  Polygon p;
  for (int nm = 380; nm <= 700; ++nm) {
    const XYZ c = cmf(nm);
    if (c.sum() > 0) p.emplace_back(c.x(), c.y());
  }
  return p;  // closed by the purple line from 700 nm back to 380 nm
}

// Sutherland–Hodgman: the part of `poly` inside the half-plane.
Polygon clip(const Polygon& poly, const HalfPlane& h) {
  Polygon out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    const double da = h.insideDistance(a.first, a.second), db = h.insideDistance(b.first, b.second);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out.emplace_back(a.first + t * (b.first - a.first), a.second + t * (b.second - a.second));
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

struct Panel {
  double x0, x1, y0, y1;  // chromaticity shown
  double px, py, size;    // pixels (square)
  double sx(double x) const { return px + (x - x0) / (x1 - x0) * size; }
  double sy(double y) const { return py + (y1 - y) / (y1 - y0) * size; }
  std::string path(const Polygon& p) const {
    std::string d;
    for (size_t i = 0; i < p.size(); ++i) d += (i ? "L" : "M") + num(sx(p[i].first)) + " " + num(sy(p[i].second));
    return d + "Z";
  }
};

std::string panel(const Panel& pn, const Polygon& locus, const Polygon& region, const Verdicts& v, bool labels,
                  const std::string& id) {
  std::string s = "<clipPath id='" + id + "-clip'><rect x='" + num(pn.px) + "' y='" + num(pn.py) + "' width='" +
                  num(pn.size) + "' height='" + num(pn.size) + "'/></clipPath>\n<g clip-path='url(#" + id +
                  "-clip)'>\n";
  s += "<rect x='" + num(pn.px) + "' y='" + num(pn.py) + "' width='" + num(pn.size) + "' height='" + num(pn.size) +
       "' fill='#f7f7f7'/>\n";
  s += "<path d='" + pn.path(locus) + "' fill='white' stroke='#222' stroke-width='1.2'/>\n";
  if (!region.empty())
    s += "<path class='boundary' d='" + pn.path(region) + "' fill='" +
         (v.color.verdict == Verdict::Fail ? "#f4a582" : "#92c5de") +
         "' fill-opacity='0.6' stroke='#2166ac' stroke-width='1.2'><title>" +
         htmlEscape(v.regulation.color.name + " (" + v.regulation.color.cite + ")") + "</title></path>\n";
  if (labels)
    for (int nm : {460, 480, 500, 520, 540, 560, 580, 600, 620, 700}) {
      const XYZ c = cmf(nm);
      s += "<text x='" + num(pn.sx(c.x()) + 4) + "' y='" + num(pn.sy(c.y())) + "' font-size='10'>" +
           std::to_string(nm) + "</text>\n";
    }
  if (v.color.known) {
    const double x = pn.sx(v.color.x), y = pn.sy(v.color.y);
    if (v.color.sigma > 0)
      s += "<circle cx='" + num(x) + "' cy='" + num(y) + "' r='" +
           num(v.z * v.color.sigma / (pn.x1 - pn.x0) * pn.size) +
           "' fill='none' stroke='#333' stroke-dasharray='3 2'/>\n";
    s += "<path class='lamp-xy' d='M" + num(x - 6) + " " + num(y) + "L" + num(x + 6) + " " + num(y) + "M" + num(x) +
         " " + num(y - 6) + "L" + num(x) + " " + num(y + 6) + "' stroke='" + verdictColour(v.color.verdict) +
         "' stroke-width='2.5'><title>lamp (x, y) = (" + fmt(v.color.x) + ", " + fmt(v.color.y) + ")</title></path>\n";
  }
  s += "</g>\n<rect x='" + num(pn.px) + "' y='" + num(pn.py) + "' width='" + num(pn.size) + "' height='" +
       num(pn.size) + "' fill='none' stroke='#333'/>\n";
  s += "<text x='" + num(pn.px) + "' y='" + num(pn.py + pn.size + 16) + "'>x " + fmt(pn.x0, 3) + "</text><text x='" +
       num(pn.px + pn.size) + "' y='" + num(pn.py + pn.size + 16) + "' text-anchor='end'>x " + fmt(pn.x1, 3) +
       "</text>\n";
  s += "<text x='" + num(pn.px - 4) + "' y='" + num(pn.py + pn.size) + "' text-anchor='end'>y " + fmt(pn.y0, 3) +
       "</text><text x='" + num(pn.px - 4) + "' y='" + num(pn.py + 10) + "' text-anchor='end'>y " + fmt(pn.y1, 3) +
       "</text>\n";
  return s;
}

}  // namespace

std::string cieSvg(const Verdicts& v) {
  const Polygon locus = spectralLocus();
  // The region: the locus clipped by every line; an area with `either` lines (white, which is
  // not convex) is drawn from its printed corners instead, which bound it completely.
  Polygon region = locus;
  if (v.regulation.color.hasEitherGroups())
    region = v.regulation.color.corners;
  else
    for (const auto& h : v.regulation.color.lines) region = clip(region, h);
  Panel full{0, 0.85, 0, 0.85, 60, 10, 300};
  // Zoom: the region and the lamp's point, padded.
  double xmin = 1, xmax = 0, ymin = 1, ymax = 0;
  Polygon focus = region;
  if (v.color.known) focus.emplace_back(v.color.x, v.color.y);
  for (const auto& [x, y] : focus) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  const double side = std::max({xmax - xmin, ymax - ymin, 0.02}) * 1.3;
  const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
  Panel zoom{cx - side / 2, cx + side / 2, cy - side / 2, cy + side / 2, 440, 10, 300};
  std::string s =
      "<svg xmlns='http://www.w3.org/2000/svg' id='cie' width='780' height='340' font-family='sans-serif' "
      "font-size='12'>\n";
  s += panel(full, locus, region, v, true, "cie-full");
  if (!focus.empty()) s += panel(zoom, locus, region, v, false, "cie-zoom");
  s += "</svg>\n";
  return s;
}

}  // namespace lampyris::regulation::detail
