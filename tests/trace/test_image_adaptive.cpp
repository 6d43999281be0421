// Adaptive camera sampling (pixel_samples.h): a pilot spreads a pass's camera samples where the
// lit pixels vary most. Checked: the allocation follows the relative spread within its budget,
// floor and cap (against the Lagrange optimum computed here); on an analytic image (a square
// Lambertian die seen through a 45° mirror, exact luminance ρ·L·coverage) the adaptive image is
// unbiased (per-pixel t-test, family-wise false alarm 1e-3), its noise over lit pixels is well
// below the uniform one at the same number of samples, and the noise it predicts from its
// passes equals the spread over seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "die_through_mirror.h"
#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "lampyris/trace/images/pixel_samples.h"

namespace lampyris {

namespace {

const analytic::DieThroughMirror kImage{20};
constexpr int kPixels = 20;

ImageOptions options(bool adaptive, long passes, uint64_t seed = 1) {
  ImageOptions o = testing::fixedPasses(ImageMethod::Auto, passes, 0, 8, seed);
  o.adaptiveSampling = adaptive;
  return o;
}

}  // namespace

// A 9 × 12 pilot of 8 samples per pixel: rows 1 to 7 lit (μ = 100 cd/m²) with relative spreads
// 0.1·(x + 1) by column, every other row dark.
TEST(PixelSamples, AllocationFollowsTheRelativeSpreadWithinBudgetFloorAndCap) {
  PilotPixels p;
  p.width = 9;
  p.height = 12;
  p.samples = 8;
  p.meanY.assign(9 * 12, 0);
  p.spreadY.assign(9 * 12, 0);
  const auto at = [](int x, int y) { return size_t(y * 9 + x); };
  for (int y = 1; y <= 7; ++y)
    for (int x = 0; x < 9; ++x) {
      p.meanY[at(x, y)] = 100;
      p.spreadY[at(x, y)] = 10.0 * (x + 1);
    }
  const long budget = 9 * 12 * 8;
  const SampleAllocation a = allocatePixelSamples(p, budget, 2, 256);
  EXPECT_EQ(a.litPixels, 63);
  EXPECT_LE(a.total, budget);
  EXPECT_GT(a.total, budget - 9 * 12) << "the budget is used (rounding loses at most a sample per pixel)";
  for (uint16_t n : a.perPixel) EXPECT_GE(n, 2);
  // Rows 3 to 5 see only lit rows: their 3 × 3 maximum is the right neighbour's spread,
  // 0.1·(x + 2) (column 8 its own, 0.9); counts in proportion, up to rounding.
  const double k = double(a.perPixel[at(8, 4)]) / 0.9;
  for (int y = 3; y <= 5; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_NEAR(a.perPixel[at(x, y)], k * 0.1 * (x + 2), 1.5) << "pixel " << x << "," << y;
  // Rows 0 and 8 are dark beside lit pixels: slivers the pilot's 8 samples may have missed,
  // relative spread √9 = 3; rows 1, 7 and 9 take theirs as neighbours; rows 10 and 11 keep the floor.
  for (int y : {0, 1, 7, 8, 9})
    for (int x = 0; x < 9; ++x) EXPECT_NEAR(a.perPixel[at(x, y)], std::min(256.0, 3 * k), 2.0) << x << "," << y;
  for (int y : {10, 11})
    for (int x = 0; x < 9; ++x) EXPECT_EQ(a.perPixel[at(x, y)], 2) << "pixel " << x << "," << y;
  // A budget the floor alone exceeds gives the floor everywhere.
  const SampleAllocation tight = allocatePixelSamples(p, 40, 2, 256);
  for (uint16_t n : tight.perPixel) EXPECT_EQ(n, 2);
}

TEST(ImageAdaptive, DieThroughMirrorIsUnbiasedAndLitPixelsBeatUniformSamples) {
  auto s = testing::loadInline(testing::testDir("image_adaptive"), kImage.scene());
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const auto uniform = testing::render(s, s.scene.images[0], options(false, passes));
  const auto adaptive = testing::render(s, s.scene.images[0], options(true, passes));
  ASSERT_EQ(adaptive.Y.size(), size_t(kPixels * kPixels));
  ASSERT_EQ(adaptive.samplesPerPixel.size(), adaptive.Y.size()) << "adaptive: a count per pixel";
  EXPECT_TRUE(uniform.samplesPerPixel.empty());
  long total = 0;
  for (uint16_t n : adaptive.samplesPerPixel) total += n;
  EXPECT_LE(total, long(kPixels * kPixels) * 8) << "no more camera samples than the uniform image";
  const double L = analytic::DieThroughMirror::mirroredLuminance(), t = familyThreshold(kPixels * kPixels, passes - 1);
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px) {
      const size_t i = size_t(py * kPixels + px);
      const double exact = L * kImage.coverage(px, py), sigma = adaptive.relNoise[i] * adaptive.Y[i];
      EXPECT_LE(std::abs(adaptive.Y[i] - exact), t * sigma + 1e-5 * L)
          << "pixel " << px << "," << py << " got " << adaptive.Y[i] << " cd/m², exact " << exact << " cd/m²";
    }
  // 25 of 400 pixels are lit (16 of them edges): the uniform image spends 94 % of its samples on
  // dark or constant pixels; the adaptive one moves most of them to the edges.
  std::printf("noise over lit pixels: uniform %.4f, adaptive %.4f (ratio %.3f)\n", uniform.noise, adaptive.noise,
              adaptive.noise / uniform.noise);
  EXPECT_LT(adaptive.noise, 0.5 * uniform.noise);
}

TEST(ImageAdaptive, PredictedNoiseEqualsSpreadOverSeeds) {
  auto s = testing::loadInline(testing::testDir("image_adaptive_seeds"), kImage.scene());
  ASSERT_TRUE(s.embree);
  const auto h = testing::spreadOverPredictedNoise(s, s.scene.images[0], 64, 6,
                                                   [](int k) { return options(true, 6, 500 + uint64_t(k)); });
  // Pooled over the edge pixels (the only ones with variance: 63 dof each in the spread and
  // 64 × 5 in the prediction), the band an honest estimate stays in at false alarm 1e-3 comes
  // from the F distribution of the two pooled variances (image_harness.h's NoiseHonesty): about
  // ±10 % here (effective ν ≈ 620), narrow enough to fail a standard error from the passes'
  // variance over P instead of P − 1 (ratio 1.12), which the former fixed factor 1.3 passed.
  testing::expectHonestNoise(h);
}

}  // namespace lampyris
