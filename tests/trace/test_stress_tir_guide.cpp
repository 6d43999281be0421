// Stress: total internal reflection over 10⁴ bounces. A 6 m long, 0.4 mm square bar of
// clear PMMA (no absorption) is fed through its end face at 48.2°, so that inside the ray runs
// at 30° to the axis and meets the side walls at 60° or more, far past the critical angle
// (42.2°): it must stay in the bar for ~12 000 reflections. Every photon's weight must come
// out (flux out = flux in), nothing may leak through the walls or hit the bounce limit, and
// each ray must leave at the angle to the axis it came in with (specular reflection keeps it
// exactly; drift would show rounding piling up over the bounces).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "walk_harness.h"

namespace lampyris {

TEST(StressTir, TenThousandTotalInternalReflectionsConserveFluxAndAngle) {
  const double n = 1.49, halfWidth = 0.2, length = 6000;
  const auto s = testing::loadInline(
      testing::testDir("stress_tir_guide"),
      "version: 1\ngeometry:\n  - {name: bar, shape: {type: box, min: [-0.2, -0.2, 0], max: [0.2, 0.2, 6000]}, "
      "material: pmma}\n"
      "materials:\n  pmma: {type: dielectric, ior: 1.49}\n"
      "sources:\n  - {name: led, position: [0, 0, -1], axis: [0, 0, 1], emitter_mm: [0.1, 0.1], flux_lm: 1, "
      "distribution: lambertian,\n"
      "     spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
      "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n"
      "trace: {max_bounces: 1000000}\n");
  ASSERT_TRUE(s.embree);
  const double inside = 30 * std::numbers::pi / 180;
  const double outside = std::asin(n * std::sin(inside));  // Snell at the end face
  ASSERT_GT(std::numbers::pi / 2 - inside, std::asin(1 / n)) << "the walls must be past the critical angle";
  // Bounces per mm of bar: tan(30°)·(|cos φ| + |sin φ|) / width, for the feed azimuth φ = 30°.
  const double phi = 30 * std::numbers::pi / 180;
  const double expectedBounces = length * std::tan(inside) * (std::cos(phi) + std::sin(phi)) / (2 * halfWidth);
  ASSERT_GT(expectedBounces, 1e4);

  const long photons = 40;
  long guided = 0, nonFinite = 0, angleDrift = 0, tooFew = 0;
  double in = 0, out = 0, lost = 0;
  for (long i = 0; i < photons; ++i) {
    // Spread the entry points over the end face so they meet the walls at different places.
    Rng rng(3, 1, uint64_t(i));
    const Vec3d entry{0.3 * halfWidth * (2 * rng.uniform() - 1), 0.3 * halfWidth * (2 * rng.uniform() - 1), 0};
    const Vec3d dir{std::sin(outside) * std::cos(phi), std::sin(outside) * std::sin(phi), std::cos(outside)};
    const auto r = testing::walkOne(s, uint64_t(i), entry - dir * 0.01, dir, 1'000'000);
    in += 1;
    out += r.escaped;
    lost += r.absorbed + r.leaked + r.limit;
    nonFinite += r.nonFinite;
    if (r.surfaces <= 1) continue;  // reflected off the end face (Fresnel, ~5%)
    ++guided;
    tooFew += double(r.surfaces) < 0.99 * expectedBounces;
    angleDrift += !(std::abs(std::abs(r.escapeDir.z) - std::cos(outside)) < 1e-9);
  }
  EXPECT_EQ(nonFinite, 0);
  EXPECT_EQ(lost, 0.0) << "weight absorbed, leaked or stuck in the guide";
  EXPECT_NEAR(out, in, 1e-12 * in) << "flux out = flux in";
  EXPECT_GE(guided, photons / 2);
  EXPECT_EQ(tooFew, 0) << "a guided ray met fewer than " << expectedBounces << " walls: it left the bar early";
  EXPECT_EQ(angleDrift, 0) << "a ray left at another angle to the axis than it came in with";
}

}  // namespace lampyris
