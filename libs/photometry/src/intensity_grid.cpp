#include "lampyris/photometry/intensity_grid.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "lampyris/core/statistics.h"
#include "lampyris/core/text.h"

namespace lampyris {

int GridAxis::count() const {
  if (!(step > 0)) return 0;
  return int(std::floor((stop - start) / step + 1e-9)) + 1;
}

int GridAxis::binOf(double a) const {
  const double t = (a - start) / step + 0.5;
  if (!(t >= 0)) return -1;
  const int i = int(t);
  return i < count() ? i : -1;
}

std::string GridAxis::toString() const {
  return "[" + toShortString(start) + ", " + toShortString(stop) + ", " + toShortString(step) + "] deg";
}

void IntensityGrid::scaleFlux(double factor) {
  for (auto* channel : {&X, &Y, &Z})
    for (double& value : *channel) value *= factor;
}

void IntensityGrid::resize() {
  const size_t n = size_t(h.count()) * size_t(v.count());
  X.assign(n, 0);
  Y.assign(n, 0);
  Z.assign(n, 0);
  relNoise.assign(n, 0);
}

double IntensityGrid::binSolidAngle(int ih, int iv) const {
  const double hc = h.at(ih), vc = v.at(iv);
  return cellSolidAngle(convention, hc - h.step / 2, hc + h.step / 2, vc - v.step / 2, vc + v.step / 2);
}

std::string toString(NoiseMethod m) {
  switch (m) {
    case NoiseMethod::Batches:
      return "batches";
    case NoiseMethod::PassSpread:
      return "pass_spread";
    case NoiseMethod::None:
      break;
  }
  return "none";
}

Interval IntensityGrid::interval(size_t i, double confidence) const {
  const double rel = i < relNoise.size() ? relNoise[i] : 0;
  return tallyInterval(Y[i], rel * std::abs(Y[i]), noiseDof, confidence);
}

namespace {
constexpr const char* kCsvHeader = "h_deg,v_deg,intensity_cd,x,y,rel_noise,ci95_low_cd,ci95_high_cd";
constexpr const char* kOldCsvHeader = "h_deg,v_deg,intensity_cd,x,y,rel_noise";
}  // namespace

std::string intensityCsv(const IntensityGrid& g) {
  std::string out = std::string(kCsvHeader) + "\n";
  char buf[224];
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      const double s = g.X[i] + g.Y[i] + g.Z[i];
      const double x = s > 0 ? g.X[i] / s : 0, y = s > 0 ? g.Y[i] / s : 0;
      const Interval in = g.interval(i);
      std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.9g,%.6f,%.6f,%.6g,%.9g,%.9g\n", g.h.at(ih), g.v.at(iv), g.Y[i], x, y,
                    g.relNoise[i], in.low, in.high);
      out += buf;
    }
  return out;
}

Result<IntensityGrid> readIntensityCsv(const std::string& path, AngleConvention convention) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  auto lines = splitLines(text);
  const bool withIntervals = !lines.empty() && trim(lines[0]) == kCsvHeader;
  if (lines.empty() || (!withIntervals && trim(lines[0]) != kOldCsvHeader))
    return makeError(path, 1, std::string("found a header other than ") + kCsvHeader + " (or " + kOldCsvHeader + ")");
  const size_t columns = withIntervals ? 8 : 6;
  struct Row {
    double h, v, cd, x, y, noise, high;
  };
  std::vector<Row> rows;
  for (size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    auto f = splitAny(lines[i], ",", false);
    std::vector<double> d;
    for (auto s : f)
      if (auto x = parseDouble(s)) d.push_back(*x);
    if (f.size() != columns || d.size() != columns)
      return makeError(
          path, int(i + 1),
          "found '" + std::string(lines[i]) + "', expected " + (withIntervals ? "eight" : "six") + " numbers");
    rows.push_back({d[0], d[1], d[2], d[3], d[4], d[5], withIntervals ? d[7] : 0.0});
  }
  if (rows.empty()) return makeError(path, 2, "found no rows, expected a grid");
  std::map<double, int> hs, vs;
  for (const auto& r : rows) {
    hs[r.h];
    vs[r.v];
  }
  auto axisOf = [](const std::map<double, int>& m) {
    GridAxis a{m.begin()->first, m.rbegin()->first, 1};
    if (m.size() > 1) a.step = (a.stop - a.start) / double(m.size() - 1);
    return a;
  };
  IntensityGrid g;
  g.h = axisOf(hs);
  g.v = axisOf(vs);
  g.convention = convention;
  g.resize();
  bool dofKnown = false;
  for (const auto& r : rows) {
    const double sigma = r.noise * r.cd;
    if (!withIntervals || dofKnown || !(sigma > 0) || !std::isfinite(sigma) || !std::isfinite(r.high)) continue;
    g.noiseDof = dofOfIntervalFactor((r.high - r.cd) / sigma);  // the high end is never clamped
    dofKnown = true;
  }
  for (const auto& r : rows) {
    const int ih = g.h.binOf(r.h), iv = g.v.binOf(r.v);
    if (ih < 0 || iv < 0) return makeError(path, 0, "found a row off the regular grid");
    const size_t i = g.index(ih, iv);
    g.Y[i] = r.cd;
    g.relNoise[i] = r.noise;
    if (r.y > 0) {
      g.X[i] = r.x / r.y * r.cd;
      g.Z[i] = (1 - r.x - r.y) / r.y * r.cd;
    }
  }
  return g;
}

}  // namespace lampyris
