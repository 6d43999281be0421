// Stress: rays at 89.99° incidence on a mirror and on a clear dielectric slab. Nothing
// may become NaN, every photon's weight must come out (no absorption anywhere), a mirror must
// send every ray along the mirror direction, and the dielectric must reflect the Fresnel share
// at first hit — checked against the Fresnel equations written out here (s and p averaged), a
// binomial count within 5σ (two-sided false alarm 6e-7).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "walk_harness.h"

namespace lampyris {

namespace {

constexpr double kGrazingDeg = 89.99;

// Unpolarised Fresnel reflectance from air into index n at incidence cos θi.
double fresnelUnpolarised(double cosI, double n) {
  const double sinT = std::sqrt(1 - cosI * cosI) / n, cosT = std::sqrt(1 - sinT * sinT);
  const double rs = (cosI - n * cosT) / (cosI + n * cosT), rp = (n * cosI - cosT) / (n * cosI + cosT);
  return 0.5 * (rs * rs + rp * rp);
}

struct GrazingRay {
  Vec3d origin, dir, mirrored;
};

// A ray meeting the plane z = 0 at a random point of [−50, 50]² from a random azimuth,
// 89.99° from the normal, starting 0.01 mm above the plane (57 mm before the hit).
GrazingRay grazingRay(uint64_t i) {
  Rng rng(5, 9, i);
  const double th = kGrazingDeg * std::numbers::pi / 180, phi = 2 * std::numbers::pi * rng.uniform();
  const Vec3d hit{100 * rng.uniform() - 50, 100 * rng.uniform() - 50, 0};
  const Vec3d d{std::sin(th) * std::cos(phi), std::sin(th) * std::sin(phi), -std::cos(th)};
  return {hit - d * (0.01 / std::cos(th)), d, Vec3d{d.x, d.y, -d.z}};
}

const std::string kTail =
    "sources:\n  - {name: led, position: [0, 0, 50], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 1, distribution: "
    "lambertian,\n"
    "     spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
    "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n";

}  // namespace

TEST(StressGrazing, MirrorAt8999DegreesReflectsEveryRayWithItsWholeWeight) {
  const auto s = testing::loadInline(testing::testDir("stress_grazing_mirror"),
                                     "version: 1\ngeometry:\n  - {name: m, shape: {type: rectangle, center: [0, 0, 0], "
                                     "normal: [0, 0, 1], up: [0, 1, 0], size: [400, 400]},"
                                     " material: perfect}\nmaterials:\n  perfect: {type: mirror, reflectance: 1.0}\n" +
                                         kTail);
  ASSERT_TRUE(s.embree);
  const long n = 20000;
  long wrong = 0, nonFinite = 0;
  double escaped = 0;
  for (long i = 0; i < n; ++i) {
    const GrazingRay g = grazingRay(uint64_t(i));
    const auto r = testing::walkOne(s, uint64_t(i), g.origin, g.dir, 10);
    nonFinite += r.nonFinite;
    escaped += r.escaped;
    wrong += r.surfaces != 1 || !(dot(r.escapeDir, g.mirrored) > 1 - 1e-12);
  }
  EXPECT_EQ(nonFinite, 0);
  EXPECT_EQ(wrong, 0) << "rays not reflected once along the mirror direction";
  EXPECT_NEAR(escaped, double(n), 1e-9 * double(n));
}

TEST(StressGrazing, DielectricAt8999DegreesReflectsTheFresnelShareAndConservesEnergy) {
  const double ior = 1.49;
  const auto s = testing::loadInline(testing::testDir("stress_grazing_dielectric"),
                                     "version: 1\ngeometry:\n  - {name: slab, shape: {type: box, min: [-200, -200, "
                                     "-4], max: [200, 200, 0]}, material: clear}\n"
                                     "materials:\n  clear: {type: dielectric, ior: 1.49}\n" +
                                         kTail);
  ASSERT_TRUE(s.embree);
  const long n = 100000;
  long reflectedAtOnce = 0, nonFinite = 0, unfinished = 0;
  double escaped = 0, lost = 0;
  for (long i = 0; i < n; ++i) {
    const GrazingRay g = grazingRay(uint64_t(i));
    // Inside, a transmitted ray meets the big faces just under the critical angle (partial
    // reflection, R ≈ 0.999) and the side faces beyond it (TIR): thousands of bounces to leave.
    const auto r = testing::walkOne(s, uint64_t(i), g.origin, g.dir, 1'000'000);
    nonFinite += r.nonFinite;
    escaped += r.escaped;
    lost += r.absorbed + r.leaked;
    unfinished += r.limit > 0;
    reflectedAtOnce += r.surfaces == 1 && dot(r.escapeDir, g.mirrored) > 1 - 1e-12;
  }
  EXPECT_EQ(nonFinite, 0);
  EXPECT_EQ(unfinished, 0);
  EXPECT_EQ(lost, 0.0);
  EXPECT_NEAR(escaped, double(n), 1e-9 * double(n)) << "energy in = energy out";
  const double R = fresnelUnpolarised(std::cos(kGrazingDeg * std::numbers::pi / 180), ior);
  const double expected = R * double(n), sigma = std::sqrt(double(n) * R * (1 - R));
  EXPECT_LE(std::abs(double(reflectedAtOnce) - expected), 5 * sigma)
      << reflectedAtOnce << " reflected at first hit, Fresnel expects " << expected << " (R = " << R << ")";
  EXPECT_GT(double(n - reflectedAtOnce), 20.0) << "the test needs some transmitted rays to mean anything";
}

}  // namespace lampyris
