#pragma once
// A Lambertian plane (ρ = 0.6) 20 mm under a 10 lm Lambertian LED, black walls far away that
// catch what it reflects, and a 16 × 16 orthographic image of 2 mm pixels looking straight
// down; the exact luminance of each pixel (the image tests and the coverage tests).
#include <numbers>
#include <string>

namespace lampyris::testing::lit_plane {

constexpr double kPi = std::numbers::pi;
constexpr double kFlux = 10, kHeight = 20, kRho = 0.6, kPixelMm = 2;
constexpr int kPixels = 16;

// The plane z = 0 (facing +z), the LED 20 mm above it facing down, black walls far away that
// catch what the plane reflects; the camera looks straight down.
inline std::string planeScene() {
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
inline double exactLuminance(int px, int py) {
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

}  // namespace lampyris::testing::lit_plane
