// Images of a Lambertian plane lit by a small LED. Every comparison uses
// the tracer's own noise (spread between passes, t-distributed with P − 1 degrees of freedom)
// with a family-wise false-alarm probability of 1e-3 over the pixels (Bonferroni).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "lit_plane.h"

namespace lampyris {

namespace {

using namespace testing::lit_plane;

}  // namespace

TEST(ImageDirect, LambertPlaneEqualsRhoEOverPi) {
  auto s = testing::loadInline(testing::testDir("image_plane"), planeScene());
  ASSERT_TRUE(s.embree);
  const long passes = 16;
  const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::Auto, passes, 0, 4));
  ASSERT_EQ(r.Y.size(), size_t(kPixels * kPixels));
  EXPECT_EQ(r.plan.method, ImageMethod::BackwardOnly) << "one flat lit plane: no photon pass in the plan";
  const double t = familyThreshold(kPixels * kPixels, passes - 1);
  double worst = 0;
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px) {
      const size_t i = size_t(py * kPixels + px);
      const double exact = exactLuminance(px, py), got = r.Y[i], sigma = r.relNoise[i] * got;
      ASSERT_GT(sigma, 0);
      worst = std::max(worst, std::abs(got - exact) / sigma);
      EXPECT_LE(std::abs(got - exact), t * sigma)
          << "pixel " << px << "," << py << " got " << got << " exact " << exact;
    }
  EXPECT_LT(r.noise, 0.05);
  std::printf("worst |z| = %.2f (threshold %.2f), noise %.3f%%\n", worst, t, r.noise * 100);
}

// 4. All light is direct: the photon pass must add nothing (photons count only after an
// interaction, and what the plane reflects never comes back).
TEST(ImageDirect, PhotonPassAddsNothingWhenAllLightIsDirect) {
  auto s = testing::loadInline(testing::testDir("image_plane_photons"), planeScene());
  ASSERT_TRUE(s.embree);
  const long passes = 8;
  const auto off =
      testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::BackwardOnly, passes, 0, 2, 7));
  const auto on =
      testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::Bidirectional, passes, 200000, 2, 8));
  EXPECT_TRUE(on.plan.photonPass);
  EXPECT_GT(on.photons, 0);
  EXPECT_GT(on.visibilityPoints, 0);
  const double t = familyThreshold(kPixels * kPixels, passes - 1);
  for (size_t i = 0; i < on.Y.size(); ++i) {
    const double sigma = std::hypot(on.relNoise[i] * on.Y[i], off.relNoise[i] * off.Y[i]);
    EXPECT_LE(std::abs(on.Y[i] - off.Y[i]), t * sigma)
        << "pixel " << i << ": photons on " << on.Y[i] << ", off " << off.Y[i];
  }
}

}  // namespace lampyris
