// Camera paths split at dielectrics (camera_pass.h): a die seen only as its reflection in a
// glass surface (a ghost image) shows F(θ)·L in every sample. The camera looks at the top face
// of a glass block at 45° incidence; the die's mirror image fills its view; light refracted into
// the block is absorbed there, so nothing else reaches the camera. The luminance is the
// Fresnel reflectance at 45° (n = 1.5) times the die's L = Φ/(πA). A sampled choice would
// reflect ~5 % of the samples with weight 1 (a relative spread of √((1 − F)/F) ≈ 4 per sample);
// split, every sample carries F·L, so the spread between passes is that of the die's
// wavelength alone (a few per cent). Statistics: t-test per pixel on the tracer's own noise (family-wise 1e-3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image_harness.h"
#include "lampyris/bsdf/fresnel.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

namespace {

std::string ghostScene() {
  return R"(version: 1
geometry:
  - {name: block, shape: {type: box, min: [-40, -40, -20], max: [40, 40, 0]}, material: glass}
materials:
  glass: {type: dielectric, ior: 1.5, internal_transmittance: {value: 0.001, thickness_mm: 1}}
sources:
  - {name: led, position: [0, 30, 30], axis: [0, -0.7071067811865476, -0.7071067811865476], up: [1, 0, 0],
     emitter_mm: [4, 4], flux_lm: 10, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: eye, position: [0, -30, 30], look_at: [0, 0, 0], fov_deg: 1, pixels: [6, 6]}
)";
}

}  // namespace

TEST(ImageFresnelSplit, DieSeenAsItsReflectionInGlassShowsFresnelTimesLuminanceInEverySample) {
  auto s = testing::loadInline(testing::testDir("image_fresnel_split"), ghostScene());
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::BackwardOnly, passes, 0, 4));
  ASSERT_EQ(r.Y.size(), 36u);
  const double F = fresnelDielectric(std::cos(std::numbers::pi / 4), 1.5);
  const double expected = F * 10 / (std::numbers::pi * 16e-6);  // cd/m²
  const double t = familyThreshold(int(r.Y.size()), passes - 1);
  double worstNoise = 0;
  for (size_t i = 0; i < r.Y.size(); ++i) {
    const double sigma = r.relNoise[i] * r.Y[i];
    worstNoise = std::max(worstNoise, r.relNoise[i]);
    EXPECT_LE(std::abs(r.Y[i] - expected), t * sigma + 1e-6 * expected)
        << "pixel " << i << ": " << r.Y[i] << " cd/m², expected F·L = " << expected;
  }
  // Sampled lobes would leave about 4/√(4·8) ≈ 0.7 relative noise per pixel; split, only the
  // die's wavelength varies (a few per cent).
  EXPECT_LT(worstNoise, 0.1);
  std::printf("F(45°) = %.5f, expected %.6g cd/m², pixel 0 %.6g, largest relative noise %.2e\n", F, expected, r.Y[0],
              worstNoise);
}

}  // namespace lampyris
