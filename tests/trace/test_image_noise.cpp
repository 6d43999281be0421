// The image's noise estimate is honest. Over 20 seeds, the spread of each pixel
// between runs matches the standard error each run predicts from its own passes, within a
// factor 1.3 (pooled over the pixels; its own statistical error here is a few per cent).
#include <gtest/gtest.h>

#include <cmath>

#include "image_harness.h"

namespace lampyris {

TEST(ImageNoise, PredictedStandardErrorMatchesSpreadOverSeeds) {
  // A floor and a wall, both white: the wall is lit directly and by the floor (photon pass).
  auto s = testing::loadInline(testing::testDir("image_noise"), R"(version: 1
geometry:
  - {name: floor, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [40, 40]}, material: white}
  - {name: wall, shape: {type: rectangle, center: [20, 0, 20], normal: [-1, 0, 0], up: [0, 0, 1], size: [40, 40]}, material: white}
materials:
  white: {type: lambert, reflectance: 0.7}
sources:
  - {name: led, position: [0, 0, 10], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 10,
     distribution: lambertian, spectrum: {peak_nm: 550, fwhm_nm: 30}}
detectors:
  intensity: {axis: [-1, 0, 0], up: [0, 0, 1], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: wall, view: {h_deg: 0, v_deg: 0}, center: [20, 0, 12], pixels: [12, 12], pixel_mm: 2}
)");
  ASSERT_TRUE(s.embree);
  const double ratio = testing::spreadOverPredictedNoise(s, s.scene.images[0], 20, [](int k) {
    return testing::fixedPasses(ImageMethod::Bidirectional, 6, 20000, 1, 100 + uint64_t(k));
  });
  std::printf("observed spread / predicted standard error = %.3f\n", ratio);
  EXPECT_GT(ratio, 1 / 1.3);
  EXPECT_LT(ratio, 1.3);
}

}  // namespace lampyris
