#pragma once
// A diffuser lit only through a mirror, with its exact luminance (tests and benchmarks).
// A point LED 30 mm above a white Lambertian plane (z = 0, ρd = 0.5) faces up into a 4 × 4 mm
// mirror (ρm = 0.9) at z = 50 facing down. The mirror's image of the LED, a virtual source at
// h = 70 mm facing down, lights the square |x|, |y| < 7 mm of the plane with
// E = ρm·(Φ/π)·h²/d⁴ (d the distance to the virtual source) and nothing else lights it; the
// plane's luminance is ρd·E/π. Seen from straight above, the mirror's back hides |x|, |y| < 2 mm
// and shows only the dark sky there.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace lampyris::analytic {

struct MirrorLitDiffuser {
  static constexpr double kFlux = 1000, kRhoMirror = 0.9, kRhoDiffuser = 0.5;
  static constexpr double kLedZ = 30, kMirrorZ = 50, kMirrorHalf = 2;
  static constexpr double kVirtualZ = 2 * kMirrorZ - kLedZ;                          // 70 mm
  static constexpr double kEdge = kMirrorHalf * kVirtualZ / (kVirtualZ - kMirrorZ);  // 7 mm

  // The scene with one orthographic image from +z: `pixels` square pixels of `pixelMm` about
  // (cx, cy), named `name`.
  static std::string scene(const std::string& name, double cx, double cy, int width, int height, double pixelMm) {
    return R"(version: 1
geometry:
  - {name: diffuser, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [40, 40]}, material: white}
  - {name: mirror, shape: {type: rectangle, center: [0, 0, 50], normal: [0, 0, -1], up: [0, 1, 0], size: [4, 4]}, material: chrome}
materials:
  white: {type: lambert, reflectance: 0.5}
  chrome: {type: mirror, reflectance: 0.9}
sources:
  - {name: led, position: [0, 0, 30], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0, 0], flux_lm: 1000,
     distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: )" +
           name + ", view: {h_deg: 0, v_deg: 0}, center: [" + std::to_string(cx) + ", " + std::to_string(cy) +
           ", 0], pixels: [" + std::to_string(width) + ", " + std::to_string(height) +
           "], pixel_mm: " + std::to_string(pixelMm) + "}\n";
  }

  // The luminance seen at plane point (x, y), cd/m².
  static double luminance(double x, double y) {
    const auto inside = [](double v, double half) { return std::abs(v) < half; };
    if (!inside(x, kEdge) || !inside(y, kEdge)) return 0;
    if (inside(x, kMirrorHalf) && inside(y, kMirrorHalf)) return 0;  // behind the mirror's back
    const double pi = std::numbers::pi, d2 = x * x + y * y + kVirtualZ * kVirtualZ;
    return kRhoDiffuser / pi * kRhoMirror * kFlux / pi * kVirtualZ * kVirtualZ / (d2 * d2) * 1e6;
  }

  // The mean over the pixel [x0, x0 + w] × [y0, y0 + w] (midpoint rule on n × n points; exact at
  // the edges when they fall on pixel boundaries).
  static double pixelLuminance(double x0, double y0, double w, int n = 16) {
    double sum = 0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) sum += luminance(x0 + (a + 0.5) / n * w, y0 + (b + 0.5) / n * w);
    return sum / (n * n);
  }
};

}  // namespace lampyris::analytic
