// Irradiance on parts against analytic answers, in watts through a luminous efficacy the test
// computes itself (Planck's law integrated over all wavelengths against the CIE ȳ table):
//  - a paraboloid mirror of reflectance ρ facing the sun focuses ρ Eₙ × (its aperture less the
//    shade's shadow) onto an absorbing receiver at its focus;
//  - absorbing plates at θ to the sunlight absorb Eₙ cos θ A;
//  - a Lambertian LED at height h over an absorbing plate: the peak density is I₀/h² (the
//    centre patch, within its cos⁴ fall-off), at the foot of the LED; the plate absorbs Φ times
//    the view factor of the square.
// Each figure is checked at 5 of its standard errors (from the photon batches of 16 passes,
// hundreds of degrees of freedom: false alarm < 1e-6 each), fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "blackbody_efficacy.h"
#include "lampyris/core/cie.h"
#include "lampyris/trace/receivers/illuminance.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSunLx = 100000;
constexpr long kPasses = 16;

using testing::blackbodyEfficacy;

PartIrradianceResult traceParts(const testing::LoadedScene& s, long photons, uint64_t seed) {
  const ReceiverSet none(s.scene.illuminance);
  const PartPatches patches(s.scene, *s.scene.partIrradiance);
  const IlluminanceTracer tracer(s.scene, *s.embree, none, &patches);
  IlluminanceEstimate estimate(tracer, seed, photons);
  for (long p = 0; p < kPasses; ++p) estimate.add(estimate.trace(p));
  return partIrradiance(patches, *estimate.partAccumulator());
}

const PartIrradiance& part(const PartIrradianceResult& r, const std::string& name) {
  for (const auto& q : r.parts)
    if (q.part == name) return q;
  ADD_FAILURE() << "no part " << name;
  return r.parts.front();
}

}  // namespace

TEST(PartIrradiance, BlackbodyEfficacyMatchesAnIndependentIntegral) {
  const double k = blackbodyEfficacy(5778);
  EXPECT_NEAR(k, 92.08, 0.1) << "the sun's blackbody: 92.08 lm/W (numpy, the same integral)";
  EXPECT_NEAR(1 / blackbodyWattsPerLumen(5778), k, 1e-3 * k);
}

// f = 50 mm, aperture radius 40 mm, ρ = 0.9; the receiver (10 × 10 mm) in the focal plane; a
// 12 × 12 mm shade 2 mm above it keeps the direct sun off it and shadows 144 mm² of the mirror.
TEST(PartIrradiance, ParaboloidFocusesRhoEnApertureOnTheReceiver) {
  const auto dir = testing::testDir("part_irradiance_paraboloid");
  auto s = testing::loadInline(
      dir,
      "version: 1\nmaterials:\n  al: {type: mirror, reflectance: 0.9}\n  black: {type: absorber}\n"
      "geometry:\n"
      "  - {name: dish, shape: {type: paraboloid, vertex: [0, 0, 0], axis: [0, 0, 1], focal_mm: 50,"
      " aperture_radius: 40}, material: al}\n"
      "  - {name: receiver, shape: {type: rectangle, center: [0, 0, 50], normal: [0, 0, -1], up: [0, 1, 0],"
      " size: [10, 10]}, material: black}\n"
      "  - {name: shade, shape: {type: rectangle, center: [0, 0, 52], normal: [0, 0, 1], up: [0, 1, 0],"
      " size: [12, 12]}, material: black}\n"
      "sources:\n  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 100000, spectrum: {blackbody_k: "
      "5778}}\n"
      "detectors:\n  part_irradiance: {parts: [receiver, dish], patch_mm: 1}\n");
  ASSERT_TRUE(s.embree);
  double apertureMm2 = 0;  // the tessellated mirror seen along its axis
  const Part& dish = s.scene.parts[0];
  for (const auto& t : dish.triangles) {
    const Vec3d a = dish.positions[t[0]], b = dish.positions[t[1]], c = dish.positions[t[2]];
    apertureMm2 += std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2;
  }
  const double k = blackbodyEfficacy(5778);
  const auto r = traceParts(s, 100'000, 3);
  const PartIrradiance& rec = part(r, "receiver");
  const double expected = 0.9 * kSunLx * (apertureMm2 - 144) * 1e-6 / k;
  EXPECT_NEAR(rec.absorbedW, expected, 5 * rec.absorbedSigmaW) << "σ " << rec.absorbedSigmaW << " W";
  EXPECT_LT(rec.absorbedSigmaW, 0.02 * expected);
  // The mirror absorbs the rest of what reaches it: (1 − ρ) Eₙ (A − shadow).
  const PartIrradiance& mirror = part(r, "dish");
  EXPECT_NEAR(mirror.absorbedW, expected / 0.9 * 0.1, 5 * mirror.absorbedSigmaW);
  // Focused: the peak lies on the axis, far above the sun's own Eₙ/K.
  EXPECT_LT(std::hypot(rec.peakAtMm.x, rec.peakAtMm.y), 1.5);
  EXPECT_GT(rec.peakWm2, 50 * kSunLx / k);
}

// Absorbing plates 100 × 100 mm at 0°, 45° and 75° to sunlight along −z, apart from each other.
TEST(PartIrradiance, TiltedPlatesAbsorbEnCosThetaA) {
  std::string yaml = "version: 1\nmaterials:\n  black: {type: absorber}\ngeometry:\n";
  const double angles[] = {0, 45, 75};
  for (int i = 0; i < 3; ++i) {
    const double t = angles[i] * kPi / 180;
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "  - {name: plate%d, shape: {type: rectangle, center: [%d, 0, 0], normal: [%.12f, 0, %.12f], up: "
                  "[0, 1, 0], size: [100, 100]}, material: black}\n",
                  i, 200 * i, std::sin(t), std::cos(t));
    yaml += buf;
  }
  yaml +=
      "sources:\n  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 100000}\n"
      "detectors:\n  part_irradiance: {parts: [\"plate*\"], patch_mm: 10}\n";
  auto s = testing::loadInline(testing::testDir("part_irradiance_tilted"), yaml);
  ASSERT_TRUE(s.embree);
  const double k = blackbodyEfficacy(5778);  // the sun's default spectrum
  const auto r = traceParts(s, 100'000, 7);
  ASSERT_EQ(r.parts.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const PartIrradiance& q = r.parts[size_t(i)];
    const double expected = kSunLx * std::cos(angles[i] * kPi / 180) * 0.01 / k;
    EXPECT_NEAR(q.absorbedW, expected, 5 * q.absorbedSigmaW) << q.part;
    EXPECT_NEAR(q.peakAtMm.x, 200 * i, 50) << q.part << ": the peak lies on its plate";
    if (i == 0) {
      EXPECT_EQ(q.patches, 100u) << "a 100 mm plate along the lattice in 10 mm patches";
    }
  }
}

// A Lambertian LED of 100 lm at h = 100 mm over a 400 × 400 mm absorbing plate, 2 mm patches;
// one emission line at 555 nm, so W = lm / (683 ȳ(555)).
TEST(PartIrradiance, LambertianLedPeakIsI0OverHSquared) {
  const auto dir = testing::testDir("part_irradiance_led");
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  auto s = testing::loadInline(
      dir,
      "version: 1\nmaterials:\n  black: {type: absorber}\ngeometry:\n"
      "  - {name: plate, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],"
      " size: [400, 400]}, material: black}\n"
      "sources:\n  - {name: led, position: [0, 0, 100], axis: [0, 0, -1], flux_lm: 100, distribution: lambertian,"
      " spectrum: {file: line.csv}}\n"
      "detectors:\n  part_irradiance: {parts: [plate], patch_mm: 2}\n");
  ASSERT_TRUE(s.embree);
  const double wPerLm = 1 / (kLumensPerWatt * cmf(555.125).Y);
  const auto r = traceParts(s, 400'000, 11);
  const PartIrradiance& q = r.parts.at(0);
  // I₀ = Φ/π; E(θ) = I₀ cos⁴θ / h²: over a patch within 3 mm of the foot, at least 0.998 of it.
  const double peak = 100 / kPi / (0.1 * 0.1) * wPerLm;
  const double sigma = q.peakRelNoise * q.peakWm2;
  EXPECT_GT(q.peakWm2, 0.998 * peak - 5 * sigma) << "σ " << sigma << " W/m²";
  EXPECT_LT(q.peakWm2, peak + 5 * sigma);
  EXPECT_LT(q.peakRelNoise, 0.05);
  // Near the foot E falls by 2(r/h)² only, so the largest mean may be any patch whose E lies
  // within a few of their standard errors of the peak's: within 4σ, r < h·√(4σ_rel/2).
  const double reach = 100 * std::sqrt(4 * q.peakRelNoise / 2);
  EXPECT_LT(std::hypot(q.peakAtMm.x, q.peakAtMm.y), reach) << "the peak near the LED's foot; σ " << q.peakRelNoise;
  // The square's view factor from a point above its centre: four corner rectangles of X = Y = 2.
  const double x = 2, f = 4 * (1 / (2 * kPi)) * 2 * (x / std::sqrt(1 + x * x) * std::atan(x / std::sqrt(1 + x * x)));
  EXPECT_NEAR(q.absorbedW, 100 * f * wPerLm, 5 * q.absorbedSigmaW);
}

}  // namespace lampyris
