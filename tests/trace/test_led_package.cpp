// An LED's package as geometry (package_mm): light a mirror sends back to the LED meets its
// package instead of passing through it. A point die 5 mm below a large flat mirror (reflectance
// 1): behind the LED the far field holds the light the mirror returns less what the package
// face (w × l, 2d + 1 µm from the die's mirror image) intercepts, each the exact share of a
// Lambertian point source on a centred parallel rectangle; a white package (reflectance 1)
// loses nothing (the whole sphere holds the LED's flux); the bad keys are errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "trace_harness.h"

namespace lampyris {

namespace {

using namespace lampyris::testing;

// The share of a Lambertian point source's flux on a parallel rectangle of half-sides a, b
// centred on its axis at distance d (four corner-anchored view factors).
double lambertianShareOnRectangle(double a, double b, double d) {
  const double x = a / d, y = b / d;
  const double quadrant = (x / std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) +
                           y / std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y))) /
                          (2 * std::numbers::pi);
  return 4 * quadrant;
}

constexpr double kMirrorHalf = 200, kGap = 5, kFlux = 10;

// `package` is the LED's package keys ("" for none); `grid` the intensity detector's angles.
std::string mirrorScene(const std::string& package, const std::string& grid) {
  return "version: 1\nmaterials:\n  m: {type: mirror, reflectance: 1}\n"
         "geometry:\n  - shape: {type: rectangle, center: [0, 0, 5], normal: [0, 0, -1], up: [0, 1, 0], "
         "size: [400, 400]}\n    material: m\n"
         "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0, 0], "
         "flux_lm: 10, distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 2}" +
         package + "}\ndetectors:\n  intensity: {axis: [0, 0, -1], up: [0, 1, 0], " + grid + "}\n";
}

// Σ I ΔΩ over the grid, lm.
double gridFlux(const IntensityGrid& g) {
  double f = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) f += g.intensity(ih, iv) * g.binSolidAngle(ih, iv);
  return f;
}

// The scene does not load, and its error says `expected`.
void expectLoadError(const std::filesystem::path& dir, const std::string& yaml, const std::string& expected) {
  auto scene = loadScene(writeText(dir / "scene.yaml", yaml));
  ASSERT_FALSE(scene) << "loaded: " << yaml;
  EXPECT_NE(scene.error().message.find(expected), std::string::npos) << scene.error().toString();
}

constexpr long kPhotons = 200000, kPasses = 4;
const std::string kBackHemisphere = "h_deg: [0, 0, 180], v_deg: [0, 0, 180]";

}  // namespace

TEST(LedPackage, BlackPackageInterceptsTheMirroredLightItsFaceSubtends) {
  auto r =
      traceScene(testDir("led-package-black"),
                 mirrorScene(", package_mm: [5, 3, 1], package_reflectance: 0", kBackHemisphere), kPhotons, kPasses);
  ASSERT_EQ(r.scene.parts.size(), 2u);
  const double toMirror = lambertianShareOnRectangle(kMirrorHalf, kMirrorHalf, kGap);
  const double toPackage = lambertianShareOnRectangle(2.5, 1.5, 2 * kGap + 1e-3);
  const double expected = kFlux * (toMirror - toPackage);
  // Each photon lands behind or not: binomial noise on N photons; 4.5 σ (two-sided 1 − 7e-6).
  const double n = double(kPhotons * kPasses), p = expected / kFlux;
  const double sigma = kFlux * std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(gridFlux(r.grid), expected, 4.5 * sigma) << "package share " << toPackage;
  // Without a package the same light passes the LED: the package's share is far beyond the noise.
  EXPECT_GT(kFlux * toPackage, 50 * sigma);
}

TEST(LedPackage, WithoutAPackageTheMirroredLightPassesTheLed) {
  auto r = traceScene(testDir("led-package-none"), mirrorScene("", kBackHemisphere), kPhotons, kPasses);
  const double expected = kFlux * lambertianShareOnRectangle(kMirrorHalf, kMirrorHalf, kGap);
  const double n = double(kPhotons * kPasses), p = expected / kFlux;
  EXPECT_NEAR(gridFlux(r.grid), expected, 4.5 * kFlux * std::sqrt(p * (1 - p) / n));
}

TEST(LedPackage, WhitePackageLosesNoLight) {
  auto r = traceScene(
      testDir("led-package-white"),
      mirrorScene(", package_mm: [5, 3, 1], package_reflectance: 1", "h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]"),
      kPhotons, kPasses);
  // Nothing absorbs: every photon leaves to the far field (the grid covers the sphere). The
  // luminous weights are alike (a 2 nm spectrum), so only a photon lost in the walk would show.
  EXPECT_NEAR(gridFlux(r.grid), kFlux, 1e-3 * kFlux);
}

TEST(LedPackage, BadPackageKeysAreErrors) {
  const auto dir = testDir("led-package-bad");
  const std::string grid = "h_deg: [-10, 10, 10], v_deg: [-10, 10, 10]";
  std::string bigDie = mirrorScene(", package_mm: [0.5, 3, 1]", grid);
  bigDie.replace(bigDie.find("emitter_mm: [0, 0]"), 18, "emitter_mm: [1, 1]");
  expectLoadError(dir, bigDie, "smaller than its die");
  expectLoadError(dir, mirrorScene(", package_reflectance: 0.5", grid), "without package_mm");
  expectLoadError(dir, mirrorScene(", package_mm: [5, 3, 0]", grid), "not positive");
  expectLoadError(dir, mirrorScene(", package_mm: [5, 3, 1], package_reflectance: 1.5", grid), "expected [0, 1]");
}

}  // namespace lampyris
