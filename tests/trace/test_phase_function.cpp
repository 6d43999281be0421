// The Henyey–Greenstein phase function (core/sampling.h, the photon walk's and the camera pass's
// scatterInMedium), against its closed form written here, independently of the library:
// p(cos θ) = (1 − g²) / (4π (1 + g² − 2g cos θ)^{3/2}). henyeyGreensteinPdf() equals it at many
// angles and g; the sampler follows it by the chi-square harness (core/chi_square.h), each draw's
// reported density being henyeyGreensteinPdf(); the pdf integrates to 1 with mean cosine g;
// sample then invert gives back the random numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "lampyris/core/chi_square.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/core/statistics.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;
// Strongly and mildly backward, isotropic (the g ≈ 0 branch), just off the isotropic branch's
// cut, mild, moderate and strongly forward (the peak inside the first cos θ cells).
const std::vector<double> kGs{-0.9, -0.7, -0.3, 0.0, 2e-4, 0.3, 0.6, 0.9};

// The closed form, per steradian (std::pow, not the library's d·√d).
double closedForm(double cosTheta, double g) {
  return (1 - g * g) / (4 * kPi * std::pow(1 + g * g - 2 * g * cosTheta, 1.5));
}

// Draws tested against the closed form; each draw reports the library's pdf, which the harness
// checks against the closed form at the drawn point (1e-6 relative).
testing::SamplerUnderTest henyeyGreensteinSampler(double g) {
  return {"Henyey-Greenstein g = " + std::to_string(g),
          testing::sphereDomain(),
          [g](Rng& rng) -> std::optional<testing::ChiSquareDraw> {
            const double u1 = rng.uniform(), u2 = rng.uniform();
            const Vec3d w = sampleHenyeyGreenstein(g, u1, u2);
            return testing::ChiSquareDraw{w, henyeyGreensteinPdf(w.z, g)};
          },
          [g](const Vec3d& w) { return closedForm(w.z, g); },
          {}};
}

// The library's pdf against the closed form: 12 values of g from strongly backward to strongly
// forward (both sides of the isotropic branch's cut at |g| = 1e-4, which the pdf must not
// have), each at 401 angles including the poles. Both are exact formulas in double: 1e-12.
TEST(HenyeyGreenstein, PdfEqualsTheClosedForm) {
  double worst = 0;
  for (const double g : {-0.99, -0.9, -0.5, -0.1, -1e-3, -5e-5, 0.0, 5e-5, 1e-3, 0.2, 0.8, 0.99}) {
    for (int i = 0; i <= 400; ++i) {
      const double mu = std::cos(kPi * i / 400.0), exact = closedForm(mu, g);
      const double got = henyeyGreensteinPdf(mu, g);
      worst = std::max(worst, std::abs(got - exact) / exact);
      EXPECT_NEAR(got, exact, 1e-12 * exact) << "g " << g << ", cos θ " << mu;
    }
  }
  std::printf("worst relative difference from the closed form: %.3g\n", worst);
  // Two values by hand: isotropic 1/(4π); g = 0.5 straight ahead (1 − 0.25)/(4π · 0.125).
  EXPECT_NEAR(henyeyGreensteinPdf(0.3, 0), 1 / (4 * kPi), 1e-15);
  EXPECT_NEAR(henyeyGreensteinPdf(1, 0.5), 6 / (4 * kPi), 1e-14);
}

// Against the closed form. Family-wise significance 1 % over the values of g (Šidák); 64 cells
// in cos θ resolve the forward peak of g = 0.9 (72 % of its mass within cos θ > 0.95; the
// default 16 cells would put 84 % in one). 2·10⁵ draws a value, fixed seed (the harness's).
TEST(HenyeyGreenstein, SamplerFollowsTheClosedForm) {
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
