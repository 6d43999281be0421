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

#include "die_through_mirror.h"
#include "image_harness.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

namespace {

const analytic::DieThroughMirror kImage{12};
constexpr int kPixels = 12;

}  // namespace

TEST(ImageStratified, DieThroughMirrorIsUnbiasedAndEdgesBeatIndependentSamples) {
  auto s = testing::loadInline(testing::testDir("image_stratified"), kImage.scene());
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const int spp = 16;
  ImageOptions o = testing::fixedPasses(ImageMethod::Auto, passes, 0, spp);
  o.adaptiveSampling = false;  // the same samples in every pixel: stratification alone
  const auto r = testing::render(s, s.scene.images[0], o);
  ASSERT_EQ(r.Y.size(), size_t(kPixels * kPixels));
  EXPECT_EQ(r.plan.method, ImageMethod::BackwardOnly) << "the camera sees only a mirror";
  EXPECT_EQ(r.plan.samplesPerPixel, spp);
  const double L = analytic::DieThroughMirror::mirroredLuminance(), t = familyThreshold(kPixels * kPixels, passes - 1);
  double stratifiedVar = 0, independentVar = 0;
  int edges = 0;
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px) {
      const size_t i = size_t(py * kPixels + px);
      const double p = kImage.coverage(px, py), exact = L * p, sigma = r.relNoise[i] * r.Y[i];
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
  auto s = testing::loadInline(testing::testDir("image_stratified_seeds"), kImage.scene());
  ASSERT_TRUE(s.embree);
  const auto h = testing::spreadOverPredictedNoise(s, s.scene.images[0], 64, 6, [](int k) {
    ImageOptions o = testing::fixedPasses(ImageMethod::Auto, 6, 0, 8, 300 + uint64_t(k));
    o.adaptiveSampling = false;
    return o;
  });
  // Pooled over the edge pixels (16, the only ones with variance; each with 63 degrees of
  // freedom in the spread and 5 × 64 in the prediction), the band an honest estimate stays in at
  // false alarm 1e-3 comes from the F distribution of the two pooled variances (image_harness.h's
  // NoiseHonesty): about −8 % … +8 % here (effective ν ≈ 990), narrow enough to fail a standard
  // error from the passes' variance over P instead of P − 1 (ratio 1.14), which the former fixed
  // factor 1.3 passed; correlated passes (one scramble for all passes) would predict far too little.
  testing::expectHonestNoise(h);
}

}  // namespace lampyris
