// Stratified camera samples (Owen-scrambled Sobol per pass) on an analytic image: a square
// Lambertian die seen through a 45° mirror. Each pixel's exact luminance is ρ·L·(the share of
// the pixel the die's mirror image covers), L = Φ/(π·A) for a Lambertian die. Checked: the
// image is unbiased (per pixel, t-test on the tracer's own noise, family-wise false alarm 1e-3
// over the pixels); on the die's edges the variance of one pass is far below what independent
// uniform samples give (ρL)²·p(1 − p)/n, the gain stratification exists for; and the noise the
// tracer predicts from its passes equals the spread over seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "image_harness.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFlux = 10, kRho = 0.8, kDieMm = 1, kPixelMm = 0.25;
constexpr double kDieX = 0.1, kDieZ = -0.17;  // the die's centre, off the pixel grid
constexpr int kPixels = 12;

// The mirror z = y (normal (0, −1, 1)/√2) turns a ray going −z into one going −y, toward the
// die at y = −10 facing +y: the die's point (x, −10, z) shows at image point (x, z).
std::string mirrorScene() {
  return R"(version: 1
geometry:
  - {name: mirror, shape: {type: rectangle, center: [0, 0, 0], normal: [0, -1, 1], up: [1, 0, 0], size: [10, 10]}, material: chrome}
materials:
  chrome: {type: mirror, reflectance: 0.8}
sources:
  - {name: die, position: [0.1, -10, -0.17], axis: [0, 1, 0], up: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 0], pixels: [12, 12], pixel_mm: 0.25}
)";
}

// The share of pixel (px, py) the die's image covers: pixel (0, 0) is the top-left one (−x, +y).
double coverage(int px, int py) {
  const double x0 = -kPixels * kPixelMm / 2 + px * kPixelMm, y1 = kPixels * kPixelMm / 2 - py * kPixelMm;
  const auto overlap = [](double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  };
  const double h = kDieMm / 2;
  return overlap(x0, x0 + kPixelMm, kDieX - h, kDieX + h) * overlap(y1 - kPixelMm, y1, kDieZ - h, kDieZ + h) /
         (kPixelMm * kPixelMm);
}

double dieLuminance() { return kFlux / (kPi * kDieMm * kDieMm * 1e-6); }  // cd/m²

}  // namespace

TEST(ImageStratified, DieThroughMirrorIsUnbiasedAndEdgesBeatIndependentSamples) {
  auto s = testing::loadInline(testing::testDir("image_stratified"), mirrorScene());
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const int spp = 16;
  const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::Auto, passes, 0, spp));
  ASSERT_EQ(r.Y.size(), size_t(kPixels * kPixels));
  EXPECT_EQ(r.plan.method, ImageMethod::BackwardOnly) << "the camera sees only a mirror";
  EXPECT_EQ(r.plan.samplesPerPixel, spp);
  const double L = kRho * dieLuminance(), t = familyThreshold(kPixels * kPixels, passes - 1);
  double stratifiedVar = 0, independentVar = 0;
  int edges = 0;
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px) {
      const size_t i = size_t(py * kPixels + px);
      const double p = coverage(px, py), exact = L * p, sigma = r.relNoise[i] * r.Y[i];
      EXPECT_LE(std::abs(r.Y[i] - exact), t * sigma + 1e-5 * L)
          << "pixel " << px << "," << py << " got " << r.Y[i] << " cd/m², exact " << exact << " cd/m²";
      if (p > 0.02 && p < 0.98) {
        ++edges;
        stratifiedVar += sigma * sigma * double(passes);  // one pass's variance
        independentVar += L * L * p * (1 - p) / spp;
      }
    }
  ASSERT_GE(edges, 8) << "the die's edges cut pixels";
  const double ratio = stratifiedVar / independentVar;
  std::printf("%d edge pixels: one pass's variance, stratified / independent samples = %.4f\n", edges, ratio);
  // Independent samples give 1 (± 0.2 at 7 degrees of freedom per pixel over the edge pixels);
  // 16 stratified points per pixel put about one point per 1/16 of each axis.
  EXPECT_LT(ratio, 0.25);
}

TEST(ImageStratified, PredictedNoiseEqualsSpreadOverSeeds) {
  auto s = testing::loadInline(testing::testDir("image_stratified_seeds"), mirrorScene());
  ASSERT_TRUE(s.embree);
  const double ratio = testing::spreadOverPredictedNoise(s, s.scene.images[0], 24, [](int k) {
    return testing::fixedPasses(ImageMethod::Auto, 6, 0, 8, 300 + uint64_t(k));
  });
  // Pooled over the edge pixels (16, the only ones with variance; each with 23 degrees of freedom in the spread and
  // 5 × 24 in the prediction) the ratio's own error is a few per cent: 1.3 is far outside it,
  // and correlated passes (one scramble for all passes) would predict far too little.
  std::printf("observed spread / predicted standard error = %.3f\n", ratio);
  EXPECT_GT(ratio, 1 / 1.3);
  EXPECT_LT(ratio, 1.3);
}

}  // namespace lampyris
