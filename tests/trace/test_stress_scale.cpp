// Stress: the same lamp (paraboloid cup, black back, PMMA lens) at 1 µm and at 10 m,
// written in millimetres with tiny and huge coordinates, gives the candela of the 60 mm lamp
// within noise: intensity is lumens per steradian and nothing in the tracer may depend on the
// size of the scene (offsets scale with the coordinates; tessellation is relative; absorption
// scales with the thickness it is stated for). Per bin, the difference of two independent
// estimates over their combined noise, family-wise false alarm 1e-3 (Bonferroni).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lampyris/core/statistics.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

// Every length scaled by k, the keys in _mm too (they are lengths in millimetres).
std::string cupScene(double k) {
  auto L = [&](double mm) {
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", mm * k);
    return std::string(b);
  };
  return "version: 1\nunits: mm\ngeometry:\n"
         "  - {name: Reflector, shape: {type: paraboloid, vertex: [0, 0, " +
         L(-5) + "], axis: [0, 0, 1], focal_mm: " + L(5) + ", aperture_radius: " + L(20) +
         "}, material: al}\n"
         "  - {name: Back, shape: {type: rectangle, center: [0, 0, " +
         L(-6) + "], normal: [0, 0, 1], up: [0, 1, 0], size: [" + L(60) + ", " + L(60) +
         "]}, material: black}\n"
         "  - {name: Lens, shape: {type: box, min: [" +
         L(-25) + ", " + L(-25) + ", " + L(18) + "], max: [" + L(25) + ", " + L(25) + ", " + L(21) +
         "]}, material: pmma}\n"
         "materials:\n  al: {type: mirror, reflectance: 0.88}\n  black: {type: absorber}\n"
         "  pmma: {type: dielectric, ior: 1.49, internal_transmittance: {value: 0.85, thickness_mm: " +
         L(3) +
         "}}\n"
         "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [" +
         L(1) + ", " + L(1) +
         "], flux_lm: 30, distribution: lambertian,\n"
         "     spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-30, 30, 3], v_deg: [-20, 20, 3]}\n";
}

}  // namespace

TEST(StressScale, OneMicrometreAndTenMetreLampsGiveTheCandelaOfTheMillimetreLamp) {
  const long photons = 60000, passes = 8;
  const auto mm = testing::traceScene(testing::testDir("stress_scale_mm"), cupScene(1), photons, passes, 3);
  const IntensityGrid& a = mm.grid;
  for (double k : {2e-5, 200.0}) {  // the 60 mm back plate becomes 1.2 µm, or 12 m
    const auto scaled = testing::traceScene(testing::testDir("stress_scale_k"), cupScene(k), photons, passes, 4);
    const IntensityGrid& b = scaled.grid;
    ASSERT_EQ(a.Y.size(), b.Y.size());
    int compared = 0;
    for (size_t i = 0; i < a.Y.size(); ++i) compared += a.Y[i] > 0 && b.Y[i] > 0;
    ASSERT_GT(compared, 100) << "scale " << k;
    const double t = familyThreshold(compared, passes - 1);
    for (size_t i = 0; i < a.Y.size(); ++i) {
      EXPECT_TRUE(std::isfinite(b.Y[i])) << "scale " << k << " bin " << i;
      if (!(a.Y[i] > 0 && b.Y[i] > 0)) continue;
      const double sa = a.relNoise[i] * a.Y[i], sb = b.relNoise[i] * b.Y[i];
      EXPECT_LE(std::abs(a.Y[i] - b.Y[i]), t * std::hypot(sa, sb))
          << "scale " << k << " bin " << i << ": " << a.Y[i] << " cd at 60 mm, " << b.Y[i] << " cd scaled";
    }
    // The energy balance is scale-free too: the same share escapes (binomial σ of the
    // difference ≈ 1e-3 with 480 000 photons each: 0.01 is 10σ), none leaks.
    const auto& ea = mm.summary.energy;
    const auto& eb = scaled.summary.energy;
    EXPECT_NEAR(eb.escaped / eb.emitted, ea.escaped / ea.emitted, 0.01) << "scale " << k;
    EXPECT_EQ(eb.leaked, 0.0) << "scale " << k;
    EXPECT_EQ(eb.bounceLimit, 0.0) << "scale " << k;
  }
}

}  // namespace lampyris
