#include "optimize_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"

namespace lampyris::app {

namespace {

constexpr double kW = 720, kH = 360, kLeft = 70, kRight = 20, kTop = 20, kBottom = 40;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// The y range of the finite objectives with their bars.
std::pair<double, double> yRange(const OptimizeOutcome& o) {
  double lo = INFINITY, hi = -INFINITY;
  for (const OptimizeEvaluation& e : o.evaluations)
    if (std::isfinite(e.score.objective)) {
      lo = std::min(lo, e.score.objective - e.score.sigma);
      hi = std::max(hi, e.score.objective + e.score.sigma);
    }
  if (!(hi > lo)) hi = lo + 1;
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

std::string plotSvg(const OptimizeOutcome& o, const OptimizeSpec& spec) {
  const auto range = yRange(o);  // not a structured binding: clang 14 cannot capture one
  const double lo = range.first, hi = range.second;
  const double n = std::max<double>(1, double(o.evaluations.size()));
  auto X = [&](double i) { return kLeft + (i + 0.5) / n * (kW - kLeft - kRight); };
  auto Y = [&](double v) { return kTop + (hi - v) / (hi - lo) * (kH - kTop - kBottom); };
  std::string s = "<svg xmlns='http://www.w3.org/2000/svg' id='objective' width='" + num(kW) + "' height='" + num(kH) +
                  "' font-family='sans-serif' font-size='11'>\n";
  s += "<rect x='" + num(kLeft) + "' y='" + num(kTop) + "' width='" + num(kW - kLeft - kRight) + "' height='" +
       num(kH - kTop - kBottom) + "' fill='none' stroke='#888'/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double v = lo + (hi - lo) * t / 4;
    s += "<text x='" + num(kLeft - 6) + "' y='" + num(Y(v) + 4) + "' text-anchor='end'>" + num(v) + "</text>\n";
  }
  s += "<text x='" + num(kW / 2) + "' y='" + num(kH - 8) + "' text-anchor='middle'>evaluation</text>\n";
  s += "<text x='14' y='" + num(kH / 2) + "' transform='rotate(-90 14 " + num(kH / 2) +
       ")' text-anchor='middle'>objective (" + htmlEscape(toString(spec.goal)) + ")</text>\n";
  for (size_t i = 0; i < o.evaluations.size(); ++i) {
    const DesignScore& d = o.evaluations[i].score;
    if (!std::isfinite(d.objective)) continue;
    const bool best = long(i) == o.best;
    const std::string colour = best ? "#c00" : d.verdict == regulation::Verdict::Pass ? "#06c" : "#999";
    s += "<line x1='" + num(X(double(i))) + "' x2='" + num(X(double(i))) + "' y1='" + num(Y(d.objective - d.sigma)) +
         "' y2='" + num(Y(d.objective + d.sigma)) + "' stroke='" + colour + "'/>\n";
    s += "<circle class='evaluation' cx='" + num(X(double(i))) + "' cy='" + num(Y(d.objective)) + "' r='" +
         (best ? "5" : "3") + "' fill='" + colour + "'/>\n";
  }
  return s + "</svg>\n";
}

}  // namespace

std::string optimizeReportHtml(const OptimizeOutcome& o, const OptimizeSpec& spec, const std::string& scenePath) {
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>Optimisation of " + htmlEscape(scenePath) +
                  "</title></head>\n<body style='font-family:sans-serif'>\n";
  h += "<h1>Optimisation: " + htmlEscape(toString(spec.goal)) + "</h1>\n<p>" + htmlEscape(scenePath) + ", " +
       htmlEscape(spec.method) + ", " + std::to_string(o.evaluations.size()) + " evaluations, stopped by " +
       htmlEscape(o.stoppedBy) + ". Blue: passes; grey: does not; red: the best. Bars: ±1σ.</p>\n";
  h += plotSvg(o, spec);
  if (o.best >= 0 && !o.bestX.empty()) {
    h += "<h2>Best design</h2>\n<table border='1' cellpadding='4' style='border-collapse:collapse'>\n";
    h += "<tr><th>parameter</th><th>value</th><th>range</th></tr>\n";
    for (size_t k = 0; k < o.parameters.size(); ++k)
      h += "<tr><td>" + htmlEscape(o.parameters[k].name) + "</td><td>" + num(o.bestX[k]) + "</td><td>" +
           num(o.parameters[k].low) + " to " + num(o.parameters[k].high) + "</td></tr>\n";
    h += "</table>\n<p>At the run's target noise: objective " + num(o.bestFinal.objective) + " ± " +
         num(o.bestFinal.sigma) + ", verdict " + htmlEscape(regulation::toString(o.bestFinal.verdict)) +
         ", total flux " + num(o.bestFinal.totalFluxLm) +
         " lm. <a href='best/report.html'>Its regulation report</a>, " + "<a href='best.yaml'>its scene</a>.</p>\n";
  }
  return h + "</body></html>\n";
}

}  // namespace lampyris::app
