#include "lampyris/regulation/measured.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {

IntensityGrid gridFromTable(const PhotometricTable& table, const Regulation& reg) {
  const RequiredGrid req = requiredGrid(reg);
  IntensityGrid g;
  g.h = req.h;
  g.v = req.v;
  g.convention = reg.convention;
  g.resize();
  const bool ownAngles = (table.type == PhotometricType::A && reg.convention == AngleConvention::VerticalPolar) ||
                         (table.type == PhotometricType::B && reg.convention == AngleConvention::HorizontalPolar);
  const auto frame = GoniometricFrame::make({0, 0, 1}, {0, 1, 0}, {1, 0, 0}, reg.convention).value();
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const HV hv{g.h.at(ih), g.v.at(iv)};
      g.Y[g.index(ih, iv)] = ownAngles ? table.intensityAt(hv.hDeg, hv.vDeg) : table.intensity(frame.toDirection(hv));
    }
  return g;
}

Result<std::vector<PointComparison>> comparePoints(const Regulation& reg, const IntensityGrid& measured,
                                                   const IntensityGrid& simulated) {
  std::vector<PointComparison> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& p : reg.points) {
    int mh, mv, sh, sv;
    if (!binCentredOn(measured, p.at, mh, mv))
      return Error{"", 0, 0,
                   "found no bin centred on test point " + p.name + " in the measured grid (H " +
                       measured.h.toString() + ", V " + measured.v.toString() + ")"};
    if (!binCentredOn(simulated, p.at, sh, sv))
      return Error{"", 0, 0,
                   "found no bin centred on test point " + p.name + " in the simulated grid (H " +
                       simulated.h.toString() + ", V " + simulated.v.toString() + ")"};
    PointComparison c;
    c.name = p.name;
    c.at = p.at;
    c.measuredCd = measured.intensity(mh, mv);
    c.simulatedCd = simulated.intensity(sh, sv);
    c.simulatedRelNoise = simulated.relNoise[simulated.index(sh, sv)];
    c.ratio = c.measuredCd != 0 ? c.simulatedCd / c.measuredCd : nan;
    const double sigma = c.simulatedRelNoise * c.simulatedCd;
    c.zScore = sigma > 0 ? (c.simulatedCd - c.measuredCd) / sigma : nan;
    out.push_back(c);
  }
  return out;
}

std::string comparisonCsv(const std::vector<PointComparison>& rows) {
  std::string s = "name,h_deg,v_deg,measured_cd,simulated_cd,simulated_rel_noise,ratio,z_score\n";
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%s,%.6g,%.6g,%.9g,%.9g,%.6g,%.9g,%.6g\n", r.name.c_str(), r.at.hDeg, r.at.vDeg,
                  r.measuredCd, r.simulatedCd, r.simulatedRelNoise, r.ratio, r.zScore);
    s += buf;
  }
  return s;
}

}  // namespace lampyris::regulation
