// The sun (type: sun) against analytic answers: a plate at angle θ to the sunlight receives
// E = Eₙ cos θ; a paraboloid mirror of reflectance ρ facing the sun sends ρ Eₙ × its aperture
// area (the tessellated mirror's area projected along its axis) onto a receiver at its focus; the
// direct light the camera pass draws gives Eₙ cos θ too, and so do bidirectional receivers. With a one-cell spectrum
// every photon has the same luminous weight, so fluxes are binomial counts: each check at 5 of their standard errors
// (false alarm < 6e-7 each), fixed seeds. A camera that sees the sun in a mirror sees its disk's
// luminance L = Eₙ/(π sin²(δ/2)) times the mirror's reflectance, and nothing 1° beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "illuminance_scenes.h"
#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/lights/light.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSunLx = 100000;
constexpr double kTilts[] = {0, 30, 60, 80};  // degrees

testing::LoadedScene load(const std::string& name, const std::string& yaml) {
  const auto dir = testing::testDir(name);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  return testing::loadInline(dir, yaml);
}

// Flux (lm, Y) on receiver r in a pass.
double receiverFlux(const ReceiverSet& rs, const IlluminancePass& pass, size_t r) {
  double f = 0;
  for (size_t c = rs.firstCell(r); c < rs.firstCell(r + 1); ++c) f += pass.cellLumens[c].Y;
  return f;
}

// Expects `observed` (lm) to be the binomial count of photons of weight w = Φ/N·k landing with
// the probability that gives `expected`.
void expectBinomial(double observed, double expected, double photonLumens, long n, const std::string& what) {
  const double p = expected / (photonLumens * double(n));
  const double sigma = photonLumens * std::sqrt(double(n) * p * (1 - p));
  EXPECT_NEAR(observed, expected, 5 * sigma) << what << " (σ " << sigma << " lm)";
}

}  // namespace

// Four 100 × 100 mm receivers at 0°, 30°, 60° and 80° to sunlight travelling along −z, one of
// them lying on a white Lambertian plate (what the plate reflects leaves its front: not counted);
// `method` theirs ("" for the default).
std::string tiltedPlates(const std::string& method) {
  std::string yaml =
      "version: 1\nmaterials:\n  white: {type: lambert, reflectance: 0.8}\n"
      "geometry:\n  - {name: plate, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],"
      " size: [150, 150]}, material: white}\n"
      "sources:\n  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 100000, spectrum: {file: "
      "line.csv}}\n"
      "detectors:\n  illuminance:\n";
  for (int i = 0; i < 4; ++i) {
    const double t = kTilts[i] * kPi / 180;
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "    - {name: r%d, rectangle: {center: [%d, 0, %g], normal: [%.12f, 0, %.12f], up: [0, 1, 0],"
                  " size: [100, 100]}, pixels: [2, 2]%s}\n",
                  i, 250 * i, i == 0 ? 0.0 : 40.0, std::sin(t), std::cos(t),
                  method.empty() ? "" : (", method: " + method).c_str());
    yaml += buf;
  }
  return yaml;
}

TEST(Sun, TiltedPlateReceivesEnCosTheta) {
  auto s = load("sun_tilted", tiltedPlates(""));
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  const long n = 1'000'000;
  const IlluminancePass pass = tracer.tracePass(5, 0, n);
  const double photonLumens = LightSampler(s.scene).totalFluxLm() / double(n);
  for (int i = 0; i < 4; ++i) {
    const double expected = kSunLx * std::cos(kTilts[i] * kPi / 180) * 0.1 * 0.1;  // lx × m²
    expectBinomial(receiverFlux(rs, pass, size_t(i)), expected, photonLumens, n,
                   "receiver at " + std::to_string(int(kTilts[i])) + "°");
  }
}

// The same plates traced bidirectionally: shadow rays to the sun's disk (the plate's reflections
// leave the receiver lying on it through its front, and the other receivers' paths see nothing
// but sky). Every cell Eₙ cos θ within 5 of its standard errors (t with 7 degrees of freedom:
// false alarm 1e-3 per cell, 2 % over the 16; a one-cell spectrum makes every sample's luminous
// weight alike, so the errors are nearly nil) plus 1e-9 of E for rounding, as the direct light
// below.
TEST(Sun, TiltedPlateBidirectionally) {
  auto s = load("sun_tilted_bidirectional", tiltedPlates("bidirectional"));
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  IlluminanceEstimate est(tracer, 5, 20000);
  testing::runPasses(est, 8);
  for (size_t i = 0; i < 4; ++i) {
    const IlluminanceMap m = illuminanceMap(rs, i, est.accumulators()[i]);
    const double expected = kSunLx * std::cos(kTilts[i] * kPi / 180);
    for (size_t c = 0; c < m.Y.size(); ++c)
      EXPECT_NEAR(m.Y[c], expected, 5 * m.relNoise[c] * m.Y[c] + 1e-9 * expected)
          << "receiver at " << kTilts[i] << "°, cell " << c;
  }
}

// A mirror paraboloid (f = 50 mm, aperture radius 40 mm, ρ = 0.9) facing the sun; a 10 × 10 mm
// receiver in its focal plane facing the mirror. The sunlight passing down through the receiver
// arrives on its back: not counted.
TEST(Sun, ParaboloidFocusesRhoEnTimesApertureArea) {
  const std::string yaml =
      "version: 1\nmaterials:\n  al: {type: mirror, reflectance: 0.9}\n"
      "geometry:\n  - {name: dish, shape: {type: paraboloid, vertex: [0, 0, 0], axis: [0, 0, 1], focal_mm: 50,"
      " aperture_radius: 40}, material: al}\n"
      "sources:\n  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 100000, spectrum: {file: "
      "line.csv}}\n"
      "detectors:\n  illuminance:\n"
      "    - {name: focus, rectangle: {center: [0, 0, 50], normal: [0, 0, -1], up: [0, 1, 0], size: [10, 10]},"
      " pixels: [5, 5]}\n";
  auto s = load("sun_paraboloid", yaml);
  ASSERT_TRUE(s.embree);
  ASSERT_EQ(s.scene.parts.size(), 1u);
  double apertureMm2 = 0;  // the tessellated mirror seen along its axis
  const Part& dish = s.scene.parts[0];
  for (const auto& t : dish.triangles) {
    const Vec3d a = dish.positions[t[0]], b = dish.positions[t[1]], c = dish.positions[t[2]];
    apertureMm2 += std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2;
  }
  EXPECT_NEAR(apertureMm2, kPi * 40 * 40, 0.01 * kPi * 40 * 40);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  const long n = 400'000;
  const IlluminancePass pass = tracer.tracePass(9, 0, n);
  const double photonLumens = LightSampler(s.scene).totalFluxLm() / double(n);
  const double expected = 0.9 * kSunLx * apertureMm2 * 1e-6;
  // Each reflected photon carries ρ·Φ/N; it reaches the aperture with probability A/(π R_disk²).
  expectBinomial(receiverFlux(rs, pass, 0), expected, 0.9 * photonLumens, n, "flux at the focus");
  // Focused: the centre cell (2 × 2 mm) holds most of it.
  EXPECT_GT(pass.cellLumens[12].Y, 0.5 * expected);
}

// The direct light the camera pass draws: E[w·cos θx·ȳ] = Eₙ cos θ, θ = 60°.
TEST(Sun, DirectLightGivesEnCosTheta) {
  auto s = load("sun_direct",
                "version: 1\n"
                "sources:\n  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 100000, spectrum: "
                "{file: line.csv}}\n"
                "detectors:\n  illuminance:\n    - {name: r, rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: "
                "[0, 1, 0], size: [10, 10]}, pixels: [1, 1]}\n");
  ASSERT_TRUE(s.embree);
  const LightSampler lights(s.scene);
  const Vec3d normal{std::sin(kPi / 3), 0, std::cos(kPi / 3)};
  Rng rng(3, 0, 0);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const LightSample ls = lights.sampleLi({0, 0, 0}, rng);
    EXPECT_FALSE(std::isfinite(ls.distanceMm));
    EXPECT_GE(dot(-ls.wiWorld, s.scene.sources[0].frame.z),
              std::cos(s.scene.sources[0].sun->angularDiameterDeg / 2 * kPi / 180) - 1e-12)
        << "within the disk";
    const double e = ls.weight * cmf(ls.nm).Y * std::max(0.0, dot(ls.wiWorld, normal));
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean, kSunLx * 0.5, 5 * se + 1e-9 * kSunLx);
}

// Sunlight along (sin 30°, 0, −cos 30°) on a flat mirror (ρ = 0.9) facing +z; orthographic
// views from 30° (the mirror direction), 30.2° (the reflected rays 0.2° from the disk's centre,
// inside its 0.265° radius) and 31° (outside it) in the x–z plane. With a one-node spectrum
// every camera path carries the same luminance: no noise to allow for, only the rounding of the
// paths' single-precision throughputs (1e-5).
TEST(Sun, SeenInAMirrorWithItsDisksLuminance) {
  auto s =
      load("sun_in_a_mirror",
           "version: 1\nmaterials:\n  chrome: {type: mirror, reflectance: 0.9}\n"
           "geometry:\n  - {name: mirror, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],"
           " size: [100, 100]}, material: chrome}\n"
           "sources:\n  - {name: sun, type: sun, direction: [0.5, 0, -0.866025403784439], illuminance_lx: 100000,"
           " spectrum: {file: line.csv}}\n"
           "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-1, 1, 1], v_deg: [-1, "
           "1, 1]}\n"
           "  images:\n"
           "    - {name: on, view: {h_deg: 30, v_deg: 0}, center: [0, 0, 0], pixels: [8, 8], pixel_mm: 5}\n"
           "    - {name: inside, view: {h_deg: 30.2, v_deg: 0}, center: [0, 0, 0], pixels: [8, 8], pixel_mm: 5}\n"
           "    - {name: beside, view: {h_deg: 31, v_deg: 0}, center: [0, 0, 0], pixels: [8, 8], pixel_mm: 5}\n");
  ASSERT_TRUE(s.embree);
  const double sinHalf = std::sin(0.53 / 2 * kPi / 180);
  const double expected = 0.9 * kSunLx / (kPi * sinHalf * sinHalf);
  for (size_t i = 0; i < 3; ++i) {
    ImageOptions o = imageOptionsFromScene(s.scene);
    o.samplesPerPixel = 4;
    o.limits.minPasses = o.limits.maxPasses = 2;
    o.limits.targetNoise = 0;
    auto img = renderImage(s.scene, *s.embree, s.scene.images[i], &*s.scene.intensity, o);
    ASSERT_TRUE(img) << img.error().toString();
    for (double y : img->Y) EXPECT_NEAR(y, i < 2 ? expected : 0, 1e-5 * expected) << s.scene.images[i].name;
  }
}

}  // namespace lampyris
