// The measured table held against the simulation (compare.h): sampling on the simulation's bins,
// the ratio map, both checks and both fluxes.
#include "lampyris/regulation/compare.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace lampyris::regulation {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

GoniometricFrame lampFrame(AngleConvention c) {
  return GoniometricFrame::make({0, 0, 1}, {0, 1, 0}, {1, 0, 0}, c).value();
}

// About the up axis (y) by `deg`, toward +H.
Vec3d turnH(const Vec3d& d, double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {d.x * c + d.z * s, d.y, -d.x * s + d.z * c};
}

// About the right axis (x) by `deg`, toward +V.
Vec3d turnV(const Vec3d& d, double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {d.x, d.y * c + d.z * s, -d.y * s + d.z * c};
}

double wrap180(double a) { return a - 360 * std::floor((a + 180) / 360); }

std::string deg(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.4g", v);
  return buf;
}

std::string tableConvention(const PhotometricTable& t) {
  switch (t.type) {
    case PhotometricType::A:
      return "type A (vertical_polar: V = asin(u), H = atan2(r, a))";
    case PhotometricType::B:
      return "type B (horizontal_polar: H = asin(r), V = atan2(u, a))";
    case PhotometricType::C:
      break;
  }
  return "type C (C-gamma: gamma = acos(a), C = atan2(u, r); gamma 0 the lamp axis, C0 right, C90 up)";
}

}  // namespace

IntensityGrid sampleTableOn(const PhotometricTable& t, const IntensityGrid& like, const MeasuredAlignment& a) {
  IntensityGrid g;
  g.h = like.h;
  g.v = like.v;
  g.convention = like.convention;
  g.resize();
  const bool tilted = a.rotateVDeg != 0;
  const bool shiftH = !tilted && t.type == PhotometricType::A && g.convention == AngleConvention::VerticalPolar;
  const bool ownAngles =
      !tilted && a.rotateHDeg == 0 && t.type == PhotometricType::B && g.convention == AngleConvention::HorizontalPolar;
  const GoniometricFrame frame = lampFrame(g.convention);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const HV hv{g.h.at(ih), g.v.at(iv)};
      double cd;
      if (shiftH)
        cd = t.intensityAt(wrap180(hv.hDeg - a.rotateHDeg), hv.vDeg);
      else if (ownAngles)
        cd = t.intensityAt(hv.hDeg, hv.vDeg);
      else  // the simulated direction turned back into the measured lamp's frame
        cd = t.intensity(turnH(turnV(frame.toDirection(hv), -a.rotateVDeg), -a.rotateHDeg));
      g.Y[g.index(ih, iv)] = cd;
    }
  return g;
}

std::string alignmentText(const PhotometricTable& t, AngleConvention simulated, const MeasuredAlignment& a) {
  const HV axis = lampFrame(simulated).toHV(turnV(turnH({0, 0, 1}, a.rotateHDeg), a.rotateVDeg));
  std::string s = "measured: " + t.format + " " + tableConvention(t) + "; simulated: " + toString(simulated) +
                  " in the frame of detectors.intensity (r, u, a along its right, up, axis). The measured file's "
                  "frame (photometric axis, up, H > 0 side) is taken as the simulation's (axis, up, right)";
  if (a.rotateHDeg != 0 || a.rotateVDeg != 0)
    s += ", turned by " + deg(a.rotateHDeg) + " deg about up (toward +H), then " + deg(a.rotateVDeg) +
         " deg about right (toward +V)";
  s += ": the measured axis (H 0, V 0) is at simulated H " + deg(axis.hDeg) + ", V " + deg(axis.vDeg) + ".";
  if (a.rotateVDeg == 0 && t.type == PhotometricType::A && simulated == AngleConvention::VerticalPolar)
    s += " Measured (H, V) is simulated (H " + deg(a.rotateHDeg) + ", V), read at the file's own angles.";
  s += " The measurement is read at the centres of the simulation's bins (bilinear in the file's angles); the "
       "simulation's values are bin means.";
  return s;
}

double gridFluxLm(const IntensityGrid& g) {
  double lm = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) lm += g.intensity(ih, iv) * g.binSolidAngle(ih, iv);
  return lm;
}

Result<Comparison> compareWithMeasurement(const Regulation& reg, const PhotometricTable& table,
                                          const IntensityGrid& simulated, const MeasuredAlignment& alignment,
                                          const CheckOptions& options) {
  Comparison c;
  c.simulated = simulated;
  c.measured = sampleTableOn(table, simulated, alignment);
  c.alignment = alignment;
  c.alignmentNote = alignmentText(table, simulated.convention, alignment);
  c.ratio.resize(c.measured.Y.size());
  for (size_t i = 0; i < c.ratio.size(); ++i)
    c.ratio[i] = c.measured.Y[i] > 0 ? simulated.Y[i] / c.measured.Y[i] : std::numeric_limits<double>::quiet_NaN();
  auto sim = check(reg, simulated, options);
  if (!sim) return sim.error().withContext("checking the simulation");
  c.simulatedVerdicts = std::move(*sim);
  auto meas = check(reg, c.measured, options);
  if (!meas) return meas.error().withContext("checking the measurement");
  c.measuredVerdicts = std::move(*meas);
  LAMPYRIS_ASSIGN_OR_RETURN(c.points, comparePoints(reg, c.measured, simulated));
  c.measuredFileLm = table.integratedLumens();
  c.measuredInGridLm = gridFluxLm(c.measured);
  c.simulatedInGridLm = gridFluxLm(simulated);
  return c;
}

}  // namespace lampyris::regulation
