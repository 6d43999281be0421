#include "grid_maker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lampyris/regulation/checker.h"

namespace lampyris::regulation::testing {

std::string dataDir() { return std::string(LAMPYRIS_SOURCE_DIR) + "/data/regulations"; }

void insideChromaticity(const Regulation& reg, double& x, double& y) {
  x = y = 0;
  for (const auto& [cx, cy] : reg.color.corners) {
    x += cx;
    y += cy;
  }
  x /= double(reg.color.corners.size());
  y /= double(reg.color.corners.size());
  if (!reg.color.contains(x, y)) {  // white: the corner mean falls in the notch below W45
    x = 0.40;
    y = 0.40;
  }
}

bool setValue(IntensityGrid& g, const HV& at, double cd, double relNoise) {
  int ih, iv;
  if (!binCentredOn(g, at, ih, iv)) return false;
  const size_t i = g.index(ih, iv);
  const double scale = g.Y[i] > 0 ? cd / g.Y[i] : 0;
  g.X[i] *= scale;
  g.Z[i] *= scale;
  g.Y[i] = cd;
  g.relNoise[i] = relNoise;
  return true;
}

double valueAt(const IntensityGrid& g, const HV& at) {
  int ih, iv;
  return binCentredOn(g, at, ih, iv) ? g.Y[g.index(ih, iv)] : std::numeric_limits<double>::quiet_NaN();
}

IntensityGrid passingGrid(const Regulation& reg, double x, double y) {
  const RequiredGrid req = requiredGrid(reg);
  IntensityGrid g;
  g.convention = reg.convention;
  g.h = {req.h.start - req.h.step, req.h.stop + req.h.step, req.h.step};
  g.v = {req.v.start - req.v.step, req.v.stop + req.v.step, req.v.step};
  g.resize();
  // Background: twice the field minimum (or 1 % of the smallest maximum), below every maximum.
  double smallestMax = std::numeric_limits<double>::infinity();
  for (const auto& b : reg.maxEverywhere) smallestMax = std::min(smallestMax, b.maxCd);
  double background = reg.hasField ? 2 * reg.field.minCd : 0.01;
  if (std::isfinite(smallestMax)) background = std::min(background, 0.01 * smallestMax);
  std::fill(g.Y.begin(), g.Y.end(), background);
  for (size_t i = 0; i < g.Y.size(); ++i) {
    g.X[i] = x / y * g.Y[i];
    g.Z[i] = (1 - x - y) / y * g.Y[i];
  }
  for (const auto& p : reg.points) {
    double v = 1.1 * std::max(p.minCd, background);
    if (p.group >= 0) {
      const auto& grp = reg.groups[size_t(p.group)];
      double nominalSum = 0;
      for (int k : grp.points) nominalSum += reg.points[size_t(k)].nominalMinCd;
      v = std::max(v, 1.1 * p.nominalMinCd * std::max(1.0, grp.minTotalCd / nominalSum));
    }
    if (std::isfinite(p.maxCd)) v = std::min(v, 0.9 * p.maxCd);
    setValue(g, p.at, v);
  }
  return g;
}

}  // namespace lampyris::regulation::testing
