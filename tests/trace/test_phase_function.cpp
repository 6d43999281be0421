// The Henyey–Greenstein phase function (core/sampling.h, the photon walk's and the camera pass's
// scatterInMedium): its sampler follows henyeyGreensteinPdf() by the chi-square harness
// (core/chi_square.h); the pdf integrates to 1 with mean cosine g; sample then invert gives back
// the random numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lampyris/core/chi_square.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/core/statistics.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;
// Backward, isotropic (the g ≈ 0 branch), mild, strongly forward (the peak inside the first
// cos θ cell), and just off the isotropic branch's cut.
const std::vector<double> kGs{-0.7, 0.0, 0.3, 0.9, 2e-4};

testing::SamplerUnderTest henyeyGreensteinSampler(double g) {
  return {"Henyey-Greenstein g = " + std::to_string(g),
          testing::sphereDomain(),
          [g](Rng& rng) -> std::optional<testing::ChiSquareDraw> {
            const double u1 = rng.uniform(), u2 = rng.uniform();
            return testing::ChiSquareDraw{sampleHenyeyGreenstein(g, u1, u2)};
          },
          [g](const Vec3d& w) { return henyeyGreensteinPdf(w.z, g); },
          {}};
}

// Family-wise significance 1 % over the values of g (Šidák); 64 cells in cos θ resolve the
// forward peak of g = 0.9 (72 % of its mass within cos θ > 0.95; the default 16 cells would
// put 84 % in one).
TEST(HenyeyGreenstein, SamplerFollowsThePhaseFunction) {
  testing::ChiSquareOptions o;
  o.cellsX = 8;
  o.cellsY = 64;
  for (double g : kGs) {
    const auto r = testing::chiSquareTest(henyeyGreensteinSampler(g), o);
    EXPECT_TRUE(r.passes(sidakThreshold(0.01, int(kGs.size())))) << "g " << g << ": " << r.toString();
    EXPECT_NEAR(r.integratedPdf, 1, 1e-5) << "g " << g;
  }
}

// ∫ p dω = 1 and ∫ p cos θ dω = g (the definition of g), by a fine midpoint rule in cos θ.
TEST(HenyeyGreenstein, IsNormalisedWithMeanCosineG) {
  for (double g : kGs) {
    const int n = 200000;
    double norm = 0, meanCos = 0;
    for (int i = 0; i < n; ++i) {
      const double mu = -1 + 2 * (i + 0.5) / n;
      norm += 2 * kPi * henyeyGreensteinPdf(mu, g) * 2.0 / n;
      meanCos += 2 * kPi * henyeyGreensteinPdf(mu, g) * mu * 2.0 / n;
    }
    EXPECT_NEAR(norm, 1, 1e-6) << "g " << g;
    EXPECT_NEAR(meanCos, g, 1e-6) << "g " << g;
  }
}

TEST(HenyeyGreenstein, SampleThenInvertGivesBackTheNumbers) {
  for (double g : kGs) {
    Rng rng(13, 0, 0);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
      const double u1 = rng.uniform(), u2 = rng.uniform();
      const Vec2d back = invertHenyeyGreenstein(g, sampleHenyeyGreenstein(g, u1, u2));
      worst = std::max({worst, std::abs(back.x - u1), std::abs(back.y - u2)});
    }
    EXPECT_LT(worst, 1e-7) << "g " << g;
  }
}

}  // namespace
}  // namespace lampyris
