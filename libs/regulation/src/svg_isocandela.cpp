// The isocandela plot: a log-scaled map of the grid (block-averaged to at most 160 × 80
// cells), contour lines by marching squares at 1-2-5 levels, and every test point as a circle
// coloured by its verdict.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lampyris/core/display_colour.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation::detail {

std::string verdictColour(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "#1a9850";
    case Verdict::Fail:
      return "#d73027";
    case Verdict::Undecided:
      return "#fdae61";
    case Verdict::NotChecked:
      return "#999999";
  }
  return "#000000";
}

namespace {

// A block-averaged copy of the grid's Y with the H, V of each cell centre.
struct Field2D {
  int nh = 0, nv = 0;
  std::vector<double> h, v, value;  // value[iv * nh + ih]
  double at(int ih, int iv) const { return value[size_t(iv) * size_t(nh) + size_t(ih)]; }
};

Field2D blockAverage(const IntensityGrid& g, int maxH, int maxV) {
  const int bh = std::max(1, (g.h.count() + maxH - 1) / maxH), bv = std::max(1, (g.v.count() + maxV - 1) / maxV);
  Field2D f;
  f.nh = (g.h.count() + bh - 1) / bh;
  f.nv = (g.v.count() + bv - 1) / bv;
  for (int i = 0; i < f.nh; ++i)
    f.h.push_back(g.h.at(std::min(g.h.count() - 1, i * bh)) +
                  0.5 * (std::min(bh, g.h.count() - i * bh) - 1) * g.h.step);
  for (int j = 0; j < f.nv; ++j)
    f.v.push_back(g.v.at(std::min(g.v.count() - 1, j * bv)) +
                  0.5 * (std::min(bv, g.v.count() - j * bv) - 1) * g.v.step);
  f.value.assign(size_t(f.nh) * size_t(f.nv), 0);
  for (int j = 0; j < f.nv; ++j)
    for (int i = 0; i < f.nh; ++i) {
      double sum = 0;
      int n = 0;
      for (int iv = j * bv; iv < std::min(g.v.count(), (j + 1) * bv); ++iv)
        for (int ih = i * bh; ih < std::min(g.h.count(), (i + 1) * bh); ++ih, ++n) sum += g.intensity(ih, iv);
      f.value[size_t(j) * size_t(f.nh) + size_t(i)] = n ? sum / n : 0;
    }
  return f;
}

// The project's false-colour map (viridis) for t in [0, 1], as #rrggbb.
std::string ramp(double t) {
  const Rgb8 c = falseColour(t);
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

struct Frame {
  double h0, h1, v0, v1;  // degrees shown
  double x0, y0, w, hgt;  // pixels
  double x(double h) const { return x0 + (h - h0) / (h1 - h0) * w; }
  double y(double v) const { return y0 + (v1 - v) / (v1 - v0) * hgt; }
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

double tickStep(double range) {
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 45.0, 90.0})
    if (range / s <= 12) return s;
  return 180;
}

std::string axes(const Frame& f) {
  std::string s = "<rect x='" + num(f.x0) + "' y='" + num(f.y0) + "' width='" + num(f.w) + "' height='" + num(f.hgt) +
                  "' fill='none' stroke='#333'/>\n";
  const double sh = tickStep(f.h1 - f.h0), sv = tickStep(f.v1 - f.v0);
  for (double h = std::ceil(f.h0 / sh) * sh; h <= f.h1 + 1e-9; h += sh)
    s += "<line x1='" + num(f.x(h)) + "' y1='" + num(f.y0 + f.hgt) + "' x2='" + num(f.x(h)) + "' y2='" +
         num(f.y0 + f.hgt + 5) + "' stroke='#333'/><text x='" + num(f.x(h)) + "' y='" + num(f.y0 + f.hgt + 18) +
         "' text-anchor='middle'>" + fmt(h) + "</text>\n";
  for (double v = std::ceil(f.v0 / sv) * sv; v <= f.v1 + 1e-9; v += sv)
    s += "<line x1='" + num(f.x0 - 5) + "' y1='" + num(f.y(v)) + "' x2='" + num(f.x0) + "' y2='" + num(f.y(v)) +
         "' stroke='#333'/><text x='" + num(f.x0 - 8) + "' y='" + num(f.y(v) + 4) + "' text-anchor='end'>" + fmt(v) +
         "</text>\n";
  s += "<text x='" + num(f.x0 + f.w / 2) + "' y='" + num(f.y0 + f.hgt + 36) + "' text-anchor='middle'>H (deg)</text>\n";
  s += "<text x='" + num(f.x0 - 40) + "' y='" + num(f.y0 + f.hgt / 2) +
       "' text-anchor='middle' transform='rotate(-90 " + num(f.x0 - 40) + " " + num(f.y0 + f.hgt / 2) +
       ")'>V (deg)</text>\n";
  return s;
}

// Marching squares on the cell-centre lattice: one path of segments per level.
std::string contour(const Field2D& f, const Frame& fr, double level) {
  std::string d;
  auto interp = [&](double a, double b, double va, double vb) { return a + (level - va) / (vb - va) * (b - a); };
  for (int j = 0; j + 1 < f.nv; ++j)
    for (int i = 0; i + 1 < f.nh; ++i) {
      const double c[4] = {f.at(i, j), f.at(i + 1, j), f.at(i + 1, j + 1), f.at(i, j + 1)};
      const double hx[4] = {f.h[size_t(i)], f.h[size_t(i + 1)], f.h[size_t(i + 1)], f.h[size_t(i)]};
      const double vy[4] = {f.v[size_t(j)], f.v[size_t(j)], f.v[size_t(j + 1)], f.v[size_t(j + 1)]};
      std::vector<std::pair<double, double>> cross;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        if ((c[a] >= level) != (c[b] >= level))
          cross.emplace_back(interp(hx[a], hx[b], c[a], c[b]), interp(vy[a], vy[b], c[a], c[b]));
      }
      for (size_t k = 0; k + 1 < cross.size(); k += 2)
        d += "M" + num(fr.x(cross[k].first)) + " " + num(fr.y(cross[k].second)) + "L" + num(fr.x(cross[k + 1].first)) +
             " " + num(fr.y(cross[k + 1].second));
    }
  return d;
}

}  // namespace

std::string isocandelaSvg(const IntensityGrid& g, const Verdicts& verdicts, double peakCd) {
  const Field2D f = blockAverage(g, 160, 80);
  const double hs = g.h.step / 2, vs = g.v.step / 2;
  Frame fr{g.h.at(0) - hs, g.h.at(g.h.count() - 1) + hs, g.v.at(0) - vs, g.v.at(g.v.count() - 1) + vs, 60, 20, 640, 0};
  fr.hgt = std::clamp(fr.w * (fr.v1 - fr.v0) / (fr.h1 - fr.h0), 200.0, 420.0);
  const double peak = peakCd > 0 ? peakCd : *std::max_element(f.value.begin(), f.value.end());
  const double decades = 3;  // the map spans peak/1000 … peak
  std::string s = "<svg xmlns='http://www.w3.org/2000/svg' id='isocandela' width='" + num(fr.x0 + fr.w + 110) +
                  "' height='" + num(fr.y0 + fr.hgt + 50) + "' font-family='sans-serif' font-size='12'>\n";
  s += "<rect x='" + num(fr.x0) + "' y='" + num(fr.y0) + "' width='" + num(fr.w) + "' height='" + num(fr.hgt) +
       "' fill='#20122b'/>\n";
  const double cw = fr.w / f.nh, ch = fr.hgt / f.nv;
  for (int j = 0; j < f.nv; ++j)
    for (int i = 0; i < f.nh; ++i) {
      const double val = f.at(i, j);
      if (!(val > 0) || !(peak > 0)) continue;
      const double t = 1 + std::log10(val / peak) / decades;
      if (t <= 0) continue;
      char cell[120];
      std::snprintf(cell, sizeof cell, "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='%s'/>", fr.x0 + i * cw,
                    fr.y0 + (f.nv - 1 - j) * ch, cw + 0.3, ch + 0.3, ramp(t).c_str());
      s += cell;
    }
  s += "\n";
  if (peak > 0 && f.nh > 1 && f.nv > 1) {
    const double top = std::pow(10.0, std::floor(std::log10(peak)));
    for (double decade = top; decade >= peak / std::pow(10.0, decades); decade /= 10)
      for (double m : {5.0, 2.0, 1.0}) {
        const double level = m * decade;
        if (level >= peak || level < peak / std::pow(10.0, decades)) continue;
        const std::string d = contour(f, fr, level);
        if (!d.empty())
          s += "<path d='" + d + "' fill='none' stroke='white' stroke-width='0.8' opacity='0.8'><title>" + fmt(level) +
               " cd</title></path>\n";
      }
  }
  s += axes(fr);
  for (const auto& p : verdicts.points) {
    char title[200];
    std::snprintf(title, sizeof title, "%s (H %g, V %g): %s cd, required %s..%s cd: %s", p.point.name.c_str(),
                  p.point.at.hDeg, p.point.at.vDeg, fmt(p.valueCd).c_str(), fmt(p.point.minCd).c_str(),
                  fmt(p.point.maxCd).c_str(), toString(p.verdict).c_str());
    s += "<circle class='testpoint' cx='" + num(fr.x(p.point.at.hDeg)) + "' cy='" + num(fr.y(p.point.at.vDeg)) +
         "' r='5' fill='" + verdictColour(p.verdict) + "' stroke='white' stroke-width='1.2'><title>" +
         htmlEscape(title) + "</title></circle>\n";
  }
  for (const auto& r : verdicts.rules) {
    if (r.directions == 0) continue;
    const double x = fr.x(r.worst.hDeg), y = fr.y(r.worst.vDeg);
    s += "<path d='M" + num(x - 5) + " " + num(y - 5) + "L" + num(x + 5) + " " + num(y + 5) + "M" + num(x - 5) + " " +
         num(y + 5) + "L" + num(x + 5) + " " + num(y - 5) + "' stroke='" + verdictColour(r.verdict) +
         "' stroke-width='2.5'><title>" + htmlEscape(r.name) + ": worst direction</title></path>\n";
  }
  // Legend: the log colour scale.
  const double lx = fr.x0 + fr.w + 20;
  for (int k = 0; k < 30; ++k)
    s += "<rect x='" + num(lx) + "' y='" + num(fr.y0 + fr.hgt * (1 - (k + 1) / 30.0)) + "' width='14' height='" +
         num(fr.hgt / 30 + 0.3) + "' fill='" + ramp((k + 0.5) / 30) + "'/>";
  s += "\n<text x='" + num(lx + 18) + "' y='" + num(fr.y0 + 10) + "'>" + fmt(peak) + " cd</text><text x='" +
       num(lx + 18) + "' y='" + num(fr.y0 + fr.hgt) + "'>" + fmt(peak / 1000) + " cd</text>\n</svg>\n";
  return s;
}

}  // namespace lampyris::regulation::detail
