#pragma once
// Exact far fields for comparisons: the mean of an intensity function over a grid bin, as the
// binned tally measures it (flux into the bin over its solid angle).
#include <cmath>
#include <numbers>

#include "lampyris/photometry/goniometer.h"
#include "lampyris/photometry/intensity_grid.h"

namespace lampyris::testing {

// Mean over bin (ih, iv) of f(direction in the frame's world), by an n × n midpoint rule in
// (H, V) weighted by the solid angle (cos V in vertical_polar, cos H in horizontal_polar).
template <typename F>
double binAverage(const IntensityGrid& g, const GoniometricFrame& frame, int ih, int iv, F f, int n = 24) {
  constexpr double kDeg = std::numbers::pi / 180;
  const double h0 = g.h.at(ih) - g.h.step / 2, v0 = g.v.at(iv) - g.v.step / 2;
  double sum = 0, weight = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const HV hv{h0 + (a + 0.5) * g.h.step / n, v0 + (b + 0.5) * g.v.step / n};
      const double w = std::cos((frame.convention() == AngleConvention::VerticalPolar ? hv.vDeg : hv.hDeg) * kDeg);
      sum += f(frame.toDirection(hv)) * w;
      weight += w;
    }
  return sum / weight;
}

}  // namespace lampyris::testing
