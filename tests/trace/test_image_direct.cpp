// Images of a Lambertian plane lit by a small LED. Every comparison uses
// the tracer's own noise (spread between passes, t-distributed with P − 1 degrees of freedom)
// with a family-wise false-alarm probability of 1e-3 over the pixels (Bonferroni).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image_harness.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFlux = 10, kHeight = 20, kRho = 0.6, kPixelMm = 2;
constexpr int kPixels = 16;

// The plane z = 0 (facing +z), the LED 20 mm above it facing down, black walls far away that
// catch what the plane reflects; the camera looks straight down.
std::string planeScene() {
  return R"(version: 1
geometry:
  - {name: plane, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [80, 80]}, material: white}
  - {name: wall, shape: {type: rectangle, center: [0, 0, -5], normal: [0, 0, 1], up: [0, 1, 0], size: [200, 200]}, material: black}
materials:
  white: {type: lambert, reflectance: 0.6}
  black: {type: absorber}
sources:
  - {name: led, position: [0, 0, 20], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [0.2, 0.2], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [3, -2, 0], pixels: [16, 16], pixel_mm: 2}
)";
}

// ρE/π averaged over the pixel (x right, y up from the centre of the plane), E from the
// inverse-square and cosine laws of a Lambertian point source: E = Φ h² / (π d⁴).
double exactLuminance(int px, int py) {
  const int n = 16;
  double sum = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double x = 3 + (px + (a + 0.5) / n - kPixels / 2.0) * kPixelMm;
      const double y = -2 + (kPixels / 2.0 - py - (b + 0.5) / n) * kPixelMm;
      const double d2 = x * x + y * y + kHeight * kHeight;
      const double E = kFlux * kHeight * kHeight / (kPi * d2 * d2) * 1e6;  // lux
      sum += kRho * E / kPi;
    }
  return sum / (n * n);
}

}  // namespace

TEST(ImageDirect, LambertPlaneEqualsRhoEOverPi) {
  auto s = testing::loadInline(testing::testDir("image_plane"), planeScene());
  ASSERT_TRUE(s.embree);
  const long passes = 16;
  const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::Auto, passes, 0, 4));
  ASSERT_EQ(r.Y.size(), size_t(kPixels * kPixels));
  EXPECT_EQ(r.plan.method, ImageMethod::BackwardOnly) << "one flat lit plane: no photon pass in the plan";
  const double t = familyThreshold(kPixels * kPixels, passes - 1);
  double worst = 0;
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px) {
      const size_t i = size_t(py * kPixels + px);
      const double exact = exactLuminance(px, py), got = r.Y[i], sigma = r.relNoise[i] * got;
      ASSERT_GT(sigma, 0);
      worst = std::max(worst, std::abs(got - exact) / sigma);
      EXPECT_LE(std::abs(got - exact), t * sigma)
          << "pixel " << px << "," << py << " got " << got << " exact " << exact;
    }
  EXPECT_LT(r.noise, 0.05);
  std::printf("worst |z| = %.2f (threshold %.2f), noise %.3f%%\n", worst, t, r.noise * 100);
}

// 4. All light is direct: the photon pass must add nothing (photons count only after an
// interaction, and what the plane reflects never comes back).
TEST(ImageDirect, PhotonPassAddsNothingWhenAllLightIsDirect) {
  auto s = testing::loadInline(testing::testDir("image_plane_photons"), planeScene());
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const auto off =
      testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::BackwardOnly, passes, 0, 2, 7));
  const auto on =
      testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::Bidirectional, passes, 200000, 2, 8));
  EXPECT_TRUE(on.plan.photonPass);
  EXPECT_GT(on.photons, 0);
  EXPECT_GT(on.visibilityPoints, 0);
  const double t = familyThreshold(kPixels * kPixels, passes - 1);
  for (size_t i = 0; i < on.Y.size(); ++i) {
    const double sigma = std::hypot(on.relNoise[i] * on.Y[i], off.relNoise[i] * off.Y[i]);
    EXPECT_LE(std::abs(on.Y[i] - off.Y[i]), t * sigma)
        << "pixel " << i << ": photons on " << on.Y[i] << ", off " << off.Y[i];
  }
}

}  // namespace lampyris
