#pragma once
// The one-line check for any BSDF: checkBsdf(bsdf, spec) runs the chi-square sampling test at
// every incidence angle of the spec, the white furnace and (for reflection models) reciprocity.
//
// Statistics, stated once:
// - chi-square: family-wise significance 1% over the incidences of one BSDF, Šidák-corrected
//   per incidence (1 − 0.99^(1/K)); 200 000 samples over 16 × 32 cells equal in solid angle,
//   so a lobe holding 1% of the sampled mass expects 2 000 samples and a 10% error in its pdf
//   is a 4.5σ departure: enough power, a few tens of milliseconds per incidence.
// - white furnace: 200 000 samples; the albedo is declared above 1 when its estimate exceeds
//   1 by more than 3.09 standard errors (one-sided 99.9%).
// - reciprocity: 20 000 random pairs, relative difference below 1e-9.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lampyris/bsdf/testing.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

struct BsdfCheckSpec {
  std::vector<double> incidencesDeg{0, 30, 60, 85};
  bool reciprocal = true;  // reflection models
  bool backSide = false;   // also test incidence from the back (−z)
  double familyAlpha = 0.01;
  testing::BsdfChiSquareOptions chi2{};
};

inline void checkBsdf(const Bsdf& bsdf, const BsdfCheckSpec& spec = {}) {
  SCOPED_TRACE(bsdf.toString());
  const int sides = spec.backSide ? 2 : 1;
  const int tests = int(spec.incidencesDeg.size()) * sides;
  const double threshold = sidakThreshold(spec.familyAlpha, tests);
  for (int side = 0; side < sides; ++side)
    for (double theta : spec.incidencesDeg) {
      const Vec3d wo = testing::incidentDirection(theta, side == 1);
      const auto chi = testing::chiSquareSamplingTest(bsdf, wo, spec.chi2);
      SCOPED_TRACE("incidence " + std::to_string(theta) + (side ? " (back)" : "") + ": " + chi.toString());
      EXPECT_TRUE(chi.inconsistency.empty());
      EXPECT_GT(chi.pValue, threshold);
      EXPECT_LE(chi.integratedPdf, 1 + 1e-3);
      const auto furnace = testing::whiteFurnace(bsdf, wo);
      SCOPED_TRACE("white furnace " + furnace.toString());
      EXPECT_LE(furnace.albedo - 3.09 * furnace.standardError, 1.0);
    }
  if (spec.reciprocal) {
    EXPECT_LT(testing::reciprocityError(bsdf), 1e-9);
  }
}

}  // namespace lampyris
