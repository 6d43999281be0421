// A camera inside a solid (an eye point inside a lens or a light guide) looks out through it:
// its first segment is absorbed by the solid and it leaves through the solid's surface. From
// the centre of an absorbing glass ball every camera ray meets the surface at normal incidence
// and goes straight on, so a Lambertian LED die filling the view shows its luminance
// L = Φ/(πA) times (1 − R)·τ·n²: the Fresnel transmittance, Beer–Lambert over the radius, and
// the n² by which radiance grows from air into glass (the camera measures inside the glass).
// Without the ball the same view shows L. Statistics: the noise is the spread between passes,
// t-distributed; the threshold is the family-wise 1e-3 over the pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image_harness.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

namespace {

// The LED (1 × 1 mm die, facing −z) 30 mm in front of a camera at z = −30 looking at it with a
// 1° field: every pixel sees the die. `ball` puts the camera at the centre of a glass ball.
std::string dieViewScene(bool ball) {
  std::string yaml = "version: 1\n";
  if (ball)
    yaml +=
        "geometry:\n  - {name: ball, shape: {type: sphere, center: [0, 0, -30], radius: 5}, material: glass}\n"
        "materials:\n  glass: {type: dielectric, ior: 1.49, internal_transmittance: {value: 0.5, thickness_mm: 5}}\n";
  yaml += R"(sources:
  - {name: led, position: [0, 0, 0], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, -1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: eye, position: [0, 0, -30], look_at: [0, 0, 0], fov_deg: 1, pixels: [8, 8]}
)";
  return yaml;
}

}  // namespace

TEST(CameraInsideMedium, DieSeenFromTheCentreOfAnAbsorbingBallShowsFresnelBeerLambertAndNSquared) {
  const double n = 1.49, tau = 0.5, R = std::pow((n - 1) / (n + 1), 2);
  const double dieLuminance = 10 / (std::numbers::pi * 1e-6);  // cd/m², Φ/(πA)
  const long passes = 8;
  for (const bool ball : {false, true}) {
    auto s = testing::loadInline(testing::testDir(ball ? "camera_in_ball" : "camera_in_air"), dieViewScene(ball));
    ASSERT_TRUE(s.embree);
    const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::BackwardOnly, passes, 0, 4));
    const double expected = ball ? dieLuminance * (1 - R) * tau * n * n : dieLuminance;
    const double t = familyThreshold(int(r.Y.size()), passes - 1);
    double mean = 0;
    for (size_t i = 0; i < r.Y.size(); ++i) {
      mean += r.Y[i] / double(r.Y.size());
      const double sigma = r.relNoise[i] * r.Y[i];
      EXPECT_LE(std::abs(r.Y[i] - expected), t * sigma + 1e-9 * expected)
          << (ball ? "in the ball" : "in air") << ", pixel " << i << ": " << r.Y[i] << " cd/m², expected " << expected;
    }
    std::printf("%s: mean %.6g cd/m², expected %.6g (ratio %.4f)\n", ball ? "in the ball" : "in air", mean, expected,
                mean / expected);
  }
}

}  // namespace lampyris
