// Guided photons (direction_guide.h) on a diffuser lit only through a small mirror
// (mirror_lit_diffuser.h), where about 1 % of an unguided LED's photons reach it: the guided
// image equals the unguided one within their joint noise (per pixel, family-wise false alarm
// 1e-3 over the pixels), both with the same spheres; guiding cuts the noise at equal photons;
// and the plan note says how the photons were guided.
#include <gtest/gtest.h>

#include <cmath>

#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "mirror_lit_diffuser.h"

namespace lampyris {

TEST(ImageGuidedPhotons, GuidedEqualsUnguidedWithinNoiseAndHasLessOfIt) {
  using Lit = analytic::MirrorLitDiffuser;
  const int pixels = 16;
  auto s = testing::loadInline(testing::testDir("image_guided_photons"), Lit::scene("top", 3, 3, pixels, pixels, 0.5));
  ASSERT_TRUE(s.embree);
  const long passes = 12;
  ImageOptions guided = testing::fixedPasses(ImageMethod::Bidirectional, passes, 100000, 4, 21);
  ImageOptions unguided = testing::fixedPasses(ImageMethod::Bidirectional, passes, 100000, 4, 22);
  unguided.guidePhotons = false;
  guided.imagePhotonsPerPass = unguided.imagePhotonsPerPass = 100000;  // equal photons, not the plan's balance
  const auto g = testing::render(s, s.scene.images[0], guided);
  const auto u = testing::render(s, s.scene.images[0], unguided);
  ASSERT_EQ(g.Y.size(), size_t(pixels * pixels));
  bool noted = false;
  for (const auto& n : g.plan.notes) noted = noted || n.find("guided by a pilot") != std::string::npos;
  EXPECT_TRUE(noted) << "the plan says the photons were guided";

  const double t = familyThreshold(pixels * pixels, passes - 1);
  double varGuided = 0, varUnguided = 0;
  int lit = 0;
  for (size_t i = 0; i < g.Y.size(); ++i) {
    const double sg = g.relNoise[i] * g.Y[i], su = u.relNoise[i] * u.Y[i];
    if (!(u.Y[i] > 0)) continue;
    ++lit;
    varGuided += sg * sg;
    varUnguided += su * su;
    EXPECT_LE(std::abs(g.Y[i] - u.Y[i]), t * std::hypot(sg, su))
        << "pixel " << i << ": guided " << g.Y[i] << " cd/m², unguided " << u.Y[i] << " cd/m²";
  }
  ASSERT_GT(lit, pixels * pixels / 2);
  const double ratio = varGuided / varUnguided;
  std::printf("%d lit pixels: noise variance guided / unguided = %.4f at equal photons\n", lit, ratio);
  // About 1 % of unguided photons reach the mirror, 80 % of guided ones aim where it is.
  EXPECT_LT(ratio, 0.25);
}

}  // namespace lampyris
