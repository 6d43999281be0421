// The image's noise estimate is honest. Over 40 seeds, the spread of each pixel between runs
// matches the standard error each run predicts from its own 6 passes, pooled over the pixels,
// within the band an honest estimate stays in at false alarm 1e-3: ratio² follows F(ν, ν·40·5/39)
// with ν the pooled spread's effective degrees of freedom, from the runs themselves
// (image_harness.h's NoiseHonesty; here ν ≈ 2200 of the 144 × 39 that independent pixels of equal
// noise would give, so the band is about ±5 %). A standard error from the passes' variance over P
// instead of P − 1 (× √(5/6) = 0.913: ratio 1.08) falls outside it; the former fixed factor 1.3
// did not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

#include "image_harness.h"
#include "lampyris/core/rng.h"

namespace lampyris {

TEST(ImageNoise, PredictedStandardErrorMatchesSpreadOverSeeds) {
  // A floor and a wall, both white: the wall is lit directly and by the floor (photon pass).
  auto s = testing::loadInline(testing::testDir("image_noise"), R"(version: 1
geometry:
  - {name: floor, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [40, 40]}, material: white}
  - {name: wall, shape: {type: rectangle, center: [20, 0, 20], normal: [-1, 0, 0], up: [0, 0, 1], size: [40, 40]}, material: white}
materials:
  white: {type: lambert, reflectance: 0.7}
sources:
  - {name: led, position: [0, 0, 10], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 550, fwhm_nm: 30}}
detectors:
  intensity: {axis: [-1, 0, 0], up: [0, 0, 1], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: wall, view: {h_deg: 0, v_deg: 0}, center: [20, 0, 12], pixels: [12, 12], pixel_mm: 2}
)");
  ASSERT_TRUE(s.embree);
  const auto h = testing::spreadOverPredictedNoise(s, s.scene.images[0], 40, 6, [](int k) {
    return testing::fixedPasses(ImageMethod::Bidirectional, 6, 20000, 1, 100 + uint64_t(k));
  });
  testing::expectHonestNoise(h);
  EXPECT_LT(h.upper, 1.07) << "the band is too wide to tell a noise estimate over P from one over P − 1";
}

namespace {

// One standard normal number (Box–Muller on the project's generator).
double normal(Rng& rng) {
  const double u1 = 1 - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// Honest estimates of `seeds` synthetic runs that the band at `alpha` excludes, out of
// `trials`: each run 6 Gaussian passes over 30 pixels of σ from 1 to 3, the second half sharing
// 40 % of its variance through one common term (unequal and correlated, as an image's pixels
// are), each run predicting its standard error from its own passes as the image does.
int syntheticFalseAlarms(int seeds, double alpha, int trials, double& dofMin, double& dofMax) {
  const int pixels = 30;
  const long passes = 6;
  Rng rng(2026, 26, uint64_t(seeds));
  int outside = 0;
  dofMin = INFINITY;
  dofMax = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<std::vector<double>> runs(size_t(seeds), std::vector<double>(size_t(pixels), 0.0));
    std::vector<double> predictedVar(size_t(pixels), 0);
    for (auto& run : runs) {
      std::vector<double> sum(size_t(pixels), 0), sum2(size_t(pixels), 0);
      for (long p = 0; p < passes; ++p) {
        const double common = normal(rng);
        for (size_t i = 0; i < size_t(pixels); ++i) {
          const double sigma = 1 + 2.0 * double(i) / (pixels - 1), c = i >= size_t(pixels / 2) ? 0.4 : 0.0;
          const double y = 10 + sigma * (std::sqrt(1 - c) * normal(rng) + std::sqrt(c) * common);
          sum[i] += y;
          sum2[i] += y * y;
        }
      }
      for (size_t i = 0; i < size_t(pixels); ++i) {
        run[i] = sum[i] / double(passes);
        predictedVar[i] += (sum2[i] - double(passes) * run[i] * run[i]) / double(passes - 1) / double(passes) / seeds;
      }
    }
    const testing::NoiseHonesty h = testing::noiseHonesty(runs, predictedVar, passes, alpha);
    outside += h.ratio < h.lower || h.ratio > h.upper;
    dofMin = std::min(dofMin, h.dofObserved);
    dofMax = std::max(dofMax, h.dofObserved);
  }
  return outside;
}

}  // namespace

// The band itself is a claim, tested on synthetic runs of known covariance (40 seeds, as the
// image test): what it excludes of honest estimates, over 2000 trials. Measured here, the
// Satterthwaite band is somewhat optimistic and more so in the tail (its ν is estimated from the
// seeds, and overestimated more often than not): at α = 0.05 it excludes 6.2 %, at α = 0.01
// 1.9 %, at α = 0.002 1.0 %. So the image tests' nominal 1e-3 is a false-alarm rate of
// a few 1e-3. Checked: at most 2α at α = 0.05 and at most 4α at α = 0.01 (each beyond 4
// binomial σ of those), and at least α/2 (not needlessly wide); the effective dof between that
// of one common term (K − 1) and of independent pixels ((K − 1) × 30).
TEST(ImageNoise, HonestyBandExcludesFewHonestEstimates) {
  const int seeds = 40, trials = 2000;
  for (const auto& [alpha, most] : {std::pair{0.05, 2.0}, std::pair{0.01, 4.0}}) {
    double dofMin = 0, dofMax = 0;
    const int outside = syntheticFalseAlarms(seeds, alpha, trials, dofMin, dofMax);
    std::printf("alpha %.2f: %d of %d honest estimates outside the band (nominal %.0f); effective dof %.0f … %.0f\n",
                alpha, outside, trials, alpha * trials, dofMin, dofMax);
    EXPECT_LE(outside, most * alpha * trials) << "alpha " << alpha;
    EXPECT_GE(outside, 0.5 * alpha * trials) << "alpha " << alpha;
    EXPECT_GE(dofMin, seeds - 1.0);
    EXPECT_LE(dofMax, (seeds - 1.0) * 30);
  }
}

}  // namespace lampyris
