#pragma once
// Two independent far-field estimates of the same lamp agree bin by bin: the difference over its
// combined noise within the family-wise threshold (stats.h) over every bin lit in both, with
// the dof of P passes. Returns how many bins were compared (callers assert a minimum).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lampyris/photometry/intensity_grid.h"
#include "stats.h"

namespace lampyris::testing {

inline int expectGridsAgreeWithinNoise(const IntensityGrid& a, const IntensityGrid& b, long passes,
                                       const std::string& nameA, const std::string& nameB) {
  int compared = 0;
  for (size_t i = 0; i < a.Y.size(); ++i) compared += a.Y[i] > 0 && b.Y[i] > 0;
  const double t = familyThreshold(compared, double(passes - 1));
  for (size_t i = 0; i < a.Y.size(); ++i) {
    if (!(a.Y[i] > 0 && b.Y[i] > 0)) continue;
    EXPECT_LE(std::abs(a.Y[i] - b.Y[i]), t * std::hypot(a.relNoise[i] * a.Y[i], b.relNoise[i] * b.Y[i]))
        << "bin " << i << ": " << a.Y[i] << " cd " << nameA << ", " << b.Y[i] << " cd " << nameB;
  }
  return compared;
}

}  // namespace lampyris::testing
