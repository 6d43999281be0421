// Progressive radius reduction (SPPM's α) on a diffuser lit only through a mirror. A point LED
// faces up into a small square mirror; the mirror's image of the LED lights a square on the
// diffuser below with a sharp edge, E = ρm·(Φ/π)·h²/d⁴ inside it (h the virtual source's height,
// d its distance) and nothing outside; the luminance is ρd·E/π. Only photons carry this light,
// so every pixel's value comes through the integration spheres, whose blur spills light across
// the edge. With the edge on a pixel boundary the spill into the first dark column grows
// linearly with the radius (while the radius is below the pixel), so with α < 1 it must shrink
// by the mean radius factor the run reports, and with it vanish as passes grow.
// Statistics: per-pixel t-tests on the tracer's own noise (family-wise false alarm 1e-3), and
// the spill ratio as a z-score on the two runs' noise (|z| < 4).
#include <gtest/gtest.h>

#include <cmath>

#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "mirror_lit_diffuser.h"

namespace lampyris {

namespace {

using Lit = analytic::MirrorLitDiffuser;
constexpr double kPixelMm = 0.5;
constexpr int kWidth = 12, kHeight = 8;  // the edge x = 7 mm between columns 5 and 6, rows within |y| < 2

double exactLuminance(int px, int py) {
  return Lit::pixelLuminance(Lit::kEdge + (px - kWidth / 2.0) * kPixelMm, (kHeight / 2.0 - py - 1) * kPixelMm, kPixelMm,
                             32);
}

struct ColumnSum {
  double value = 0, variance = 0;
};

ColumnSum column(const ImageResult& r, int px) {
  ColumnSum c;
  for (int py = 0; py < kHeight; ++py) {
    const size_t i = size_t(py * kWidth + px);
    c.value += r.Y[i] / kHeight;
    c.variance += std::pow(r.relNoise[i] * r.Y[i] / kHeight, 2);
  }
  return c;
}

}  // namespace

TEST(ImageRadiusReduction, SpillAcrossAMirrorLitEdgeShrinksWithTheRadius) {
  auto s = testing::loadInline(testing::testDir("image_radius_reduction"),
                               Lit::scene("edge", Lit::kEdge, 0, kWidth, kHeight, kPixelMm));
  ASSERT_TRUE(s.embree);
  const long passes = 24;
  ImageOptions fixed = testing::fixedPasses(ImageMethod::Bidirectional, passes, 400000, 4, 11);
  ImageOptions shrinking = testing::fixedPasses(ImageMethod::Bidirectional, passes, 400000, 4, 12);
  shrinking.radiusAlpha = 0.3;
  const auto a = testing::render(s, s.scene.images[0], fixed);
  const auto b = testing::render(s, s.scene.images[0], shrinking);
  ASSERT_EQ(a.Y.size(), size_t(kWidth * kHeight));
  ASSERT_EQ(b.Y.size(), a.Y.size());
  EXPECT_DOUBLE_EQ(a.radiusScaleMean, 1.0);
  EXPECT_LT(b.radiusScaleMean, 0.7);
  EXPECT_LT(b.radiusScaleLast, b.radiusScaleMean);

  // Away from the edge (columns 0..4 lit, 7..11 dark) both runs hold the analytic luminance.
  const double t = familyThreshold(2 * 10 * kHeight, passes - 1);
  for (const ImageResult* r : {&a, &b})
    for (int py = 0; py < kHeight; ++py)
      for (int px = 0; px < kWidth; ++px) {
        if (px == 5 || px == 6) continue;
        const size_t i = size_t(py * kWidth + px);
        const double exact = exactLuminance(px, py), sigma = r->relNoise[i] * r->Y[i];
        EXPECT_LE(std::abs(r->Y[i] - exact), t * sigma + 1e-3 * exactLuminance(0, py))
            << "pixel " << px << "," << py << " got " << r->Y[i] << " cd/m², exact " << exact << " cd/m²";
      }

  // The first dark column: the spill, exact value 0.
  const ColumnSum spillFixed = column(a, 6), spillShrinking = column(b, 6);
  ASSERT_GT(spillFixed.value, 8 * std::sqrt(spillFixed.variance)) << "full-size spheres spill across the edge";
  const double ratio = spillShrinking.value / spillFixed.value;
  const double ratioSigma = ratio * std::sqrt(spillShrinking.variance / std::pow(spillShrinking.value, 2) +
                                              spillFixed.variance / std::pow(spillFixed.value, 2));
  std::printf("spill: fixed %.4g cd/m², shrinking %.4g cd/m², ratio %.3f ± %.3f, mean radius factor %.3f\n",
              spillFixed.value, spillShrinking.value, ratio, ratioSigma, b.radiusScaleMean);
  EXPECT_LT(std::abs(ratio - b.radiusScaleMean), 4 * ratioSigma);
  // The lit column beside the edge loses what the dark one gains.
  double exactColumn5 = 0;
  for (int py = 0; py < kHeight; ++py) exactColumn5 += exactLuminance(5, py) / kHeight;
  const ColumnSum litFixed = column(a, 5);
  EXPECT_GT(exactColumn5 - litFixed.value, 3 * std::sqrt(litFixed.variance));
}

}  // namespace lampyris
