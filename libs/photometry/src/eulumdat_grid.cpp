// A far-field grid as an EULUMDAT table (orientation and resampling in eulumdat_grid.h).
#include "lampyris/photometry/eulumdat_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat.h"

namespace lampyris {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The lamp frame of the grid: axis z, up y, right x (as regulation/measured.h samples tables).
GoniometricFrame lampFrame(AngleConvention c) {
  return GoniometricFrame::make({0, 0, 1}, {0, 1, 0}, {1, 0, 0}, c).value();
}

// Fractional index of angle a on the axis, clamped to the points within the outer half bins;
// negative when a lies outside the axis's bins.
double fractionalIndex(const GridAxis& axis, double a) {
  const int n = axis.count();
  const double t = (a - axis.start) / axis.step;
  if (!(t >= -0.5 && t <= n - 0.5)) return -1;
  return std::clamp(t, 0.0, double(n - 1));
}

Vec3d directionOf(double cDeg, double gammaDeg) {
  const double s = std::sin(gammaDeg * kDeg);
  return {s * std::cos(cDeg * kDeg), s * std::sin(cDeg * kDeg), std::cos(gammaDeg * kDeg)};
}

}  // namespace

double gridIntensityAt(const IntensityGrid& g, const HV& at) {
  const double th = fractionalIndex(g.h, at.hDeg), tv = fractionalIndex(g.v, at.vDeg);
  if (th < 0 || tv < 0) return 0;
  const int nh = g.h.count(), nv = g.v.count();
  const int h0 = std::min(int(th), nh - 1), v0 = std::min(int(tv), nv - 1);
  const int h1 = std::min(h0 + 1, nh - 1), v1 = std::min(v0 + 1, nv - 1);
  const double fh = th - h0, fv = tv - v0;
  const double low = (1 - fh) * g.intensity(h0, v0) + fh * g.intensity(h1, v0);
  const double high = (1 - fh) * g.intensity(h0, v1) + fh * g.intensity(h1, v1);
  return (1 - fv) * low + fv * high;
}

EulumdatLattice gridLatticeOf(const IntensityGrid& g) {
  EulumdatLattice l;
  // Half the finer grid step: the table's interpolant between its nodes, which are themselves
  // interpolated between the grid's points, then keeps close to the grid's own interpolant.
  l.gammaStepDeg = std::min(g.h.step, g.v.step) / 2;
  const GoniometricFrame frame = lampFrame(g.convention);
  double farthest = 0;  // angle from the axis of the farthest bin corner
  const double hs = g.h.step / 2, vs = g.v.step / 2;
  for (double h : {g.h.start - hs, g.h.at(g.h.count() - 1) + hs})
    for (double v : {g.v.start - vs, g.v.at(g.v.count() - 1) + vs}) {
      const Vec3d d = frame.toDirection({h, v});
      farthest = std::max(farthest, std::acos(std::clamp(d.z, -1.0, 1.0)) / kDeg);
    }
  // Within ±90 deg the angle from the axis grows with |H| and |V|, so a corner is the farthest
  // point; a grid reaching past 90 deg is given the whole sphere.
  for (const GridAxis* a : {&g.h, &g.v})
    if (std::max(std::abs(a->start), std::abs(a->at(a->count() - 1))) + a->step / 2 > 90) farthest = 180;
  l.gammaMaxDeg = std::min(180.0, std::ceil(farthest / l.gammaStepDeg + 1) * l.gammaStepDeg);
  const double arcAt = std::sin(std::min(l.gammaMaxDeg, 90.0) * kDeg);
  l.cStepDeg = 0.5;
  for (double s :
       {90.0, 45.0, 30.0, 22.5, 20.0, 18.0, 15.0, 12.0, 10.0, 9.0, 7.5, 6.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.5, 1.0, 0.5})
    if (s * arcAt <= l.gammaStepDeg + 1e-12) {
      l.cStepDeg = s;
      break;
    }
  return l;
}

PhotometricTable typeCTableFromGrid(const IntensityGrid& g, const EulumdatLattice& l) {
  PhotometricTable t;
  t.type = PhotometricType::C;
  t.format = "EULUMDAT";
  const int nc = int(std::lround(360 / l.cStepDeg)), ng = int(std::lround(l.gammaMaxDeg / l.gammaStepDeg)) + 1;
  for (int i = 0; i < nc; ++i) t.horizontalDeg.push_back(i * l.cStepDeg);
  for (int j = 0; j < ng; ++j) t.verticalDeg.push_back(std::min(180.0, j * l.gammaStepDeg));
  const GoniometricFrame frame = lampFrame(g.convention);
  t.candela.resize(size_t(nc) * size_t(ng));
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < ng; ++j)
      t.candela[t.index(size_t(i), size_t(j))] =
          gridIntensityAt(g, frame.toHV(directionOf(t.horizontalDeg[size_t(i)], t.verticalDeg[size_t(j)])));
  const double lumens = t.integratedLumens();
  t.statedLumens = lumens > 0 ? lumens : -1;
  t.lightOutputRatio = 1;
  return t;
}

Result<std::string> writeEulumdatOfGrid(const IntensityGrid& g, const std::string& title, const std::string& date) {
  EulumdatWriteOptions o;
  o.company = "Lampyris simulation: gamma 0 = lamp axis, C0 = right (H > 0), C90 = up (V > 0)";
  o.luminaireName = title;
  o.date = date;
  o.lightOutputRatio = 1;
  return writeEulumdat(typeCTableFromGrid(g, gridLatticeOf(g)), o);
}

Status writeEulumdatFileOfGrid(const std::string& path, const IntensityGrid& g, const std::string& title) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string text, writeEulumdatOfGrid(g, title));
  return writeFileAtomically(path, text);
}

}  // namespace lampyris
