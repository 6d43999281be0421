// Forward-only images (photons binned into the pixel under their last surface point when they
// leave within forward_cone_deg of the view: photon_gather.cpp's binPhotonsIntoImage) by their
// values, against an analytic answer: a white Lambertian plane (ρ = 0.5) under a point
// Lambertian LED of Φ lumens at height h, off the image's centre so that a mirrored or shifted
// image fails too. The plane's illuminance is E = (Φ/π) cos⁴θ / h², its luminance ρE/π; a
// pixel's mean is ρ/π · Φ · (the LED's share of flux on the pixel's square) / A_pixel, the share
// in closed form (lambertian_over_plane.h). The binning counts the flux leaving into the cone
// over A_pixel · π sin²θc, the flux a Lambertian surface of luminance L sends into it, so the
// image's expected value is L (the 10° cone used here bins 25 times the photons of the default
// 2°; over Ω_cone instead it would read L · (1 + cos θc)/2, 0.76 % low). Checked within the image's own noise (the
// spread of its passes, Student t with P − 1 dof): every pixel expecting ≥ 20 photons a pass, and the image's sum (σ
// the root-sum-square of the pixels': a photon lands in one pixel only, so their covariances are negative and the sum's
// true σ is at most that), at family-wise false alarm 1e-3. Fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "image_harness.h"
#include "lambertian_over_plane.h"
#include "lampyris/core/statistics.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFlux = 1000, kRho = 0.5, kLedX = 6, kLedY = -4, kLedZ = 20;
constexpr int kPixels = 8;
constexpr double kPixelMm = 5, kConeDeg = 10;

std::string plateUnderLed() {
  return R"(version: 1
geometry:
  - {name: plate, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [400, 400]}, material: white}
materials:
  white: {type: lambert, reflectance: 0.5}
sources:
  - {name: led, position: [6, -4, 20], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [0, 0], flux_lm: 1000,
     distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 0], pixels: [8, 8], pixel_mm: 5}
)";
}

// The LED's share of its flux on pixel (px, py)'s square (pixels row by row from the top left,
// +x to the right, +y up, as the mirror-lit diffuser's image), relative to the LED's foot.
double pixelShare(int px, int py) {
  const double x0 = -kPixels * kPixelMm / 2 + px * kPixelMm - kLedX;
  const double y1 = kPixels * kPixelMm / 2 - py * kPixelMm - kLedY;
  return testing::rectangleShare(x0, x0 + kPixelMm, y1 - kPixelMm, y1, kLedZ);
}

// The pixel's exact mean luminance as the cone binning sees it, cd/m².
double expectedLuminance(int px, int py) {
  const double areaM2 = kPixelMm * kPixelMm * 1e-6;
  return kRho / kPi * kFlux * pixelShare(px, py) / areaM2;
}

}  // namespace

TEST(ImageForward, LambertianPlaneUnderAnLedHasItsAnalyticLuminance) {
  auto s = testing::loadInline(testing::testDir("image_forward_plate"), plateUnderLed());
  ASSERT_TRUE(s.embree);
  const long passes = 16, photons = 500'000;
  ImageOptions o = testing::fixedPasses(ImageMethod::ForwardOnly, passes, photons, 1, 21);
  o.forwardConeDeg = kConeDeg;
  const auto r = testing::render(s, s.scene.images[0], o);
  ASSERT_EQ(r.plan.method, ImageMethod::ForwardOnly);
  ASSERT_EQ(r.Y.size(), size_t(kPixels * kPixels));
  // Photons a pass expected in the pixel: Φ's share there, reflected, into the cone (sin²θc of
  // a Lambertian reflection).
  const double binned = double(photons) * kRho * std::pow(std::sin(kConeDeg * kPi / 180), 2);
  int tested = 0;
  for (int i = 0; i < kPixels * kPixels; ++i) tested += binned * pixelShare(i % kPixels, i / kPixels) >= 20;
  ASSERT_GE(tested, 16);
  const double t = familyThreshold(tested + 1, double(passes - 1));
  double sum = 0, exactSum = 0, var = 0, worst = 0;
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px) {
      const size_t i = size_t(py * kPixels + px);
      const double exact = expectedLuminance(px, py), sigma = r.relNoise[i] * r.Y[i];
      sum += r.Y[i];
      exactSum += exact;
      var += sigma * sigma;
      if (binned * pixelShare(px, py) < 20) continue;
      ASSERT_GT(sigma, 0) << "pixel " << px << "," << py << ": no spread over " << passes << " passes";
      worst = std::max(worst, std::abs(r.Y[i] - exact) / sigma);
      EXPECT_LE(std::abs(r.Y[i] - exact), t * sigma)
          << "pixel " << px << "," << py << ": " << r.Y[i] << " ± " << sigma << " cd/m², exact " << exact;
    }
  const double zSum = (sum - exactSum) / std::sqrt(var);
  std::printf(
      "%d pixels tested, worst |z| %.2f; the image's sum %.1f ± %.1f cd/m² (%.2f %%), exact %.1f, z = %.2f "
      "(threshold %.2f)\n",
      tested, worst, sum, std::sqrt(var), 100 * std::sqrt(var) / sum, exactSum, zSum, t);
  EXPECT_LE(std::abs(zSum), t);
  EXPECT_LT(std::sqrt(var), 0.02 * exactSum) << "too noisy to tell a few per cent";
}

}  // namespace lampyris
